#pragma once
/// @file
/// @brief The design variables the optimizer may search, with their bounds in model units.

#include <string>
#include <vector>

namespace fracopt::optimize {

/// @brief One design variable: its name (a key of the design's `optimization.variables`) and
/// its bounds in model units, lo < hi.
struct Variable {
  std::string name;  ///< one of velocity_m_s, viscosity_mPa_s, concentration, gap_s
  double lo = 0.0;   ///< lower bound, model units of the name
  double hi = 0.0;   ///< upper bound, model units of the name
};

/// @brief The names the optimizer accepts, in canonical order.
const std::vector<std::string>& known_variable_names();

/// @brief Unit of a known variable ("m/s", "mPa*s", "1", "s"); empty for an unknown name.
std::string variable_unit(const std::string& name);

/// @brief Check a variable list: 1 to 4 entries, known and distinct names, finite lo < hi.
/// @return true when valid; otherwise false with every problem, one a line, in `*error`.
bool variables_are_valid(const std::vector<Variable>& variables, std::string* error);

}  // namespace fracopt::optimize
