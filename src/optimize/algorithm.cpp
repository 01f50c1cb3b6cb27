#include "fracopt/optimize/algorithm.hpp"

#include <array>
#include <utility>

namespace fracopt::optimize {
namespace {

constexpr std::array<std::pair<Algorithm, const char*>, 10> kNames = {{
    {Algorithm::kAuto, "auto"},
    {Algorithm::kGnDirectL, "GN_DIRECT_L"},
    {Algorithm::kGnCrs2Lm, "GN_CRS2_LM"},
    {Algorithm::kGnIsres, "GN_ISRES"},
    {Algorithm::kGMlslLds, "G_MLSL_LDS"},
    {Algorithm::kLnBobyqa, "LN_BOBYQA"},
    {Algorithm::kLnCobyla, "LN_COBYLA"},
    {Algorithm::kLnSbplx, "LN_SBPLX"},
    {Algorithm::kSurrogate, "surrogate"},
    {Algorithm::kMultiFidelity, "multi_fidelity"},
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
  return a == Algorithm::kLnBobyqa || a == Algorithm::kLnCobyla || a == Algorithm::kLnSbplx;
}

bool supports_constraints(Algorithm a) {
  return a == Algorithm::kLnCobyla || a == Algorithm::kGnIsres || a == Algorithm::kSurrogate;
}

std::string to_string(Kernel k) {
  return k == Kernel::kMatern52 ? "matern52" : "squared_exponential";
}

std::optional<Kernel> kernel_from_string(const std::string& name) {
  if (name == "matern52") return Kernel::kMatern52;
  if (name == "squared_exponential") return Kernel::kSquaredExponential;
  return std::nullopt;
}

}  // namespace fracopt::optimize
