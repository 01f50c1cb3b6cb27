// The report's surrogate sections (issue 17) from a results file written by the optimizer's own
// writer (optimize::write_results): partial-dependence charts, a bound warning for an optimum on
// a bound, the termination and the multi-fidelity tiers; the curves drawn are those of
// optimize::partial_dependence on the same records.
#include "fracopt/report/surrogate_report.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include "fracopt/design/load.hpp"
#include "fracopt/io/results_extras.hpp"
#include "fracopt/optimize/optimizer.hpp"
#include "fracopt/optimize/surrogate_analysis.hpp"
#include "fracopt/report/gnuplot.hpp"
#include "fracopt/report/report.hpp"

namespace {

namespace fs = std::filesystem;
namespace fo = fracopt::optimize;
using namespace fracopt::report;
using nlohmann::json;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// The tiny CI design (tests/optimize) searching velocity and gap with multi_fidelity.
fracopt::design::Design multi_fidelity_design() {
  json d = json::parse(slurp(fs::path(FRACOPT_SOURCE_DIR) / "tests/optimize/tiny-optimize.json"));
  d["optimization"] = {{"variables", {{"velocity_m_s", {0.03, 0.06}}, {"gap_s", {0.01, 0.05}}}},
                       {"algorithm", "multi_fidelity"},
                       {"max_evaluations", 10},
                       {"ladder", {"screening", "standard"}},
                       {"fidelity_costs", {0.2, 1.0}}};
  return fracopt::design::parse_design(d.dump(), "mf-test.json");
}

// The high tier rises towards the upper velocity bound and peaks inside the gap's range; the
// low tier is a biased, tilted copy (as a cheaper preset would be).
double f_high(double u0, double u1) {
  return 0.5 + 0.3 * u0 - 0.2 * (u1 - 0.4) * (u1 - 0.4);
}
double f_low(double u0, double u1) {
  return 0.8 * f_high(u0, u1) + 0.1 + 0.05 * u1;
}

class SurrogateReport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fracopt_surrogate_report_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A finished multi_fidelity run as RunSummary holds it: 15 low-tier points and a failed one,
  // 5 high-tier points, the best confirmed with two more seeds; optimum at velocity u0_opt.
  fo::RunSummary summary(double u0_opt) const {
    fo::RunSummary s;
    s.completed = true;
    s.algorithm = "multi_fidelity";
    s.termination =
        "expected improvement 0.0001 below 1 x the high tier's noise std-dev 0.002 at 3 "
        "proposals in a row";
    s.nlopt_result = "n/a";
    s.variables = {{"velocity_m_s", 0.03, 0.06}, {"gap_s", 0.01, 0.05}};
    const auto model = [&](double u0, double u1) {
      return std::vector<double>{0.03 + 0.03 * u0, 0.01 + 0.04 * u1};
    };
    std::uint64_t index = 0;
    const auto add = [&](const char* phase, const char* fid, double u0, double u1,
                         std::uint64_t seed, bool ok) {
      fracopt::io::EvaluationRecord r;
      r.index = index++;
      r.phase = phase;
      r.x = model(u0, u1);
      r.fidelity = fid;
      r.seed = seed;
      r.ok = ok;
      const double v = std::string(fid) == "screening" ? f_low(u0, u1) : f_high(u0, u1);
      r.pore_volume_ratio = ok ? v : NAN;
      r.placed_fraction = ok ? 0.9 : NAN;
      r.pore_score = ok ? 0.5 * v : NAN;
      r.objective = ok ? v : 0.0;  // the documented penalty: min(failure_value = 0, ...)
      r.wall_time_s = std::string(fid) == "screening" ? 2.0 : 10.0;
      if (!ok) r.diagnostic = "unstable";
      s.records.push_back(r);
    };
    for (int i = 0; i < 15; ++i)
      add("screen", "screening", i / 14.0, ((7 * i) % 15) / 14.0, 1, true);
    add("screen", "screening", 0.05, 0.9, 1, false);
    for (const auto& [u0, u1] : std::vector<std::pair<double, double>>{
             {0.1, 0.2}, {0.5, 0.8}, {0.3, 0.5}, {0.8, 0.3}, {u0_opt, 0.4}})
      add("screen", "standard", u0, u1, 1, true);
    add("confirm", "standard", u0_opt, 0.4, 2, true);
    add("confirm", "standard", u0_opt, 0.4, 3, true);
    s.best_x = model(u0_opt, 0.4);
    s.best_value = f_high(u0_opt, 0.4);
    s.best_std_dev = 0.0;
    s.best_replicas = 3;
    s.best_fidelity = "standard";
    s.best_feasible = true;
    s.screen_best_x = s.best_x;
    s.screen_best_value = s.best_value;
    s.evaluations_new = s.records.size();
    s.evaluations_failed = 1;
    s.tiers = {{"screening", 16, 0.2, 2.0}, {"standard", 5, 1.0, 10.0}};
    s.screen_cost = 16 * 0.2 + 5;
    return s;
  }

  fs::path write(const fo::RunSummary& s) const {
    const fs::path path = dir_ / "optimize.h5";
    const auto d = multi_fidelity_design();
    fo::write_results(path.string(), s,
                      [&](H5::H5File& file) { fracopt::io::write_design_echo(file, d); });
    return path;
  }

  fs::path dir_;
};

TEST_F(SurrogateReport, CurvesAreThoseOfPartialDependenceOnTheRunsRecords) {
  const fo::RunSummary s = summary(1.0);
  const ReportInput in = read_report_input(write(s));
  // The reader gives the objective the search saw, the failed row's penalty included.
  ASSERT_TRUE(in.extra.evaluations);
  const auto records = records_of(*in.extra.evaluations);
  ASSERT_EQ(records.size(), s.records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(records[i].objective, s.records[i].objective) << i;
    EXPECT_EQ(records[i].fidelity, s.records[i].fidelity) << i;
    EXPECT_EQ(records[i].x, s.records[i].x) << i;
  }

  const RunAnalysis a = analyse_run(in);
  ASSERT_TRUE(a.available) << a.reason;
  EXPECT_TRUE(a.co_kriging) << a.model;  // 4 distinct high-tier points: co-kriging
  EXPECT_EQ(a.ladder, (std::vector<std::string>{"screening", "standard"}));
  // The same computation straight from the run's own records.
  const auto surrogate = fo::fit_run_surrogate(s.variables, s.records, a.ladder);
  EXPECT_EQ(a.model, surrogate.description);
  const auto expected = fo::partial_dependence(surrogate.predict, s.variables);
  ASSERT_EQ(a.partial_dependence.size(), expected.size());
  for (std::size_t v = 0; v < expected.size(); ++v) {
    EXPECT_EQ(a.partial_dependence[v].variable, expected[v].variable);
    ASSERT_EQ(a.partial_dependence[v].x.size(), expected[v].x.size());
    for (std::size_t g = 0; g < expected[v].x.size(); ++g) {
      EXPECT_NEAR(a.partial_dependence[v].mean[g], expected[v].mean[g], 1e-12);
      EXPECT_NEAR(a.partial_dependence[v].band[g], expected[v].band[g], 1e-12);
    }
    // The chart's data file is those numbers: x, mean, mean - band, mean + band.
    const auto chart = charts::partial_dependence(a, v, "pore volume ratio C");
    ASSERT_TRUE(chart);
    std::ostringstream want;
    const auto& pd = a.partial_dependence[v];
    for (std::size_t g = 0; g < pd.x.size(); ++g)
      want << gnuplot_number(pd.x[g]) << ' ' << gnuplot_number(pd.mean[g]) << ' '
           << gnuplot_number(pd.mean[g] - pd.band[g]) << ' '
           << gnuplot_number(pd.mean[g] + pd.band[g]) << '\n';
    ASSERT_FALSE(chart->data.empty());
    EXPECT_EQ(chart->data[0].first, "pd.dat");
    EXPECT_EQ(chart->data[0].second, want.str());
    EXPECT_EQ(chart->name, v == 0 ? "pd_v" : "pd_gap");
  }
}

TEST_F(SurrogateReport, OptimumOnABoundGivesAWarningAndEveryVariableAChart) {
  const fs::path out = dir_ / "report";
  const auto written = write_report(write(summary(1.0)), out);
  const std::string md = slurp(written.markdown);
  const std::string html = slurp(written.html);
  // For looking at the page by hand: FRACOPT_REPORT_SAMPLE_DIR=/tmp/x keeps a copy.
  if (const char* keep = std::getenv("FRACOPT_REPORT_SAMPLE_DIR"))
    fs::copy(out, keep, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  // The warning: velocity at its upper bound, with what widening it needs.
  EXPECT_NE(md.find("Bound warning: velocity\\_m\\_s sits at its upper bound 0.06"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("/optimization/variables/velocity\\_m\\_s = \\[0.03, 0.063\\]"),
            std::string::npos);
  EXPECT_NE(html.find("<p class=\"note\">Bound warning: velocity_m_s sits at its upper bound"),
            std::string::npos);
  EXPECT_EQ(md.find("Bound warning: gap"), std::string::npos);  // the gap's optimum is inside
  // Model and band in the caption; the termination; the tiers with their cost.
  EXPECT_NE(md.find("co-kriging of screening (16 points, 16 evaluations) and standard (5 points, 7 "
                    "evaluations)"),
            std::string::npos);
  EXPECT_NE(md.find("Band: ± the averaged posterior std-dev (1 σ)"), std::string::npos);
  EXPECT_NE(md.find("the co-kriging model of both tiers"), std::string::npos);
  EXPECT_NE(md.find("The multi\\_fidelity search ended: expected improvement 0.0001 below 1 x"),
            std::string::npos);
  EXPECT_NE(md.find("| low | screening | 16 | 0.2 | 3.2 | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| high | standard | 5 | 1 | 5 | 10 |"), std::string::npos);
  EXPECT_NE(md.find("| total |  |  |  | 8.2 of 10 |  |"), std::string::npos);
  if (!Gnuplot().available()) GTEST_SKIP() << "gnuplot not installed: charts not drawn";
  for (const char* chart : {"charts/pd_v.svg", "charts/pd_gap.svg"}) {
    EXPECT_TRUE(fs::exists(out / chart)) << chart;
    EXPECT_NE(md.find(chart), std::string::npos) << chart;
  }
  EXPECT_NE(md.find("Partial dependence on inlet velocity (m/s)"), std::string::npos);
  EXPECT_NE(md.find("Partial dependence on pulse gap (model s)"), std::string::npos);
}

TEST_F(SurrogateReport, OptimumInsideTheBoxGivesNoWarning) {
  const fs::path out = dir_ / "report";
  const auto written = write_report(write(summary(0.7)), out);
  const std::string md = slurp(written.markdown);
  EXPECT_EQ(md.find("Bound warning"), std::string::npos);
  EXPECT_NE(md.find("The optimum lies inside the search box in every variable"), std::string::npos);
}

TEST_F(SurrogateReport, TooFewEvaluationsSayWhyThereIsNoSurrogate) {
  fo::RunSummary s = summary(1.0);
  s.records.resize(1);
  const RunAnalysis a = analyse_run(read_report_input(write(s)));
  EXPECT_FALSE(a.available);
  EXPECT_NE(a.reason.find("fewer than 2 records at screening"), std::string::npos) << a.reason;
}

}  // namespace
