#pragma once
/// @file
/// @brief The sweep report, built from a sweep results file alone (docs/sweep.md): `sweep.csv`
/// (one row per evaluation, from `/evaluations`), `points.csv` (one row per point, from
/// `/sweep`), `shape.csv` (the shape tests of a one-variable sweep), and per varied variable a
/// chart `<variable>.svg` and `.png` of the mean pore volume ratio against the variable with ±
/// one sample standard deviation error bars and n per point, and `<variable>-pore-score.svg`
/// and `.png` of the time-averaged pore score.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fracopt/io/evaluation_table.hpp"

namespace fracopt::report {

/// @brief What write_sweep_report() wrote, and what it could not (gnuplot missing, failed).
struct SweepReportFiles {
  std::vector<std::filesystem::path> written;
  std::vector<std::string> warnings;
};

/// @brief `sweep.csv`: header `index,<variables...>,fidelity,seed,status,pore_volume_ratio,
/// placed_fraction,pore_score,wall_time_s,diagnostic`; numbers in shortest round-trip form, an
/// empty field for NaN, text quoted per RFC 4180.
std::string sweep_csv(const io::EvaluationTable& table);

/// @brief `points.csv`: header `<variables...>,n,n_ok,mean_pore_volume_ratio,
/// std_pore_volume_ratio,min_pore_volume_ratio,max_pore_volume_ratio,mean_placed_fraction,
/// mean_wall_time_s,n_pore_score,mean_pore_score,std_pore_score,min_pore_score,max_pore_score`,
/// from the `/sweep` JSON; empty fields for null (and for the score in files written before it).
std::string points_csv(const nlohmann::json& sweep);

/// @brief `shape.csv` of a one-variable sweep: optimize::trend_shape of C and of the pore score
/// from the `/sweep` JSON's points (so files written before "shape" get one), one row each: header
/// `quantity,variable,verdict,pooled_std_dev,dof,first_x,last_x,
/// last_minus_first,last_minus_first_two_se,peak_x,peak_above_first,peak_above_first_two_se,
/// peak_above_last,peak_above_last_two_se`; empty fields for what was not tested.
std::string shape_csv(const nlohmann::json& sweep);

/// @brief Whether `results_path` is a `fracopt sweep` results file (it has `/sweep`).
/// @throws fracopt::InputError when the file is missing or not a results file.
bool is_sweep_results(const std::filesystem::path& results_path);

/// @brief Read `results_path` (a `fracopt sweep` file) and write the CSVs and charts into
/// `dir` (created). Each file is written to a temporary name and renamed.
/// @throws fracopt::InputError when the file is missing, damaged or has no `/sweep`.
SweepReportFiles write_sweep_report(const std::filesystem::path& results_path,
                                    const std::filesystem::path& dir);

}  // namespace fracopt::report
