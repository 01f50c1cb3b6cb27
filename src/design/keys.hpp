#pragma once
// The one table of design keys. Parsing, validation, defaults, the resolved-JSON echo and
// `fracopt validate --describe` all read it, so a key is declared exactly once.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "fracopt/design/design.hpp"

namespace fracopt::design::detail {

enum class Kind {
  kNumber,
  kNumberOrName,  // a number (unit, range) or one of `allowed`, the name of a rule deriving it
  kInteger,
  kBoolean,
  kString,
  kEnum,
  kNumberArray,
  kIntegerArray,
  kEnumArray
};

/// A closed or open interval; either side may be missing.
struct Range {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;
  std::string describe() const;  // "> 0", "in [0, 0.5)"; empty when unbounded
};

/// One problem found in a design, before the file name is prefixed.
struct Issue {
  std::string pointer;
  std::string message;
};

struct Key {
  std::string pointer;  // JSON pointer, e.g. "/slot/length_mm"
  Kind kind = Kind::kNumber;
  nlohmann::json default_value;  // null: required, nullable or absent by default
  bool required = false;
  bool nullable = false;  // an explicit null is allowed (and is the default when not required)
  std::string unit;       // the unit in the file; empty when dimensionless
  Range range;            // for numbers, integers and each array element
  std::vector<std::string> allowed;  // enum values
  std::size_t array_size = 0;        // exact length of an array; 0: one or more elements
  std::string pattern;               // a character class rule for strings, e.g. "[A-Za-z0-9._-]+"
  std::string section;  // "/optimization", "/sweep" or "/stage": applies only when present
  std::string doc;
  std::function<void(Design&, const nlohmann::json&)> store;  // validated file value -> SI
  std::function<nlohmann::json(const Design&)> load;          // SI -> file value
};

/// The table, built once (key_table.cpp), in the order `--describe` lists it.
std::vector<Key> build_key_table();
const std::vector<Key>& keys();
const Key* find_key(std::string_view pointer);

/// Check one value against its key's type and rule; appends each problem (element pointers for
/// arrays).
void check_value(const Key& key, const nlohmann::json& value, std::vector<Issue>& out);

/// "300", "0.5", "1e-05": the shortest text that reads back as the same double.
std::string format_number(double v);
/// The value as found in the file, for "got ..." (long arrays and objects shortened).
std::string describe_found(const nlohmann::json& v);
/// The optimal-string-alignment edit distance (Levenshtein plus adjacent transpositions).
std::size_t edit_distance(std::string_view a, std::string_view b);
/// The closest candidate within a typo's distance, if any.
std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string>& candidates);

/// The pointer of a design variable's key in /injection, /fluid, ...
std::string_view variable_pointer(DesignVariable v);

}  // namespace fracopt::design::detail
