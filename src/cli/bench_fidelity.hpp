#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace fracopt::cli {

/// `fracopt bench fidelity`: every variant of sim::fidelity_variants on one design; writes
/// out_dir/fidelity.csv (after each run) and out_dir/fidelity.png, prints a table. `only`
/// restricts the variants (reference always runs: it is the baseline). Every variant runs with
/// each of `seeds` (empty: the design's seed) and is measured against the reference of the same
/// seed; with two seeds or more the reference's own seed-to-seed |ΔC| is printed and charted as
/// the noise floor the variants' errors must be read against.
int bench_fidelity(const std::string& design_path, const std::string& out_dir, int threads,
                   const std::vector<std::string>& only, std::vector<std::uint64_t> seeds);

/// `fracopt bench fidelity --redraw`: the chart again from out_dir/fidelity.csv, e.g. after the
/// rows of runs made one seed at a time have been put into one file.
int redraw_fidelity_chart(const std::string& out_dir, const std::string& scene);

}  // namespace fracopt::cli
