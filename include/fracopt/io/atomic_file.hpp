#pragma once
/// @file
/// @brief Writing outputs so that a final name never holds a truncated file (DESIGN.md §6).

#include <filesystem>
#include <string>
#include <string_view>

namespace fracopt::io {

/// @brief The temporary name an output is written under before its rename: `<path>.partial`
/// in the same folder (same file system, so the rename is atomic). A crash leaves it behind.
std::filesystem::path partial_path(const std::filesystem::path& path);

/// @brief Remove the partial file `tmp` and throw fracopt::OutputError with `what` and, when errno
/// is set, the system's reason: a failed write leaves a full disk no fuller.
[[noreturn]] void discard_partial(const std::filesystem::path& tmp, const std::string& what);

/// @brief Write `text` to `<path>.partial`, flush and fsync it, and rename it onto `path`.
/// Throws fracopt::OutputError naming the file and the system's reason (ENOSPC, EFBIG, EACCES)
/// if it cannot be written or renamed; the partial file is removed then.
void write_text_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace fracopt::io
