// `fracopt validate --describe`: the key table as text.
#include <algorithm>
#include <sstream>

#include "fracopt/design/load.hpp"

#include "keys.hpp"

namespace fracopt::design {
namespace {

using detail::Key;
using detail::Kind;

std::string type_of(const Key& k) {
  switch (k.kind) {
    case Kind::kNumber:
      return "number";
    case Kind::kNumberOrName:  // a number, or a name its rule lists ("> 0 or resting")
      return "number";
    case Kind::kInteger:
      return "integer";
    case Kind::kBoolean:
      return "boolean";
    case Kind::kString:
      return "string";
    case Kind::kEnum:
      return "name";
    case Kind::kNumberArray:
      return k.array_size ? "number[" + std::to_string(k.array_size) + "]" : "number[]";
    case Kind::kIntegerArray:
      return "integer[]";
    case Kind::kEnumArray:
      return "name[]";
  }
  return "?";
}

std::string default_of(const Key& k) {
  if (k.required) return "(required)";
  if (k.default_value.is_null()) return k.nullable ? "null" : "(absent)";
  return k.default_value.dump();
}

std::string rule_of(const Key& k) {
  std::string r = k.range.describe();
  if (!k.allowed.empty()) {
    std::string list;
    for (const auto& a : k.allowed) list += (list.empty() ? "" : " | ") + a;
    r = k.kind == Kind::kNumberOrName ? r + " or " + list : list;
  }
  if (!k.pattern.empty()) r = k.pattern;
  if (k.nullable && !r.empty()) r += " or null";
  return r;
}

}  // namespace

std::string describe_keys() {
  struct Row {
    std::string cells[5];
    std::string doc;
  };
  std::vector<Row> rows;
  rows.push_back({{"key", "type", "default", "unit", "rule"}, "meaning"});
  for (const Key& k : detail::keys()) {
    std::string doc = k.doc;
    if (!k.section.empty()) doc += " [only in " + k.section + "]";
    std::string rule = rule_of(k);
    if (rule.size() > 36) {  // long enumerations go after the meaning, keeping the columns narrow
      doc += "; one of: " + rule;
      rule = "(see meaning)";
    }
    rows.push_back({{k.pointer, type_of(k), default_of(k), k.unit, rule}, doc});
  }
  std::size_t width[5] = {};
  for (const auto& r : rows) {
    for (int c = 0; c < 5; ++c) width[c] = std::max(width[c], r.cells[c].size());
  }
  std::ostringstream os;
  os << "fracopt.design/1 keys (units are those of the file; inside fracopt everything is SI)\n\n";
  for (const auto& r : rows) {
    for (int c = 0; c < 5; ++c) {
      os << r.cells[c] << std::string(width[c] - r.cells[c].size() + 2, ' ');
    }
    os << r.doc << '\n';
  }
  return os.str();
}

}  // namespace fracopt::design
