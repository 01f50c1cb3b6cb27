#pragma once
// Rules that tie two or more keys together (diameter < slot width, lo < hi, ...).

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "keys.hpp"

namespace fracopt::design::detail {

/// Appends a problem for every broken cross-field rule. A rule whose keys already failed on
/// their own (`invalid`) is skipped, so one bad value gives one message.
void check_cross_rules(const Design& d, const nlohmann::json& root,
                       const std::set<std::string>& invalid, std::vector<Issue>& out);

}  // namespace fracopt::design::detail
