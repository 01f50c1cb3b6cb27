#pragma once
/// @file
/// @brief Reading and validating `fracopt.design/1` files.
///
/// Every problem is collected before anything is thrown, so the user fixes a file in one pass.
/// Each message is `<file>: <json pointer>: <rule>, got <value>` (DESIGN.md §6), or
/// `<file>:<line>:<column>: ...` for a syntax error.

#include <filesystem>
#include <string>
#include <string_view>

#include "fracopt/design/design.hpp"
#include "fracopt/design/errors.hpp"

namespace fracopt::design {

/// @brief Read, parse and validate a design file.
/// @throws fracopt::InputError with every message when the file is missing, unreadable, not
/// valid JSON or not a valid design.
Design load_design_file(const std::filesystem::path& path);

/// @brief Parse and validate design text; `source_name` prefixes every message.
/// @throws fracopt::InputError with every message.
Design parse_design(std::string_view text, const std::string& source_name);

/// @brief The table of every key: pointer, type, default, unit, rule and meaning, as printed by
/// `fracopt validate --describe`. Generated from the table the parser uses.
std::string describe_keys();

}  // namespace fracopt::design
