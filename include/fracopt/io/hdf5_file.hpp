#pragma once
/// @file
/// @brief Creating and opening fracopt's HDF5 files in HDF5 1.10's file format, whose metadata
/// (superblock, object headers, B-trees, heaps' indices, chunk indices) carries checksums.
///
/// Debian 12's HDF5 1.10.8 trusts the older format's metadata, which has no checksums: a damaged
/// symbol table, B-tree or object header sends it reading through wild addresses (a SEGV in
/// H5F_block_read, found by fuzz_results in CI) or allocating what a field claims. In the 1.10
/// format HDF5 verifies each metadata block's checksum before decoding it, so damage ends in an
/// error. What it leaves unchecked — global heap collections (variable-length strings) and raw
/// data — fracopt checks itself (global_heap_check.hpp, the readers' extent checks).
/// docs/robustness.md, "Results files in the checksummed format".

#include <filesystem>
#include <string>

#include <H5Cpp.h>

namespace fracopt::io {

/// @brief Whether a reader opens a file in the older, unchecksummed format (superblock version
/// 0–2). Readers refuse one by default, with the command that converts it; `accept` exists for
/// the regression inputs the fuzzer found before the format changed (their tests pin the
/// checks that still guard the unchecksummed parts of every file).
enum class OldFormat { refuse, accept };

/// @brief The superblock version fracopt writes and requires: HDF5 1.10's (H5F_LIBVER_V110).
inline constexpr int kRequiredSuperblockVersion = 3;

/// @brief Creates (truncating) `path` in the checksummed format, pinned to HDF5 1.10's so that
/// a newer library writes what 1.10 reads.
H5::H5File create_hdf5_file(const std::string& path);

/// @brief Opens an existing file of ours for writing, new objects in the same format.
H5::H5File open_hdf5_file_for_append(const std::string& path);

/// @brief The version of the superblock found where HDF5 looks for it (byte 0, 512, 1024, …);
/// -1 when there is no HDF5 signature or the file cannot be read.
int superblock_version(const std::filesystem::path& path);

/// @brief Opens a results file read-only after the checks HDF5 must not be left to: a regular
/// file, the HDF5 signature, the checksummed format (unless `old` is accept), sound global heaps.
/// Every failure is an InputError naming the file and what was expected.
H5::H5File open_results_file(const std::filesystem::path& path, OldFormat old = OldFormat::refuse);

}  // namespace fracopt::io
