// The key table's lookups; the table itself is in key_table.cpp, its machinery in
// key_builder.hpp.
#include "keys.hpp"

namespace fracopt::design::detail {

const std::vector<Key>& keys() {
  static const std::vector<Key> table = build_key_table();
  return table;
}

const Key* find_key(std::string_view pointer) {
  for (const auto& k : keys()) {
    if (k.pointer == pointer) return &k;
  }
  return nullptr;
}

std::string_view variable_pointer(DesignVariable v) {
  switch (v) {
    case DesignVariable::kVelocity:
      return "/injection/velocity_m_s";
    case DesignVariable::kViscosity:
      return "/fluid/viscosity_mPa_s";
    case DesignVariable::kConcentration:
      return "/injection/concentration";
    case DesignVariable::kGap:
      return "/injection/schedule/gap_s";
  }
  return "";
}

}  // namespace fracopt::design::detail
