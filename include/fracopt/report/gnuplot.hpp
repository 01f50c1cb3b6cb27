#pragma once
/// @file
/// @brief Charts drawn by gnuplot run as a subprocess (DESIGN.md §6): the data files and the
/// script go into a fresh temporary folder, gnuplot writes the image there, the bytes come back.
/// Scripts are built only from the report's own labels and numbers, never from design strings
/// (gnuplot scripts can run shell commands).

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace fracopt::report {

/// @brief A number for a chart's data file or script: nine significant digits, never
/// locale-dependent.
std::string gnuplot_number(double v);

/// @brief The border, grid and key style every report chart starts from.
inline constexpr const char* kChartStyle =
    "set border lw 1 lc rgb '#555555'\n"
    "set grid lc rgb '#dddddd' lw 1\n"
    "set key top left box opaque\n";

/// @brief One chart to draw.
struct ChartSpec {
  std::string name;  ///< file stem, [a-z0-9_]+
  bool png = false;  ///< pngcairo (dense scatter plots) instead of svg
  int width_px = 900, height_px = 420;
  /// Data files, name → content; the script reads them by the name alone ("bank.dat"): the
  /// runner makes the temporary folder gnuplot's working directory.
  std::vector<std::pair<std::string, std::string>> data;
  std::string script;  ///< gnuplot commands after `set terminal` / `set output`
};

/// @brief A drawn chart or why it could not be drawn.
struct ChartImage {
  std::string file;  ///< "charts/<name>.svg" or ".png"
  std::string mime;
  std::string content;               ///< image bytes; empty on failure
  std::optional<std::string> error;  ///< gnuplot missing, failed (its stderr), no output
};

/// @brief Runs gnuplot (`executable`, looked up on PATH).
class Gnuplot {
 public:
  explicit Gnuplot(std::string executable = "gnuplot") : executable_(std::move(executable)) {}
  /// @brief Draw one chart. Never throws for a gnuplot failure: the error says what happened.
  ChartImage draw(const ChartSpec& spec) const;
  /// @brief True when `executable --version` runs and exits 0.
  bool available() const;

 private:
  std::string executable_;
};

}  // namespace fracopt::report
