// Running a sweep: the journal (shared with the optimizer) decides what is left to run, the pool
// runs it in one batch, the records come back in plan order with their statistics.
#include "fracopt/optimize/sweep_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

#include <H5Cpp.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/atomic_file.hpp"
#include "fracopt/io/evaluation_table.hpp"
#include "fracopt/io/hdf5_file.hpp"
#include "fracopt/io/hdf5_util.hpp"
#include "fracopt/io/journal_file.hpp"
#include "fracopt/io/results_extras.hpp"
#include "fracopt/optimize/evaluation_checkpoint.hpp"
#include "fracopt/optimize/variable.hpp"

namespace fracopt::optimize {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kPhase = "sweep";

using Key = std::tuple<std::vector<double>, std::string, std::uint64_t>;

nlohmann::json journal_header(const SweepPlan& plan) {
  nlohmann::json vars = nlohmann::json::array();
  for (const auto& n : plan.variable_names()) vars.push_back({{"name", n}});
  return {
      {"kind", "sweep"}, {"variables", vars}, {"fidelity", plan.fidelity}, {"seeds", plan.seeds}};
}

// Journaled records of this plan's variables, by (x, fidelity, seed).
std::map<Key, io::EvaluationRecord> read_sweep_journal(const std::string& path,
                                                       const SweepPlan& plan) {
  io::JournalContents j = io::read_journal(path);
  if (j.header.value("kind", "") != "sweep")
    throw InputError(path + ": not a sweep journal (an optimize run's?); use another --out");
  std::vector<std::string> names;
  for (const auto& v : j.header.value("variables", nlohmann::json::array()))
    names.push_back(v.value("name", ""));
  if (names != plan.variable_names())
    throw InputError(path + ": the journal's variables (" + nlohmann::json(names).dump() +
                     ") are not this sweep's (" + nlohmann::json(plan.variable_names()).dump() +
                     ")");
  std::map<Key, io::EvaluationRecord> out;
  for (auto& r : j.records) {
    Key k{r.x, r.fidelity, r.seed};
    out.insert_or_assign(std::move(k), std::move(r));
  }
  return out;
}

io::EvaluationRecord make_record(std::uint64_t index, const EvaluationRequest& req,
                                 const EvaluationResult& res, const Objective& objective) {
  io::EvaluationRecord r;
  r.index = index;
  r.phase = kPhase;
  r.x = req.x;
  r.fidelity = req.fidelity;
  r.seed = req.seed;
  r.ok = res.status == EvaluationResult::Status::kOk;
  r.pore_volume_ratio = r.ok ? res.pore_volume_ratio : kNaN;
  r.placed_fraction = r.ok ? res.placed_fraction : kNaN;
  r.pore_score = r.ok ? res.pore_score : kNaN;
  // A sweep has no penalty: the objective is what was measured, NaN where nothing was.
  r.objective = r.ok ? objective.value(res) : kNaN;
  r.wall_time_s = res.wall_time_s;
  r.diagnostic = res.diagnostic;
  r.summary_json = res.summary_json;
  return r;
}

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

struct Moments {
  double mean = kNaN, std_dev = kNaN, min = kNaN, max = kNaN;
};

// Mean, sample standard deviation (n − 1; NaN below two values), min and max; NaN when empty.
Moments moments(const std::vector<double>& v) {
  Moments m;
  if (v.empty()) return m;
  double sum = 0.0;
  for (double x : v) sum += x;
  m.mean = sum / static_cast<double>(v.size());
  m.min = *std::min_element(v.begin(), v.end());
  m.max = *std::max_element(v.begin(), v.end());
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - m.mean) * (x - m.mean);
    m.std_dev = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return m;
}

nlohmann::json difference_json(const MeanDifference& d) {
  return {{"difference", d.difference}, {"two_se", d.two_se}};
}

nlohmann::json shape_json(const TrendShape& t) {
  nlohmann::json j = {{"quantity", t.quantity}, {"variable", t.variable}, {"verdict", t.verdict()}};
  if (!t.not_tested.empty()) return j;
  j["pooled_std_dev"] = t.pooled_std_dev;
  j["dof"] = t.dof;
  j["first_x"] = t.first_x;
  j["last_x"] = t.last_x;
  j["rises"] = t.rises();
  j["falls"] = t.falls();
  j["interior_maximum"] = t.interior_maximum();
  j["last_minus_first"] = difference_json(t.end_change);
  if (t.peak_x) {
    j["peak_x"] = *t.peak_x;
    j["peak_above_first"] = difference_json(t.peak_above_first);
    j["peak_above_last"] = difference_json(t.peak_above_last);
  }
  return j;
}

}  // namespace

std::vector<PointStats> aggregate(const SweepPlan& plan,
                                  const std::vector<io::EvaluationRecord>& records) {
  const auto points = plan.points();
  const std::size_t per = plan.seeds.size();
  if (records.size() != points.size() * per)
    throw std::invalid_argument("aggregate: " + std::to_string(records.size()) +
                                " records for a plan of " + std::to_string(points.size() * per));
  std::vector<PointStats> out;
  for (std::size_t p = 0; p < points.size(); ++p) {
    PointStats s;
    s.x = points[p];
    s.n = static_cast<int>(per);
    std::vector<double> c, placed, score;
    double wall = 0;
    for (std::size_t k = 0; k < per; ++k) {
      const auto& r = records[p * per + k];
      wall += r.wall_time_s;
      if (!r.ok) continue;
      c.push_back(r.pore_volume_ratio);
      placed.push_back(r.placed_fraction);
      if (std::isfinite(r.pore_score)) score.push_back(r.pore_score);
    }
    s.wall_time_mean_s = wall / static_cast<double>(per);
    s.n_ok = static_cast<int>(c.size());
    const Moments mc = moments(c), ms = moments(score);
    s.mean = mc.mean;
    s.std_dev = mc.std_dev;
    s.min = mc.min;
    s.max = mc.max;
    s.placed_fraction_mean = moments(placed).mean;
    s.score_n = static_cast<int>(score.size());
    s.score_mean = ms.mean;
    s.score_std_dev = ms.std_dev;
    s.score_min = ms.min;
    s.score_max = ms.max;
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<TrendShape> trend_shapes(const SweepPlan& plan, const std::vector<PointStats>& points) {
  if (plan.axes.size() != 1) return {};
  std::vector<TrendPoint> c, score;
  for (const auto& p : points) {
    c.push_back({p.x[0], p.n_ok, p.mean, p.std_dev});
    score.push_back({p.x[0], p.score_n, p.score_mean, p.score_std_dev});
  }
  const std::string& name = plan.axes[0].name;
  return {trend_shape("pore_volume_ratio", name, c), trend_shape("pore_score", name, score)};
}

nlohmann::json sweep_json(const SweepPlan& plan, const std::vector<PointStats>& points) {
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : plan.axes)
    axes.push_back({{"name", a.name}, {"unit", variable_unit(a.name)}, {"values", a.values}});
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : points) {
    nlohmann::json vars = nlohmann::json::object();
    for (std::size_t k = 0; k < plan.axes.size(); ++k) vars[plan.axes[k].name] = p.x[k];
    pts.push_back({{"variables", vars},
                   {"n", p.n},
                   {"n_ok", p.n_ok},
                   {"mean_pore_volume_ratio", number_or_null(p.mean)},
                   {"std_pore_volume_ratio", number_or_null(p.std_dev)},
                   {"min_pore_volume_ratio", number_or_null(p.min)},
                   {"max_pore_volume_ratio", number_or_null(p.max)},
                   {"mean_placed_fraction", number_or_null(p.placed_fraction_mean)},
                   {"mean_wall_time_s", number_or_null(p.wall_time_mean_s)},
                   {"n_pore_score", p.score_n},
                   {"mean_pore_score", number_or_null(p.score_mean)},
                   {"std_pore_score", number_or_null(p.score_std_dev)},
                   {"min_pore_score", number_or_null(p.score_min)},
                   {"max_pore_score", number_or_null(p.score_max)}});
  }
  nlohmann::json out = {
      {"schema", "fracopt.sweep/1"},
      {"fidelity", plan.fidelity},
      {"seeds", plan.seeds},
      {"axes", axes},
      {"std_definition", "sample standard deviation (n_ok - 1) over successful replicas"},
      {"points", pts}};
  if (plan.axes.size() == 1) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const auto& t : trend_shapes(plan, points)) shapes.push_back(shape_json(t));
    out["shape"] = shapes;
  }
  return out;
}

SweepOutcome run_sweep(const SweepPlan& plan, EvaluationPool& pool, const RunFiles& files,
                       const std::function<void(const SweepProgress&)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepOutcome out;
  const auto requests = plan.requests();
  std::vector<std::optional<io::EvaluationRecord>> slots(requests.size());

  std::map<Key, io::EvaluationRecord> journaled;
  std::optional<io::JournalWriter> journal;
  if (!files.journal_path.empty()) {
    const bool exists = std::filesystem::exists(files.journal_path);
    if (files.resume && exists) {
      journaled = read_sweep_journal(files.journal_path, plan);
      journal = io::JournalWriter::append_to(files.journal_path);
    } else {
      // A fresh run never silently destroys a journal a forgotten --resume could have used.
      if (exists) std::filesystem::rename(files.journal_path, files.journal_path + ".old");
      journal = io::JournalWriter::create(files.journal_path, journal_header(plan));
    }
  }

  int done = 0;
  const int total = static_cast<int>(requests.size());
  std::vector<EvaluationRequest> todo;
  std::vector<std::size_t> todo_index;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const auto& q = requests[i];
    auto it = journaled.find(Key{q.x, q.fidelity, q.seed});
    if (it == journaled.end()) {
      todo.push_back(q);
      todo_index.push_back(i);
      continue;
    }
    io::EvaluationRecord r = std::move(it->second);
    journaled.erase(it);
    // Journalled before its checkpoint was removed (killed in between): it is done.
    remove_evaluation_checkpoint(files.journal_path, q);
    r.index = i;  // the plan position, whatever order the journal holds it in
    slots[i] = std::move(r);
    ++out.evaluations_from_journal;
    ++done;
    if (progress) progress({done, total, true, &*slots[i]});
  }
  out.journal_records_unused = static_cast<int>(journaled.size());

  try {
    pool.evaluate(todo, [&](std::size_t k, const EvaluationResult& res) {
      const std::size_t i = todo_index[k];
      slots[i] = make_record(i, requests[i], res, plan.objective);
      if (journal) journal->append(*slots[i]);
      remove_evaluation_checkpoint(files.journal_path, requests[i]);  // journalled: spent
      ++out.evaluations_new;
      ++done;
      if (progress) progress({done, total, false, &*slots[i]});
    });
  } catch (const StopRun& e) {
    out.completed = false;
    out.termination = std::string("stopped: ") + e.what();
  }
  if (out.termination.empty()) {
    for (auto& s : slots) {
      if (!s) throw std::logic_error("run_sweep: the pool left an evaluation unreported");
      if (!s->ok) ++out.evaluations_failed;
      out.records.push_back(std::move(*s));
    }
    out.points = aggregate(plan, out.records);
    out.completed = true;
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void write_sweep_results(const std::string& path, const design::Design& d, const SweepPlan& plan,
                         const SweepOutcome& outcome) {
  io::EvaluationTable table;
  for (const auto& n : plan.variable_names()) {
    table.variable_names.push_back(n);
    table.variable_units.push_back(variable_unit(n));
  }
  table.records = outcome.records;
  const std::string tmp = io::partial_path(path).string();
  {
    H5::H5File file = io::create_hdf5_file(tmp);
    io::write_design_echo(file, d);
    io::write_evaluation_table(file, table);
    H5::Group s = file.createGroup("/sweep");
    io::h5::write_string_attribute(s, "json", sweep_json(plan, outcome.points).dump());
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace fracopt::optimize
