#include "fracopt/report/gnuplot.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace fracopt::report {

std::string gnuplot_number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

namespace fs = std::filesystem;

namespace {

// A private temporary folder, removed when the guard goes.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "fracopt-report-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("cannot create a temp folder");
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + p.string());
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Runs `argv` with the working directory `dir`, stdout and stderr to `log`; the exit status, or
// -1 if it could not start (posix_spawnp reports a missing executable as exit 127).
int run_in(const fs::path& dir, const std::vector<std::string>& args, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

bool Gnuplot::available() const {
  try {
    TempDir dir;
    return run_in(dir.path, {executable_, "--version"}, dir.path / "log") == 0;
  } catch (const std::exception&) {
    return false;
  }
}

ChartImage Gnuplot::draw(const ChartSpec& spec) const {
  ChartImage img;
  const std::string ext = spec.png ? "png" : "svg";
  img.file = "charts/" + spec.name + "." + ext;
  img.mime = spec.png ? "image/png" : "image/svg+xml";
  try {
    TempDir dir;
    for (const auto& [name, content] : spec.data) write_file(dir.path / name, content);
    std::ostringstream script;
    script << "set encoding utf8\n";
    if (spec.png)
      script << "set terminal pngcairo noenhanced size " << spec.width_px << ',' << spec.height_px
             << " font 'DejaVu Sans,10'\n";
    else
      script << "set terminal svg noenhanced size " << spec.width_px << ',' << spec.height_px
             << " font 'DejaVu Sans,12' background '#ffffff'\n";
    script << "set output 'chart." << ext << "'\n" << spec.script << "\nunset output\n";
    write_file(dir.path / "chart.gp", script.str());
    const int rc = run_in(dir.path, {executable_, "chart.gp"}, dir.path / "gnuplot.log");
    const fs::path out = dir.path / ("chart." + ext);
    if (rc != 0) {
      img.error = rc == 127 || rc == -1
                      ? "gnuplot (" + executable_ + ") could not be run"
                      : "gnuplot failed (exit " + std::to_string(rc) +
                            "): " + read_file(dir.path / "gnuplot.log").substr(0, 400);
    } else if (!fs::exists(out) || fs::file_size(out) == 0) {
      img.error = "gnuplot wrote no image";
    } else {
      img.content = read_file(out);
    }
  } catch (const std::exception& e) {
    img.error = e.what();
  }
  return img;
}

}  // namespace fracopt::report
