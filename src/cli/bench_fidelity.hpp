#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fracopt::cli {

/// `fracopt bench fidelity`: every variant of sim::fidelity_variants on one design; writes
/// out_dir/fidelity.csv (after each run) and out_dir/fidelity.png, prints a table. `only`
/// restricts the variants (reference always runs: it is the baseline); `seed` replaces the
/// design's, so one scene's seed-to-seed scatter can be set beside the variants' errors.
int bench_fidelity(const std::string& design_path, const std::string& out_dir, int threads,
                   const std::vector<std::string>& only, std::optional<std::uint64_t> seed);

}  // namespace fracopt::cli
