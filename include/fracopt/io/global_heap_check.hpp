#pragma once
/// @file
/// @brief A structural check of an HDF5 file's global heap collections before HDF5 reads them.
///
/// Variable-length strings (every fracopt string attribute) live in global heap collections
/// ("GCOL", HDF5 File Format Specification §III.E). HDF5 1.10 trusts a collection's object
/// sizes when it walks and reads one: an object whose size runs past its collection makes
/// `H5HG_read` copy beyond the buffer (a SEGV, tests/fuzz/findings/), and a free-space object of
/// size 0 makes the walk loop forever. Neither is reported as an error, so a damaged results file
/// would crash or hang `fracopt report` instead of giving exit 2. This check walks each
/// collection the way HDF5 does and refuses a file whose objects do not fit.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fracopt::io {

/// @brief The 8 bytes that open an HDF5 superblock (File Format Specification §II.A).
inline constexpr std::string_view kHdf5Signature{"\x89HDF\r\n\x1a\n", 8};

/// @brief Throws InputError (naming the file, the collection's byte offset and what is wrong)
/// when a global heap collection of `path` is damaged; does nothing for a file with none, or one
/// that is not HDF5 (HDF5 itself rejects that). Reads the file once, memory-mapped.
void check_global_heaps(const std::filesystem::path& path);

/// @brief One variable-length value as HDF5 stores it: its length and the global heap ID (the
/// collection's byte address and the object's index in it) where its bytes live.
struct HeapReference {
  std::uint64_t length = 0;
  std::uint64_t collection = 0;  ///< 0: a null value, nothing to read
  std::uint64_t index = 0;
};

/// @brief The values the references name, read from the file's collections by fracopt, not by
/// HDF5: HDF5 1.10 dereferences a heap ID without checking it (a SEGV in H5HG_read for an index
/// past the collection's objects, and allocations of whatever a damaged type or length claims;
/// found by fuzz_results). Throws InputError (naming the file, `where` and the reference) unless
/// every reference is null (all zeros; std::nullopt) or names an object that a sound collection
/// of `path` holds, of exactly `length` bytes.
std::vector<std::optional<std::string>> read_heap_strings(const std::filesystem::path& path,
                                                          const std::vector<HeapReference>& refs,
                                                          const std::string& where);

}  // namespace fracopt::io
