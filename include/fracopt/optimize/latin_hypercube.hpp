#pragma once
/// @file
/// @brief Seeded Latin hypercube in the unit cube (McKay, Beckman & Conover, Technometrics 21,
/// 1979): each axis cut into n strata, one point per stratum, strata permuted per axis.

#include <cstdint>
#include <vector>

namespace fracopt::optimize {

/// @brief n points in [0, 1]^d; the same (n, d, seed) gives the same points on every platform
/// (mt19937_64 with the bits turned into numbers here, not by the library's distributions).
std::vector<std::vector<double>> latin_hypercube(int n, int d, std::uint64_t seed);

}  // namespace fracopt::optimize
