// The sweep's plan: --vary parsing, the full factorial and its order, and bad input named.
#include "fracopt/optimize/sweep_plan.hpp"

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"

namespace {

using fracopt::InputError;
using namespace fracopt::optimize;

const std::string kDesign = std::string(FRACOPT_SOURCE_DIR) + "/tests/optimize/tiny-sweep.json";

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepVary, LinearValuesEndExactlyOnHi) {
  const auto a = parse_vary("velocity_m_s=0.2:0.35:4");
  EXPECT_EQ(a.name, "velocity_m_s");
  ASSERT_EQ(a.values.size(), 4u);
  EXPECT_DOUBLE_EQ(a.values[0], 0.2);
  EXPECT_DOUBLE_EQ(a.values[1], 0.25);
  EXPECT_DOUBLE_EQ(a.values[2], 0.3);
  EXPECT_EQ(a.values[3], 0.35);
  const auto one = parse_vary("gap_s=0.2:0.2:1");
  ASSERT_EQ(one.values.size(), 1u);
  EXPECT_EQ(one.values[0], 0.2);
}

TEST(SweepVary, MalformedSpecsAreInputErrors) {
  for (const char* bad :
       {"velocity_m_s", "=0.1:0.2:2", "velocity_m_s=0.1:0.2", "velocity_m_s=a:0.2:2",
        "velocity_m_s=0.1:0.2:0", "velocity_m_s=0.1:0.2:2.5", "velocity_m_s=0.3:0.2:2",
        "velocity_m_s=0.1:0.2:1", "velocity_m_s=0.2:0.2:3", "velocity_m_s=0.1:0.2:2:4",
        "velocity_m_s=0.1:inf:2"}) {
    EXPECT_NE(message_of([&] { parse_vary(bad); }).find("--vary"), std::string::npos) << bad;
  }
}

TEST(SweepSeeds, ParsesListsAndRejectsRepeats) {
  EXPECT_EQ(parse_seeds("1,2, 7"), (std::vector<std::uint64_t>{1, 2, 7}));
  EXPECT_NE(message_of([] { parse_seeds("1,1"); }).find("repeated"), std::string::npos);
  EXPECT_NE(message_of([] { parse_seeds("1,-2"); }).find("--seeds"), std::string::npos);
  EXPECT_NE(message_of([] { parse_seeds(""); }).find("--seeds"), std::string::npos);
}

TEST(SweepPlan, DesignBlockGivesPointsSeedsAndFidelity) {
  const auto d = fracopt::design::load_design_file(kDesign);
  const SweepPlan p = make_sweep_plan(d);
  EXPECT_EQ(p.variable_names(), std::vector<std::string>{"velocity_m_s"});
  EXPECT_EQ(p.points(), (std::vector<std::vector<double>>{{0.03}, {0.06}}));
  EXPECT_EQ(p.seeds, (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(p.fidelity, "screening");
  const auto q = p.requests();
  ASSERT_EQ(q.size(), 4u);
  EXPECT_EQ(q[1].x, std::vector<double>{0.03});
  EXPECT_EQ(q[1].seed, 2u);
  EXPECT_EQ(q[2].x, std::vector<double>{0.06});
  EXPECT_EQ(q[2].seed, 1u);
}

TEST(SweepPlan, VaryReplacesTheBlockAsAFullFactorialLastAxisFastest) {
  const auto d = fracopt::design::load_design_file(kDesign);
  SweepOverrides o;
  o.vary = {parse_vary("viscosity_mPa_s=10:30:3"), parse_vary("gap_s=0.01:0.02:2")};
  o.seeds = {5};
  o.fidelity = "standard";
  const SweepPlan p = make_sweep_plan(d, o);
  EXPECT_EQ(p.variable_names(), (std::vector<std::string>{"viscosity_mPa_s", "gap_s"}));
  const std::vector<std::vector<double>> expect{{10, 0.01}, {10, 0.02}, {20, 0.01},
                                                {20, 0.02}, {30, 0.01}, {30, 0.02}};
  EXPECT_EQ(p.points(), expect);
  EXPECT_EQ(p.requests().size(), 6u);
  EXPECT_EQ(p.fidelity, "standard");
}

TEST(SweepPlan, BadInputListsEveryProblem) {
  const auto d = fracopt::design::load_design_file(kDesign);
  SweepOverrides o;
  o.vary = {
      {"velocty_m_s", {0.1}}, {"viscosity_mPa_s", {-3, 20}}, {"gap_s", {0.01}}, {"gap_s", {0.02}}};
  o.fidelity = "fast";
  const std::string m = message_of([&] { make_sweep_plan(d, o); });
  EXPECT_NE(m.find("--vary velocty_m_s: unknown design variable"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean velocity_m_s"), std::string::npos) << m;
  EXPECT_NE(m.find("--vary viscosity_mPa_s: viscosity_mPa_s: must be"), std::string::npos) << m;
  EXPECT_NE(m.find("varied twice"), std::string::npos) << m;
  EXPECT_NE(m.find("--fidelity fast"), std::string::npos) << m;
}

TEST(SweepPlan, NoBlockAndNoVaryIsAnInputError) {
  const auto d = fracopt::design::load_design_file(std::string(FRACOPT_SOURCE_DIR) +
                                                   "/tests/optimize/tiny-optimize.json");
  EXPECT_NE(message_of([&] { make_sweep_plan(d); }).find("/sweep: required"), std::string::npos);
  SweepOverrides o;
  o.vary = {parse_vary("velocity_m_s=0.03:0.06:2")};
  EXPECT_EQ(make_sweep_plan(d, o).seeds, (std::vector<std::uint64_t>{1, 2}));
}

}  // namespace
