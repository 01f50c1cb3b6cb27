#pragma once
/// @file
/// @brief The design variables an optimiser or a sweep changes, by their file names
/// (`velocity_m_s`, `viscosity_mPa_s`, `concentration`, `gap_s`) and in file units.

#include <string_view>

#include <nlohmann/json.hpp>

#include "fracopt/design/design.hpp"

namespace fracopt::design {

/// @brief The variable of a file name. @throws fracopt::InputError listing the four names.
DesignVariable parse_variable_name(std::string_view name);

/// @brief Set one variable (file units: m/s, mPa·s, volume fraction, s) in the SI design.
/// @throws fracopt::InputError when the name is unknown, the value breaks the key's range rule,
/// or `gap_s` is set on a continuous schedule.
void set_design_variable(Design& design, std::string_view name, double value_in_file_units);
void set_design_variable(Design& design, DesignVariable variable, double value_in_file_units);

/// @brief One variable's current value in file units. @throws fracopt::InputError on a bad name.
double get_design_variable(const Design& design, std::string_view name);
double get_design_variable(const Design& design, DesignVariable variable);

/// @brief The design as given (`source_json`) with the four variables replaced by the design's
/// current values, in file units: the echo of an evaluated point. `gap_s` is written only for a
/// pulsed schedule.
nlohmann::json design_json_with_variables(const Design& design);

/// @brief The whole design with every default filled in, in file units (keys of the schema).
nlohmann::json resolved_design_json(const Design& design);

}  // namespace fracopt::design
