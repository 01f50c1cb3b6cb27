#pragma once
/// @file
/// @brief The search algorithms the driver offers, named as in the design file.

#include <optional>
#include <string>

namespace fracopt::optimize {

/// @brief A search algorithm: NLopt's global and local derivative-free ones, the Gaussian-process
/// surrogate, or `kAuto` (resolved by resolve_algorithm(); see docs/optimization.md).
enum class Algorithm {
  kAuto,           ///< "auto"
  kGnDirectL,      ///< "GN_DIRECT_L": deterministic global, Lipschitzian rectangle division
  kGnCrs2Lm,       ///< "GN_CRS2_LM": controlled random search with local mutation
  kGnIsres,        ///< "GN_ISRES": evolution strategy, handles constraints natively
  kGMlslLds,       ///< "G_MLSL_LDS": multi-level single linkage, Sobol starts + local optimizer
  kLnBobyqa,       ///< "LN_BOBYQA": local, quadratic trust-region model
  kLnCobyla,       ///< "LN_COBYLA": local, linear models, handles constraints natively
  kLnSbplx,        ///< "LN_SBPLX": local, subspace Nelder-Mead
  kSurrogate,      ///< "surrogate": Gaussian process + expected improvement (this module)
  kMultiFidelity,  ///< "multi_fidelity": co-kriging over ladder[0] and ladder[1], EI on the
                   ///< high tier, tier chosen by variance reduction per cost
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
  kMatern52,            ///< "matern52": Matérn ν = 5/2, ARD length scales
  kSquaredExponential,  ///< "squared_exponential": ARD squared exponential
};

std::string to_string(Kernel k);
std::optional<Kernel> kernel_from_string(const std::string& name);

}  // namespace fracopt::optimize
