#include "fracopt/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>
#include <unistd.h>

#include "fracopt/design/errors.hpp"

namespace fracopt::io {

std::filesystem::path partial_path(const std::filesystem::path& path) {
  std::filesystem::path p = path;
  p += ".partial";
  return p;
}

void discard_partial(const std::filesystem::path& tmp, const std::string& what) {
  const std::string reason = errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : "";
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  throw OutputError(what + reason);
}

void write_text_atomically(const std::filesystem::path& path, std::string_view text) {
  const auto tmp = partial_path(path);
  const auto fail = [&](const std::string& what) { discard_partial(tmp, what); };
  errno = 0;
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) fail(tmp.string() + ": cannot open for writing");
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size() &&
                       std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const int write_errno = errno;
  if (std::fclose(f) != 0 || !written) {
    if (!written) errno = write_errno;
    fail(tmp.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    errno = ec.value();
    fail(path.string() + ": cannot rename the finished file into place");
  }
}

}  // namespace fracopt::io
