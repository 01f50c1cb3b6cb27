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
/// the noise floor the variants' errors must be read against. Each row names its scene (a
/// fingerprint of the design file). With `append` an existing out_dir/fidelity.csv is kept: a
/// variant it already holds for this scene, seed and knobs is not run again (a kept reference
/// is the baseline of the new rows of its seed), new rows are added after it, and the chart
/// shows them all; a file holding another scene's rows is refused (InputError). `baseline`
/// replaces reference as the variant that always runs, first, and that the others are measured
/// against (each row's baseline column names it): for a study whose reference cannot be run in
/// the time there is, said so in the file rather than left to the reader.
int bench_fidelity(const std::string& design_path, const std::string& out_dir, int threads,
                   const std::vector<std::string>& only, std::vector<std::uint64_t> seeds,
                   bool append, const std::string& baseline = "reference");

/// `fracopt bench fidelity --redraw`: the chart again from out_dir/fidelity.csv, e.g. after the
/// rows of runs made one seed at a time have been put into one file.
int redraw_fidelity_chart(const std::string& out_dir, const std::string& scene);

}  // namespace fracopt::cli
