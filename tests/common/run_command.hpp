#pragma once
// Runs a shell command for the end-to-end CLI tests; returns its exit code and, optionally, its
// output (stdout and stderr as the command's redirections leave them).

#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace fracopt::testing {

inline int run_command(const std::string& command, std::string* out = nullptr) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return -1;
  char buf[4096];
  std::string text;
  while (std::size_t n = std::fread(buf, 1, sizeof buf, pipe)) text.append(buf, n);
  const int status = pclose(pipe);
  if (out) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace fracopt::testing
