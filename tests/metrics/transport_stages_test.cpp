#include "fracopt/metrics/transport_stages.hpp"

#include <algorithm>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace fracopt::metrics {
namespace {

// A paper-like run (§3.1): a 1 mm dune layer while the coating softens, growth from 1.2 s to
// 2.5 s up to 20 mm, then the height holds while the bank lengthens to 300 mm by 3.5 s.
struct Series {
  std::vector<double> t, h, l;
};
Series paper_like(double noise_m = 0.0) {
  Series s;
  std::mt19937 rng(12345);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int k = 0; k <= 100; ++k) {
    const double t = k * 0.05;
    double h = 1e-3;
    if (t > 1.2) h += 19e-3 * std::min(1.0, (t - 1.2) / 1.3);
    const double l = 30e-3 + 270e-3 * std::clamp((t - 2.5) / 1.0, 0.0, 1.0);
    s.t.push_back(t);
    s.h.push_back(h + noise_m * noise(rng));
    s.l.push_back(l);
  }
  return s;
}

TEST(TransportStages, NamesRoundTrip) {
  for (auto st : {TransportStage::kSoftening, TransportStage::kHeightGrowth,
                  TransportStage::kLengthPlacement, TransportStage::kEquilibrium})
    EXPECT_EQ(transport_stage_from_string(to_string(st)), st);
  EXPECT_FALSE(transport_stage_from_string("paving").has_value());
}

TEST(TransportStages, FindsAllFourOnAnExactCurve) {
  const Series s = paper_like();
  const StageDetection d = detect_transport_stages(s.t, s.h, s.l);
  ASSERT_EQ(d.stages.size(), 4u);
  EXPECT_EQ(d.stages[0].stage, TransportStage::kSoftening);
  EXPECT_DOUBLE_EQ(d.stages[0].start_s, 0.0);
  EXPECT_EQ(d.stages[1].stage, TransportStage::kHeightGrowth);
  EXPECT_NEAR(d.stages[1].start_s, 1.2, 1e-9);
  EXPECT_EQ(d.stages[2].stage, TransportStage::kLengthPlacement);
  EXPECT_NEAR(d.stages[2].start_s, 2.5, 1e-9);
  EXPECT_EQ(d.stages[3].stage, TransportStage::kEquilibrium);
  // L within 5 % of 300 mm from t = 2.5 + 255/270 = 3.444 s: the next sample.
  EXPECT_NEAR(d.stages[3].start_s, 3.45, 1e-9);
  EXPECT_NEAR(d.slope2, 19e-3 / 1.3, 1e-9);
  EXPECT_NEAR(d.slope3, 0.0, 1e-9);
}

TEST(TransportStages, KnotsSurviveNoise) {
  const Series s = paper_like(0.5e-3);  // half a millimetre, about a particle radius
  const StageDetection d = detect_transport_stages(s.t, s.h, s.l);
  ASSERT_GE(d.stages.size(), 3u);
  EXPECT_NEAR(d.stages[1].start_s, 1.2, 0.1);
  EXPECT_NEAR(d.stages[2].start_s, 2.5, 0.1);
}

TEST(TransportStages, FlatBankHasOnlySoftening) {
  Series s = paper_like();
  std::fill(s.h.begin(), s.h.end(), 1e-3);
  const StageDetection d = detect_transport_stages(s.t, s.h, s.l);
  ASSERT_EQ(d.stages.size(), 1u);
  EXPECT_EQ(d.stages[0].stage, TransportStage::kSoftening);
  EXPECT_FALSE(d.diagnostics.empty());
}

TEST(TransportStages, StillRisingAtTheEndStopsAfterGrowth) {
  Series s;
  for (int k = 0; k <= 60; ++k) {
    s.t.push_back(k * 0.05);
    s.h.push_back(k * 0.05 < 1.0 ? 1e-3 : 1e-3 + 10e-3 * (k * 0.05 - 1.0));
    s.l.push_back(0.1);
  }
  const StageDetection d = detect_transport_stages(s.t, s.h, s.l);
  ASSERT_EQ(d.stages.size(), 2u);
  EXPECT_NEAR(d.stages[1].start_s, 1.0, 1e-9);
}

TEST(TransportStages, GrowthFromTheStartAndNoSteadyEnd) {
  // Uncoated sand: no softening delay; the length keeps changing so no equilibrium.
  Series s;
  for (int k = 0; k <= 80; ++k) {
    const double t = k * 0.05;
    s.t.push_back(t);
    s.h.push_back(15e-3 * std::min(1.0, t / 2.0));
    s.l.push_back(0.02 + 0.05 * t);
  }
  const StageDetection d = detect_transport_stages(s.t, s.h, s.l);
  ASSERT_EQ(d.stages.size(), 3u);
  EXPECT_NEAR(d.stages[1].start_s, 0.0, 1e-9);
  EXPECT_NEAR(d.stages[2].start_s, 2.0, 1e-9);
}

TEST(TransportStages, ShortAndBadSeries) {
  EXPECT_TRUE(detect_transport_stages({}, {}, {}).stages.empty());
  const std::vector<double> t = {0.0, 0.1}, h = {0.0, 0.0};
  EXPECT_EQ(detect_transport_stages(t, h, h).stages.size(), 1u);
  const std::vector<double> back = {0.0, 0.0};
  EXPECT_THROW(detect_transport_stages(back, h, h), std::invalid_argument);
  EXPECT_THROW(detect_transport_stages(t, h, std::vector<double>{0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace fracopt::metrics
