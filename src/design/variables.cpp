// The optimisation and sweep variables, read and written in file units.
#include "fracopt/design/variables.hpp"

#include "fracopt/design/errors.hpp"

#include "keys.hpp"

namespace fracopt::design {

using nlohmann::json;

DesignVariable parse_variable_name(std::string_view name) {
  if (auto v = from_string<DesignVariable>(name)) return *v;
  std::string msg = "unknown design variable \"" + std::string(name) +
                    "\"; the variables are velocity_m_s, viscosity_mPa_s, concentration, gap_s";
  std::vector<std::string> names;
  for (auto n : enum_names<DesignVariable>()) names.emplace_back(n);
  if (auto near = detail::closest_name(name, names)) msg += " (did you mean " + *near + "?)";
  throw InputError(msg);
}

void set_design_variable(Design& design, DesignVariable variable, double value) {
  const detail::Key* key = detail::find_key(detail::variable_pointer(variable));
  const std::string name(to_string(variable));
  if (!key->range.contains(value)) {
    throw InputError(name + ": must be " + key->range.describe() + ", got " +
                     detail::format_number(value));
  }
  if (variable == DesignVariable::kGap && design.injection.schedule.mode != ScheduleMode::kPulsed) {
    throw InputError(name + ": the design's schedule is continuous; a gap needs a pulsed schedule");
  }
  key->store(design, json(value));
}

void set_design_variable(Design& design, std::string_view name, double value) {
  set_design_variable(design, parse_variable_name(name), value);
}

double get_design_variable(const Design& design, DesignVariable variable) {
  return detail::find_key(detail::variable_pointer(variable))->load(design).get<double>();
}

double get_design_variable(const Design& design, std::string_view name) {
  return get_design_variable(design, parse_variable_name(name));
}

json design_json_with_variables(const Design& design) {
  json j = design.source_json.empty() ? json::object() : json::parse(design.source_json);
  for (DesignVariable v : kAllVariables) {
    if (v == DesignVariable::kGap && design.injection.schedule.mode != ScheduleMode::kPulsed) {
      continue;
    }
    j[json::json_pointer(std::string(detail::variable_pointer(v)))] =
        get_design_variable(design, v);
  }
  return j;
}

json resolved_design_json(const Design& design) {
  json j = json::object();
  for (const detail::Key& k : detail::keys()) {
    if (k.section == "/optimization" && !design.optimization) continue;
    if (k.section == "/sweep" && !design.sweep) continue;
    if (k.section == "/stage" && !design.stage) continue;
    json v = k.load(design);
    if (v.is_null() && !k.nullable) continue;  // an unset optimisation or sweep variable
    j[json::json_pointer(k.pointer)] = std::move(v);
  }
  return j;
}

}  // namespace fracopt::design
