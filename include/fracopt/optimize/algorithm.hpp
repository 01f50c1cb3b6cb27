#pragma once
/// @file
/// @brief The search algorithms the driver offers, named as in the design file.

#include <optional>
#include <string>

namespace fracopt::optimize {

/// @brief A search algorithm: NLopt's global and local derivative-free ones, the Gaussian-process
/// surrogate, or `auto_select` (resolved by resolve_algorithm(); see docs/optimization.md).
enum class Algorithm {
  auto_select,  ///< "auto"
  gn_direct_l,  ///< "GN_DIRECT_L": deterministic global, Lipschitzian rectangle division
  gn_crs2_lm,   ///< "GN_CRS2_LM": controlled random search with local mutation
  gn_isres,     ///< "GN_ISRES": evolution strategy, handles constraints natively
  g_mlsl_lds,   ///< "G_MLSL_LDS": multi-level single linkage, Sobol starts + local optimizer
  ln_bobyqa,    ///< "LN_BOBYQA": local, quadratic trust-region model
  ln_cobyla,    ///< "LN_COBYLA": local, linear models, handles constraints natively
  ln_sbplx,     ///< "LN_SBPLX": local, subspace Nelder-Mead
  surrogate,    ///< "surrogate": Gaussian process + expected improvement (this module)
};

/// @brief The design-file name of an algorithm ("GN_DIRECT_L", "surrogate", "auto", ...).
std::string to_string(Algorithm a);

/// @brief Parse a design-file name; nullopt when unknown. Names are case-sensitive.
std::optional<Algorithm> algorithm_from_string(const std::string& name);

/// @brief Every accepted name, comma-separated, for error messages.
std::string algorithm_names();

/// @brief True for the local derivative-free algorithms (LN_*).
bool is_local(Algorithm a);

/// @brief True where NLopt takes an inequality constraint natively (COBYLA, ISRES); the others
/// are wrapped in AUGLAG when a constraint is active.
bool supports_constraints(Algorithm a);

/// @brief Kernel of the surrogate's Gaussian process.
enum class Kernel {
  matern52,             ///< "matern52": Matérn ν = 5/2, ARD length scales
  squared_exponential,  ///< "squared_exponential": ARD squared exponential
};

std::string to_string(Kernel k);
std::optional<Kernel> kernel_from_string(const std::string& name);

}  // namespace fracopt::optimize
