// Batch proposals (docs/optimization.md, "Batch proposals"): batch_size 1 is the search as it was
// before batches; a batch of q kriging-believer proposals is q distinct points handed to the
// pool in one evaluate() call; the batch depends on the design, not on the pool; and batches
// reach the optimum in fewer rounds.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/optimize/evaluation_pool.hpp"
#include "fracopt/optimize/gaussian_process.hpp"
#include "fracopt/optimize/latin_hypercube.hpp"
#include "fracopt/optimize/multi_fidelity_gp.hpp"
#include "fracopt/optimize/optimizer.hpp"
#include "fracopt/optimize/test_functions.hpp"

namespace fo = fracopt::optimize;
namespace ft = fracopt::optimize::testing;

namespace {

// Runs every batch in request order and remembers each evaluate() call's requests: a batch of
// proposals must arrive here as one call. `slots` is what the session reads to decide whether
// to batch at all; the batches themselves must not depend on it.
class CountingPool final : public fo::EvaluationPool {
 public:
  CountingPool(fo::Evaluator e, int slots) : evaluate_(std::move(e)), slots_(slots) {}
  std::vector<fo::EvaluationResult> evaluate(const std::vector<fo::EvaluationRequest>& requests,
                                             const OnDone& on_done) override {
    calls.push_back(requests);
    std::vector<fo::EvaluationResult> out(requests.size());
    for (std::size_t k = 0; k < requests.size(); ++k) {
      out[k] = fo::evaluate_guarded(evaluate_, requests[k]);
      if (on_done) on_done(k, out[k]);
    }
    return out;
  }
  int slots() const override { return slots_; }
  std::vector<std::vector<fo::EvaluationRequest>> calls;

 private:
  fo::Evaluator evaluate_;
  int slots_;
};

// The pool call (1-based) that evaluated each screening record, in the records' order.
std::vector<int> round_of_each_record(const fo::RunSummary& s, const CountingPool& pool) {
  std::vector<int> out;
  for (const auto& r : s.records) {
    if (r.phase != "screen") continue;
    int round = 0;
    for (std::size_t c = 0; c < pool.calls.size() && round == 0; ++c)
      for (const auto& q : pool.calls[c])
        if (q.x == r.x && q.fidelity == r.fidelity && q.seed == r.seed)
          round = static_cast<int>(c) + 1;
    out.push_back(round);
  }
  return out;
}

// Pool calls up to the trace point from which the reported point keeps a true value >= 0.99 of
// the maximum to the end (the benchmark's "reached"); -1 when it never does.
int rounds_to_one_percent(const ft::TwoTierFunction& f, const fo::RunSummary& s,
                          const CountingPool& pool) {
  const auto rounds = round_of_each_record(s, pool);
  int reached = -1;
  for (const auto& t : s.trace) {
    if (f.true_high(t.x) >= 0.99 * f.optimum_value) {
      if (reached < 0 && t.evaluations > 0)
        reached = *std::max_element(rounds.begin(), rounds.begin() + t.evaluations);
    } else {
      reached = -1;
    }
  }
  return reached;
}

// FNV-1a over every record's x, objective (bits, by %a), fidelity, phase and seed.
std::uint64_t fingerprint(const fo::RunSummary& s) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&](const std::string& t) {
    for (unsigned char c : t) h = (h ^ c) * 1099511628211ULL;
  };
  char buf[64];
  for (const auto& r : s.records) {
    for (double v : r.x) {
      std::snprintf(buf, sizeof buf, "%a,", v);
      mix(buf);
    }
    std::snprintf(buf, sizeof buf, "%a;", r.objective);
    mix(buf);
    mix(r.fidelity + ";" + r.phase + ";" + std::to_string(r.seed) + "\n");
  }
  return h;
}

fo::OptimizerOptions surrogate_on_high(int budget, int q, std::uint64_t seed) {
  fo::OptimizerOptions o;
  o.algorithm = fo::Algorithm::kSurrogate;
  o.max_evaluations = budget;
  o.ladder = {"high"};
  o.confirm_candidates = 1;
  o.confirm_replicas = 1;
  o.batch_size = q;
  o.seed = seed;
  return o;
}

fo::OptimizerOptions multi_fidelity(const ft::TwoTierFunction& f, int budget, int q) {
  fo::OptimizerOptions o;
  o.algorithm = fo::Algorithm::kMultiFidelity;
  o.max_evaluations = budget;
  o.ladder = {f.low_label, "high"};
  o.fidelity_costs = {f.cost_low, f.cost_high};
  o.confirm_candidates = 1;
  o.confirm_replicas = 2;
  o.batch_size = q;
  o.seed = 2;
  return o;
}

double distance(const std::vector<double>& a, const std::vector<double>& b,
                const std::vector<fo::Variable>& vars) {
  double d2 = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double t = (a[i] - b[i]) / (vars[i].hi - vars[i].lo);
    d2 += t * t;
  }
  return std::sqrt(d2);
}

}  // namespace

// The runs: the serial and the pooled surrogate on the noisy function (budget 24, seed 3), the
// serial and the pooled multi_fidelity on the 2-D two-tier function (budget 15, seed 2, its own
// stop). Bits depend on the arithmetic: other flags (the debug and sanitize builds) round
// differently, and so does a host whose vectors are wider (FRACOPT_NATIVE: Eigen's 512-bit
// packets sum a dot product in another order than its 256-bit ones).
struct BatchSizeOneFingerprints {
  std::uint64_t surrogate;
  std::size_t multi_fidelity_records;
  const char* multi_fidelity_termination;
  std::uint64_t multi_fidelity;
};
#if defined(__AVX512F__)
// Taken on an AVX-512 host (AMD EPYC, znver3) at 11a58da with the surrogate's opt-in stop (off
// here, so the q = 1 path is the one below): they pin that q = 1 stays as it is on such hosts.
// That it is the search from before batches was shown on the AVX2 host, with the values below.
constexpr BatchSizeOneFingerprints kBatchSizeOne{
    10410305454636447215ULL, 22,
    "expected improvement 0.00055 below 1 x the high tier's noise std-dev 0.000809 at 3 "
    "proposals in a row",
    12304401997817605695ULL};
#else
// Taken from 81b66da (before batch_size existed) on the AVX2 hosts (AMD EPYC, no AVX-512).
constexpr BatchSizeOneFingerprints kBatchSizeOne{
    6962584171357384090ULL, 26,
    "expected improvement 0.000835 below 1 x the high tier's noise std-dev 0.00412 at 3 "
    "proposals in a row",
    11007515640498023144ULL};
#endif

TEST(BatchProposals, BatchSizeOneIsTheSearchBeforeBatches) {
#ifndef NDEBUG
  GTEST_SKIP() << "fingerprints are of the Release build's arithmetic";
#else
  const auto f = ft::make_test_function(ft::TestFunctionKind::kNoisy);
  fo::OptimizerOptions o;
  o.algorithm = fo::Algorithm::kSurrogate;
  o.max_evaluations = 24;
  o.seed = 3;
  ASSERT_EQ(o.batch_size, 1);  // the default
  const fo::Optimizer opt(f.variables, o);
  const auto serial = opt.run(ft::make_evaluator(f));
  CountingPool pool(ft::make_evaluator(f), 3);
  const auto pooled = opt.run(pool);
  EXPECT_EQ(serial.records.size(), 33u);
  EXPECT_EQ(fingerprint(serial), kBatchSizeOne.surrogate);
  EXPECT_EQ(fingerprint(pooled), kBatchSizeOne.surrogate);

  const auto g = ft::make_two_tier_function(2);
  const fo::Optimizer mf(g.variables, multi_fidelity(g, 15, 1));
  const auto m_serial = mf.run(ft::make_evaluator(g));
  CountingPool m_pool(ft::make_evaluator(g), 3);
  const auto m_pooled = mf.run(m_pool);
  EXPECT_EQ(m_serial.records.size(), kBatchSizeOne.multi_fidelity_records);
  EXPECT_EQ(m_serial.termination, kBatchSizeOne.multi_fidelity_termination);
  EXPECT_EQ(fingerprint(m_serial), kBatchSizeOne.multi_fidelity);
  EXPECT_EQ(fingerprint(m_pooled), kBatchSizeOne.multi_fidelity);
#endif
}

// The kriging believer's fantasy: conditioning on the posterior mean at x keeps the
// hyper-parameters and the mean, and takes the latent std-dev at x down to the noise level
// (sn^2 v / (sn^2 + v) <= sn^2 for prior variance v).
TEST(BatchProposals, TheFantasyKeepsTheMeanAndShrinksTheVarianceToTheNoise) {
  const auto f = ft::make_two_tier_function(2, 0.02, 0.02);
  const auto pts = fo::latin_hypercube(12, 2, 4);
  Eigen::MatrixXd x(12, 2);
  Eigen::VectorXd y(12);
  for (int i = 0; i < 12; ++i) {
    x.row(i) << pts[i][0], pts[i][1];
    std::vector<double> m = {
        f.variables[0].lo + pts[i][0] * (f.variables[0].hi - f.variables[0].lo),
        f.variables[1].lo + pts[i][1] * (f.variables[1].hi - f.variables[1].lo)};
    y[i] = f.value(m, "high", 1);
  }
  fo::GaussianProcess gp;
  gp.fit(x, y, fo::Kernel::kMatern52);
  const Eigen::Vector2d at(0.9, 0.05), away(0.3, 0.6);  // in a gap of the design
  const auto before = gp.predict(at), before_away = gp.predict(away);
  const Eigen::VectorXd theta = gp.theta();
  ASSERT_GT(before.std_dev, gp.noise_std_dev());
  gp.condition(at, before.mean);
  const auto after = gp.predict(at);
  EXPECT_EQ(gp.theta(), theta);
  EXPECT_NEAR(after.mean, before.mean, 1e-9);
  EXPECT_NEAR(gp.predict(away).mean, before_away.mean, 1e-9);
  EXPECT_LE(after.std_dev, gp.noise_std_dev() * (1 + 1e-9));
  EXPECT_LT(after.std_dev, before.std_dev);

  // Co-kriging: a high fantasy takes the high tier's std-dev to its noise; a low one leaves the
  // high tier's std-dev above that but below where it was.
  const auto lo_pts = fo::latin_hypercube(10, 2, 5), hi_pts = fo::latin_hypercube(4, 2, 6);
  Eigen::MatrixXd xl(10, 2), xh(4, 2);
  Eigen::VectorXd yl(10), yh(4);
  auto model = [&](const std::vector<double>& u) {
    return std::vector<double>{f.variables[0].lo + u[0] * (f.variables[0].hi - f.variables[0].lo),
                               f.variables[1].lo + u[1] * (f.variables[1].hi - f.variables[1].lo)};
  };
  for (int i = 0; i < 10; ++i) {
    xl.row(i) << lo_pts[i][0], lo_pts[i][1];
    yl[i] = f.value(model(lo_pts[i]), "low", 1);
  }
  for (int i = 0; i < 4; ++i) {
    xh.row(i) << hi_pts[i][0], hi_pts[i][1];
    yh[i] = f.value(model(hi_pts[i]), "high", 1);
  }
  fo::MultiFidelityGp mf;
  mf.fit(xl, yl, xh, yh, fo::Kernel::kMatern52);
  const auto p0 = mf.predict_both(at);
  fo::MultiFidelityGp high = mf, low = mf;
  high.condition(at, p0.high.mean, 1);
  low.condition(at, p0.low.mean, 0);
  EXPECT_NEAR(high.predict(at).mean, p0.high.mean, 1e-9);
  EXPECT_NEAR(low.predict(at).mean, p0.high.mean, 1e-9);
  EXPECT_LE(high.predict(at).std_dev, mf.noise_std_dev(1) * (1 + 1e-9));
  EXPECT_LT(low.predict(at).std_dev, p0.high.std_dev);
  EXPECT_LE(low.predict_both(at).low.std_dev, mf.noise_std_dev(0) * (1 + 1e-9));
}

// Each round's q proposals reach the pool as one evaluate() call, q distinct points (none two
// within the duplicate distance, 1e-3 normalised), and the budget cuts the last batch.
TEST(BatchProposals, ABatchIsOnePoolCallOfDistinctPoints) {
  const auto f = ft::make_two_tier_function(2);
  for (const int q : {2, 4}) {
    SCOPED_TRACE("q " + std::to_string(q));
    const int budget = 23;
    const fo::Optimizer opt(f.variables, surrogate_on_high(budget, q, 1));
    CountingPool pool(ft::make_evaluator(f), 2);
    const auto s = opt.run(pool);
    ASSERT_TRUE(s.completed);
    const int n0 = 8;  // the initial design: min(max(2d + 2, 8), budget / 2)
    int screened = 0;
    std::size_t c = 0;
    ASSERT_EQ(pool.calls.at(0).size(), static_cast<std::size_t>(n0));
    screened += n0;
    for (c = 1; screened < budget; ++c) {
      const auto& call = pool.calls.at(c);
      const int expect = std::min(q, budget - screened);
      ASSERT_EQ(call.size(), static_cast<std::size_t>(expect)) << "call " << c;
      for (std::size_t i = 0; i < call.size(); ++i)
        for (std::size_t j = i + 1; j < call.size(); ++j)
          EXPECT_GE(distance(call[i].x, call[j].x, f.variables), 1e-3) << "call " << c;
      screened += expect;
    }
    int screen_records = 0;
    for (const auto& r : s.records) screen_records += r.phase == "screen";
    EXPECT_EQ(screen_records, budget);
  }

  // multi_fidelity: one call per round as well, each point at its own tier.
  const fo::Optimizer mf(f.variables, multi_fidelity(f, 15, 3));
  CountingPool pool(ft::make_evaluator(f), 2);
  const auto s = mf.run(pool);
  ASSERT_TRUE(s.completed);
  ASSERT_GE(pool.calls.size(), 4u);
  // Calls 0 and 1 are the two initial designs; the proposal rounds follow, 3 points each
  // (cut by the budget or the stop only at the end), then the confirmation.
  std::size_t rounds = 0;
  for (std::size_t c = 2; c + 1 < pool.calls.size(); ++c) {
    const auto& call = pool.calls[c];
    EXPECT_LE(call.size(), 3u) << "call " << c;
    if (call.size() < 3) continue;  // a batch cut by the budget
    ++rounds;
    for (std::size_t i = 0; i < call.size(); ++i)
      for (std::size_t j = i + 1; j < call.size(); ++j)
        EXPECT_GE(distance(call[i].x, call[j].x, f.variables), 1e-3) << "call " << c;
  }
  EXPECT_GE(rounds, 2u);
  EXPECT_LE(s.screen_cost, 15 + 1e-9);
}

// The batch comes from the design, not the pool: the serial run and runs on pools of 2 and 7
// slots make the same evaluations with the same scores (what
// MpiRun.OptimizeOnThreeRanksEqualsTheSerialRun pins for mpirun).
TEST(BatchProposals, TheBatchDoesNotDependOnThePoolsSlots) {
  const auto f = ft::make_two_tier_function(2);
  for (const bool multi : {false, true}) {
    SCOPED_TRACE(multi ? "multi_fidelity" : "surrogate");
    const auto o = multi ? multi_fidelity(f, 12, 3) : surrogate_on_high(17, 3, 2);
    const fo::Optimizer opt(f.variables, o);
    const auto serial = opt.run(ft::make_evaluator(f));
    CountingPool two(ft::make_evaluator(f), 2), seven(ft::make_evaluator(f), 7);
    const auto a = opt.run(two), b = opt.run(seven);
    EXPECT_EQ(fingerprint(a), fingerprint(serial));
    EXPECT_EQ(fingerprint(b), fingerprint(serial));
    EXPECT_EQ(a.best_x, serial.best_x);
    EXPECT_EQ(serial.termination, b.termination);
  }
}

// On the 2-D multimodal function (the two-tier function's high tier, searched alone), the
// serial surrogate needs n proposals after its initial design to reach 1 % of the optimum; with
// batches of q the proposal rounds to 1 % fall. A property of the method over seeds, not of each
// seed: which seed needs how many rounds moves with the host's arithmetic (at 81b66da's three
// seeds on the AVX2 host, serial n -> rounds at q = 2, 4: 12 -> 8, 4; 15 -> 10, 7; 9 -> 9, 3; on
// an AVX-512 host seed 3 went 9 -> 13 at q = 2). So, over seeds: the median rounds at q = 2
// are at most the median serial proposals, at q = 4 at most those at q = 2, and at least 80 %
// of the runs reach 1 % within the budget at every q, over twenty seeds. A run that never
// reaches counts as the budget.
TEST(BatchProposals, BatchesReachTheOptimumInFewerRounds) {
#ifndef NDEBUG
  GTEST_SKIP() << "30 searches: a Release-build test (the sanitizer leg runs the other batch "
                  "tests)";
#endif
  const auto f = ft::make_two_tier_function(2);
  const int budget = 40, kSeeds = 20;
  std::vector<double> rounds[3];  // q = 1 (serial proposals), 2, 4
  int reached[3] = {0, 0, 0};
  const int qs[3] = {1, 2, 4};
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    for (int k = 0; k < 3; ++k) {
      CountingPool pool(ft::make_evaluator(f), 4);
      const auto run = fo::Optimizer(f.variables, surrogate_on_high(budget, qs[k], seed)).run(pool);
      const int r = rounds_to_one_percent(f, run, pool);
      if (r > 0) ++reached[k];
      rounds[k].push_back(r > 0 ? r - 1 : budget);  // the initial design is round 1
    }
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  const double m1 = median(rounds[0]), m2 = median(rounds[1]), m4 = median(rounds[2]);
  SCOPED_TRACE("median rounds to 1 %: q 1 " + std::to_string(m1) + ", q 2 " + std::to_string(m2) +
               ", q 4 " + std::to_string(m4));
  std::printf(
      "median proposal rounds to 1 %%: q 1 %.1f, q 2 %.1f, q 4 %.1f; reached in %d, %d, %d "
      "of %d\n",
      m1, m2, m4, reached[0], reached[1], reached[2], kSeeds);
  EXPECT_LE(m2, m1);
  EXPECT_LE(m4, m2);
  EXPECT_LT(m4, m1);
  for (int k = 0; k < 3; ++k) EXPECT_GE(reached[k], kSeeds * 8 / 10) << "q " << qs[k];
}

TEST(BatchProposals, OptionRules) {
  fo::OptimizerOptions o;
  o.algorithm = fo::Algorithm::kSurrogate;
  o.batch_size = 4;
  std::string err;
  EXPECT_TRUE(o.is_valid(&err)) << err;
  o.batch_size = 0;
  EXPECT_FALSE(o.is_valid(&err));
  EXPECT_EQ(err, "batch_size: must be >= 1, got 0");
  o.batch_size = 2;
  o.algorithm = fo::Algorithm::kLnBobyqa;
  EXPECT_FALSE(o.is_valid(&err));
  EXPECT_EQ(err,
            "batch_size: must be 1 unless the algorithm is surrogate or multi_fidelity, got 2 "
            "(algorithm LN_BOBYQA)");
  o.batch_size = 1;
  EXPECT_TRUE(o.is_valid(&err)) << err;
  o.algorithm = fo::Algorithm::kAuto;  // resolves to the surrogate at this budget
  o.batch_size = 3;
  EXPECT_TRUE(o.is_valid(&err)) << err;
}
