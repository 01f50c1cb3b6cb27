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
#include <string>
#include <vector>

namespace fracopt::io {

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

/// @brief Throws InputError (naming the file, `where` and the reference) unless every reference
/// names an object that a sound collection of `path` holds, with at least `length` bytes. HDF5
/// 1.10 reads a heap ID's object without checking the index (a SEGV in H5HG_read for one past the
/// collection's objects, found by fuzz_results), so fracopt checks before HDF5 dereferences.
void check_heap_references(const std::filesystem::path& path,
                           const std::vector<HeapReference>& refs, const std::string& where);

}  // namespace fracopt::io
