// The objective: every design objective has its metric, and a score reads the metric it names.
#include "fracopt/optimize/objective.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "fracopt/io/evaluation_record.hpp"
#include "fracopt/optimize/evaluation.hpp"

namespace {

using namespace fracopt::optimize;
namespace design = fracopt::design;

TEST(Objective, EveryDesignObjectiveHasAnEntry) {
  for (auto name : design::enum_names<design::Objective>()) {
    SCOPED_TRACE(std::string(name));
    const auto o = *design::from_string<design::Objective>(name);
    EXPECT_TRUE(std::any_of(kObjectives.begin(), kObjectives.end(),
                            [o](const ObjectiveEntry& e) { return e.objective == o; }));
  }
}

TEST(Objective, ScoresTheMetricItNames) {
  EvaluationResult res;
  res.pore_volume_ratio = 0.83;
  res.placed_fraction = 0.41;
  res.pore_score = 0.52;
  fracopt::io::EvaluationRecord rec;
  rec.pore_volume_ratio = 0.77;
  rec.placed_fraction = 0.12;
  rec.pore_score = 0.33;
  EXPECT_EQ(Objective{Metric::kPoreScore}.value(res), 0.52);
  EXPECT_EQ(Objective{Metric::kPoreScore}.value(rec), 0.33);
  EXPECT_EQ(to_string(Metric::kPoreScore), "pore_score");
  EXPECT_EQ(Objective{Metric::kPoreVolumeRatio}.value(res), 0.83);
  EXPECT_EQ(Objective{Metric::kPlacedFraction}.value(res), 0.41);
  EXPECT_EQ(Objective{Metric::kPoreVolumeRatio}.value(rec), 0.77);
  EXPECT_EQ(Objective{Metric::kPlacedFraction}.value(rec), 0.12);
  EXPECT_EQ(to_string(Metric::kPoreVolumeRatio), "pore_volume_ratio");
  EXPECT_EQ(to_string(Metric::kPlacedFraction), "placed_fraction");
}

TEST(Objective, FromTheDesign) {
  design::Design d;
  EXPECT_EQ(objective_of(d).metric, Metric::kPoreVolumeRatio);  // a sweep: no optimization block
  d.optimization.emplace();
  d.optimization->objective = design::Objective::kMaxPoreVolumeRatio;
  EXPECT_EQ(objective_of(d).metric, Metric::kPoreVolumeRatio);
  d.optimization->objective = design::Objective::kMaxPoreScore;
  EXPECT_EQ(objective_of(d).metric, Metric::kPoreScore);
  EXPECT_EQ(design::to_string(design::Objective::kMaxPoreScore), "max_pore_score");
}

}  // namespace
