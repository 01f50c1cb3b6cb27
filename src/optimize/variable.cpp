#include "fracopt/optimize/variable.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace fracopt::optimize {

const std::vector<std::string>& known_variable_names() {
  static const std::vector<std::string> names = {"velocity_m_s", "viscosity_mPa_s", "concentration",
                                                 "gap_s"};
  return names;
}

std::string variable_unit(const std::string& name) {
  if (name == "velocity_m_s") return "m/s";
  if (name == "viscosity_mPa_s") return "mPa*s";
  if (name == "concentration") return "1";
  if (name == "gap_s") return "s";
  return "";
}

bool variables_are_valid(const std::vector<Variable>& variables, std::string* error) {
  std::ostringstream out;
  const auto& known = known_variable_names();
  if (variables.empty() || variables.size() > known.size())
    out << "variables: need 1 to " << known.size() << " variables, got " << variables.size()
        << '\n';
  std::set<std::string> seen;
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const Variable& v = variables[i];
    const std::string where = "variables[" + std::to_string(i) + "] (" + v.name + ")";
    if (std::find(known.begin(), known.end(), v.name) == known.end())
      out << where << ": unknown name; expected one of velocity_m_s, viscosity_mPa_s, "
          << "concentration, gap_s\n";
    if (!seen.insert(v.name).second) out << where << ": listed twice\n";
    if (!std::isfinite(v.lo) || !std::isfinite(v.hi) || !(v.lo < v.hi))
      out << where << ": bounds must be finite with lo < hi, got [" << v.lo << ", " << v.hi
          << "]\n";
  }
  std::string msg = out.str();
  if (!msg.empty()) msg.pop_back();
  if (error) *error = msg;
  return msg.empty();
}

}  // namespace fracopt::optimize
