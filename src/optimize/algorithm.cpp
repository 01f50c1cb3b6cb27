#include "fracopt/optimize/algorithm.hpp"

#include <array>
#include <utility>

namespace fracopt::optimize {
namespace {

constexpr std::array<std::pair<Algorithm, const char*>, 9> kNames = {{
    {Algorithm::auto_select, "auto"},
    {Algorithm::gn_direct_l, "GN_DIRECT_L"},
    {Algorithm::gn_crs2_lm, "GN_CRS2_LM"},
    {Algorithm::gn_isres, "GN_ISRES"},
    {Algorithm::g_mlsl_lds, "G_MLSL_LDS"},
    {Algorithm::ln_bobyqa, "LN_BOBYQA"},
    {Algorithm::ln_cobyla, "LN_COBYLA"},
    {Algorithm::ln_sbplx, "LN_SBPLX"},
    {Algorithm::surrogate, "surrogate"},
}};

}  // namespace

std::string to_string(Algorithm a) {
  for (const auto& [value, name] : kNames)
    if (value == a) return name;
  return "unknown";
}

std::optional<Algorithm> algorithm_from_string(const std::string& name) {
  for (const auto& [value, n] : kNames)
    if (name == n) return value;
  return std::nullopt;
}

std::string algorithm_names() {
  std::string out;
  for (const auto& [value, name] : kNames) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

bool is_local(Algorithm a) {
  return a == Algorithm::ln_bobyqa || a == Algorithm::ln_cobyla || a == Algorithm::ln_sbplx;
}

bool supports_constraints(Algorithm a) {
  return a == Algorithm::ln_cobyla || a == Algorithm::gn_isres || a == Algorithm::surrogate;
}

std::string to_string(Kernel k) {
  return k == Kernel::matern52 ? "matern52" : "squared_exponential";
}

std::optional<Kernel> kernel_from_string(const std::string& name) {
  if (name == "matern52") return Kernel::matern52;
  if (name == "squared_exponential") return Kernel::squared_exponential;
  return std::nullopt;
}

}  // namespace fracopt::optimize
