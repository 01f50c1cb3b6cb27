#include "evaluation_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>

#include "fracopt/design/errors.hpp"
#include "fracopt/optimize/evaluation_checkpoint.hpp"
#include "fracopt/optimize/evaluation_pool.hpp"

namespace fracopt::optimize::detail {
namespace {

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

nlohmann::json journal_header(const std::vector<Variable>& vars, const OptimizerOptions& o) {
  nlohmann::json v = nlohmann::json::array();
  for (const auto& var : vars) v.push_back({{"name", var.name}, {"lo", var.lo}, {"hi", var.hi}});
  return {{"variables", v},
          {"algorithm", to_string(resolve_algorithm(o))},
          {"seed", o.seed},
          {"ladder", o.ladder},
          {"screen_replicas", o.screen_replicas},
          {"common_random_numbers", o.common_random_numbers}};
}

}  // namespace

EvaluationSession::EvaluationSession(const std::vector<Variable>& variables,
                                     const OptimizerOptions& options, const Evaluator& evaluate,
                                     const RunFiles& files,
                                     const std::function<void(const Progress&)>& progress)
    : variables_(variables), options_(options), evaluate_(evaluate), progress_(progress) {
  if (files.journal_path.empty()) return;
  journal_path_ = files.journal_path;
  const bool exists = std::filesystem::exists(files.journal_path);
  if (files.resume && exists) {
    io::JournalContents j = io::read_journal(files.journal_path);
    std::vector<std::string> names;
    for (const auto& v : j.header.value("variables", nlohmann::json::array()))
      names.push_back(v.value("name", ""));
    std::vector<std::string> ours;
    for (const auto& v : variables_) ours.push_back(v.name);
    if (names != ours)
      throw InputError(files.journal_path + ": the journal's variables (" +
                       nlohmann::json(names).dump() + ") are not this run's (" +
                       nlohmann::json(ours).dump() + ")");
    for (auto& r : j.records) {
      if (r.x.size() != variables_.size())
        throw InputError(files.journal_path + ": record " + std::to_string(r.index) + " has " +
                         std::to_string(r.x.size()) + " variables");
      next_index_ = std::max(next_index_, r.index + 1);
      Key k{r.x, r.fidelity, r.seed};
      journal_cache_.emplace(std::move(k), std::move(r));
    }
    journal_ = io::JournalWriter::append_to(files.journal_path);
  } else {
    // A fresh run never silently destroys a journal a forgotten --resume could have used.
    if (exists) std::filesystem::rename(files.journal_path, files.journal_path + ".old");
    journal_ = io::JournalWriter::create(files.journal_path, journal_header(variables_, options_));
  }
}

std::vector<double> EvaluationSession::to_model(const std::vector<double>& u) const {
  std::vector<double> x(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const double c = std::clamp(u[i], 0.0, 1.0);
    x[i] = variables_[i].lo + c * (variables_[i].hi - variables_[i].lo);
  }
  return x;
}

std::vector<double> EvaluationSession::to_unit(const std::vector<double>& x) const {
  std::vector<double> u(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    u[i] = (x[i] - variables_[i].lo) / (variables_[i].hi - variables_[i].lo);
  return u;
}

std::vector<std::uint64_t> EvaluationSession::seeds(const std::vector<double>& x, int replicas,
                                                    std::uint64_t offset) const {
  std::uint64_t base = options_.seed + offset;
  if (!options_.common_random_numbers) {
    std::uint64_t h = options_.seed;
    for (double v : x) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &v, sizeof bits);
      h = splitmix64(h ^ bits);
    }
    base = h + offset;
  }
  std::vector<std::uint64_t> s(replicas);
  for (int r = 0; r < replicas; ++r) s[r] = base + static_cast<std::uint64_t>(r);
  return s;
}

double EvaluationSession::penalty() const {
  if (!any_ok_) return options_.failure_value;
  return std::min(options_.failure_value,
                  worst_ok_ - options_.failure_margin * (best_ok_ - worst_ok_));
}

io::EvaluationRecord EvaluationSession::new_record(const EvaluationRequest& req,
                                                   const EvaluationResult& res,
                                                   const std::string& phase) {
  io::EvaluationRecord rec;
  rec.index = next_index_++;
  rec.phase = phase;
  rec.x = req.x;
  rec.fidelity = req.fidelity;
  rec.seed = req.seed;
  rec.wall_time_s = res.wall_time_s;
  rec.ok = res.status == EvaluationResult::Status::kOk;
  rec.pore_volume_ratio = res.pore_volume_ratio;
  rec.placed_fraction = res.placed_fraction;
  rec.pore_score = res.pore_score;
  rec.diagnostic = res.diagnostic;
  rec.summary_json = res.summary_json;
  rec.objective = rec.ok ? options_.objective.value(res) : penalty();
  return rec;
}

const io::EvaluationRecord& EvaluationSession::evaluate_one(const std::vector<double>& x,
                                                            const std::string& fidelity,
                                                            std::uint64_t seed,
                                                            const std::string& phase) {
  Key key{x, fidelity, seed};
  if (auto it = used_.find(key); it != used_.end()) {
    ++hits_;
    return *it->second;
  }
  std::unique_ptr<io::EvaluationRecord> rec;
  if (auto it = journal_cache_.find(key); it != journal_cache_.end()) {
    rec = std::make_unique<io::EvaluationRecord>(std::move(it->second));
    journal_cache_.erase(it);
    // A failure is scored where the run reaches it (the serial run's score); a batched run
    // journals the score known when the evaluation finished (docs/mpi.md).
    if (!rec->ok) rec->objective = penalty();
    // Journalled before its checkpoint was removed (killed in between): it is done.
    remove_evaluation_checkpoint(journal_path_, {x, fidelity, seed});
    ++replayed_;
  } else if (auto pf = prefetched_.find(key); pf != prefetched_.end()) {
    rec = std::make_unique<io::EvaluationRecord>(std::move(pf->second));
    prefetched_.erase(pf);
    rec->phase = phase;
    // Scored now, as the serial run scores it; the journal holds the score at completion.
    rec->objective = rec->ok ? options_.objective.value(*rec) : penalty();
    ++new_;
  } else {
    const EvaluationRequest req{x, fidelity, seed};
    rec = std::make_unique<io::EvaluationRecord>(
        new_record(req, evaluate_guarded(evaluate_, req), phase));
    if (journal_) journal_->append(*rec);
    remove_evaluation_checkpoint(journal_path_, req);  // journalled: its checkpoint is spent
    ++new_;
  }
  if (!rec->ok) ++failed_;
  if (rec->ok) {
    if (!any_ok_) worst_ok_ = best_ok_ = rec->objective;
    worst_ok_ = std::min(worst_ok_, rec->objective);
    best_ok_ = std::max(best_ok_, rec->objective);
    any_ok_ = true;
  }
  const io::EvaluationRecord* ptr = rec.get();
  used_.emplace(std::move(key), std::move(rec));
  order_.push_back(ptr);
  if (progress_) {
    Progress p{phase, static_cast<int>(order_.size()), options_.max_evaluations, best_value_, ptr};
    progress_(p);
  }
  return *ptr;
}

void EvaluationSession::prefetch(const std::vector<EvaluationRequest>& requests,
                                 const std::string& phase) {
  if (!pool_ || pool_->slots() < 2) return;
  std::vector<EvaluationRequest> todo;
  std::set<Key> seen;
  for (const auto& q : requests) {
    Key key{q.x, q.fidelity, q.seed};
    if (used_.count(key) || journal_cache_.count(key) || prefetched_.count(key)) continue;
    if (seen.insert(key).second) todo.push_back(q);
  }
  if (todo.empty()) return;
  pool_->evaluate(todo, [&](std::size_t i, const EvaluationResult& res) {
    io::EvaluationRecord rec = new_record(todo[i], res, phase);
    if (journal_) journal_->append(rec);
    remove_evaluation_checkpoint(journal_path_, todo[i]);
    prefetched_.emplace(Key{rec.x, rec.fidelity, rec.seed}, std::move(rec));
  });
}

void EvaluationSession::prefetch_screen(const std::vector<std::vector<double>>& us, int tier) {
  std::vector<TierPoint> points;
  points.reserve(us.size());
  for (const auto& u : us) points.push_back({u, tier});
  prefetch_screen(points);
}

void EvaluationSession::prefetch_screen(const std::vector<TierPoint>& points) {
  if (!pool_ || pool_->slots() < 2) return;
  std::vector<EvaluationRequest> batch;
  std::set<Key> counted;
  double used = screen_cost_;
  // The budget rule of screen(), applied ahead: a point whose new evaluations would pass the
  // budget ends the batch, as it ends the serial search.
  for (const auto& [u, tier] : points) {
    const std::string& fid = options_.ladder.at(static_cast<std::size_t>(tier));
    const double cost = tier_cost_.at(static_cast<std::size_t>(tier));
    const std::vector<double> x = to_model(u);
    const auto s = seeds(x, options_.screen_replicas, 0);
    int need = 0;
    for (auto seed : s)
      if (!used_.count(Key{x, fid, seed}) && !counted.count(Key{x, fid, seed})) ++need;
    if (used + need * cost > options_.max_evaluations + 1e-9) break;
    used += need * cost;
    for (auto seed : s) {
      counted.insert(Key{x, fid, seed});
      batch.push_back({x, fid, seed});
    }
  }
  prefetch(batch, "screen");
}

void EvaluationSession::set_tier_costs(const std::vector<double>& costs) {
  tier_cost_ = costs;
  tier_used_.resize(costs.size(), 0);
  tier_wall_.resize(costs.size(), 0.0);
}

double EvaluationSession::mean_wall_time(int tier) const {
  const auto t = static_cast<std::size_t>(tier);
  if (t >= tier_used_.size() || tier_used_[t] == 0) return 0.0;
  return tier_wall_[t] / tier_used_[t];
}

int EvaluationSession::tier_evaluations(int tier) const {
  const auto t = static_cast<std::size_t>(tier);
  return t < tier_used_.size() ? tier_used_[t] : 0;
}

PointValue EvaluationSession::summarise(std::vector<const io::EvaluationRecord*> recs) const {
  PointValue v;
  for (const auto* r : recs) {
    v.objective += r->objective;
    v.placed_fraction += r->ok ? r->placed_fraction : 0.0;
  }
  v.objective /= static_cast<double>(recs.size());
  v.placed_fraction /= static_cast<double>(recs.size());
  v.feasible =
      !constrained() || v.placed_fraction >= options_.min_placed_fraction - options_.constraint_tol;
  v.replicas = std::move(recs);
  return v;
}

PointValue EvaluationSession::screen(const std::vector<double>& u, int tier) {
  const std::vector<double> x = to_model(u);
  const auto t = static_cast<std::size_t>(tier);
  const std::string& fid = options_.ladder.at(t);
  const double cost = tier_cost_.at(t);
  const auto s = seeds(x, options_.screen_replicas, 0);
  int need = 0;
  for (auto seed : s)
    if (!used_.count(Key{x, fid, seed})) ++need;
  if (screen_cost_ + need * cost > options_.max_evaluations + 1e-9) throw BudgetReached{};
  std::vector<const io::EvaluationRecord*> recs;
  for (auto seed : s) {
    const bool fresh = !used_.count(Key{x, fid, seed});
    recs.push_back(&evaluate_one(x, fid, seed, "screen"));
    if (fresh) tier_wall_[t] += recs.back()->wall_time_s;
  }
  screen_used_ += need;
  screen_cost_ += need * cost;
  tier_used_[t] += need;
  PointValue v = summarise(std::move(recs));
  if (need > 0 && !screened_index_.count({x, tier})) {
    screened_index_.emplace(std::make_pair(x, tier), screened_.size());
    screened_.push_back({to_unit(x), v, tier});
    const bool top = t + 1 == tier_cost_.size();
    if (top && v.feasible && (best_x_.empty() || v.objective > best_value_)) {
      best_x_ = x;
      best_value_ = v.objective;
    }
  }
  return v;
}

PointValue EvaluationSession::confirm(const std::vector<double>& x, const std::string& fidelity,
                                      const std::vector<std::uint64_t>& s) {
  std::vector<const io::EvaluationRecord*> recs;
  for (auto seed : s) recs.push_back(&evaluate_one(x, fidelity, seed, "confirm"));
  return summarise(std::move(recs));
}

void EvaluationSession::push_trace(const std::vector<double>& x_model) {
  trace_.push_back({screen_used_, x_model, tier_used_.back(), screen_cost_});
}

void EvaluationSession::fill_counts(RunSummary* s) const {
  s->evaluations_new = new_;
  s->evaluations_from_journal = replayed_;
  s->evaluations_failed = failed_;
  s->cache_hits = hits_;
  s->screen_cost = screen_cost_;
  s->tiers.clear();
  if (tier_cost_.size() < 2) return;  // one tier: the counts above say it all
  for (std::size_t t = 0; t < tier_cost_.size(); ++t)
    s->tiers.push_back(
        {options_.ladder.at(t), tier_used_[t], tier_cost_[t], mean_wall_time(static_cast<int>(t))});
}

std::vector<io::EvaluationRecord> EvaluationSession::records() const {
  std::vector<io::EvaluationRecord> out;
  out.reserve(order_.size());
  for (const auto* r : order_) out.push_back(*r);
  return out;
}

}  // namespace fracopt::optimize::detail
