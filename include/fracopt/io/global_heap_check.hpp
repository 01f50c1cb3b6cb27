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

#include <filesystem>

namespace fracopt::io {

/// @brief Throws InputError (naming the file, the collection's byte offset and what is wrong)
/// when a global heap collection of `path` is damaged; does nothing for a file with none, or one
/// that is not HDF5 (HDF5 itself rejects that). Reads the file once, memory-mapped.
void check_global_heaps(const std::filesystem::path& path);

}  // namespace fracopt::io
