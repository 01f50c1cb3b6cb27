// The speed-vs-accuracy study's variants: reference first, each single-knob variant differs from
// reference in exactly its knob, and `fracopt bench fidelity` measures them against reference.
#include "fracopt/sim/fidelity_study.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/design/load.hpp"

#include "../common/run_command.hpp"

namespace fracopt::sim {
namespace {

namespace fs = std::filesystem;

design::Design tiny() {
  return design::load_design_file(std::string(FRACOPT_SOURCE_DIR) +
                                  "/tests/sim/data/tiny-coupled.json");
}

int differing_knobs(const Fidelity& a, const Fidelity& b) {
  int n = 0;
  n += a.stiffness_scale != b.stiffness_scale;
  n += a.rayleigh_fraction != b.rayleigh_fraction || a.steps_per_contact != b.steps_per_contact;
  n += a.cfd_dt_s != b.cfd_dt_s;
  n += a.fluid_model != b.fluid_model;
  return n;
}

TEST(FidelityStudy, ReferenceFirstAndSingleKnobsChangeOneThing) {
  const auto v = fidelity_variants(tiny());
  ASSERT_GE(v.size(), 7u);
  EXPECT_EQ(v[0].name, "reference");
  EXPECT_EQ(v[0].fidelity.preset, design::FidelityPreset::kReference);
  std::set<std::string> names;
  for (const auto& x : v) {
    EXPECT_TRUE(names.insert(x.name).second) << x.name;
    if (x.name.rfind("reference+", 0) == 0) {
      EXPECT_EQ(differing_knobs(x.fidelity, v[0].fidelity), 1) << x.name;
    }
  }
  EXPECT_TRUE(names.count("standard") && names.count("screening"));
  EXPECT_TRUE(names.count("reference+soft_contacts") && names.count("reference+3d_fluid"));
}

TEST(FidelityStudy, BenchWritesOneCsvRowPerVariantMeasuredAgainstReference) {
  const fs::path dir =
      fs::temp_directory_path() / ("fracopt-bench-fidelity-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string cmd = std::string(FRACOPT_EXE) + " bench fidelity --design " +
                          FRACOPT_SOURCE_DIR + "/tests/sim/data/tiny-coupled.json --out " +
                          dir.string() + " --threads 1 --only screening --seeds 3 2>&1";
  std::string out;
  ASSERT_EQ(fracopt::testing::run_command(cmd, &out), 0) << out;
  std::ifstream csv(dir / "fidelity.csv");
  std::string header, ref, scr, extra;
  std::getline(csv, header);
  std::getline(csv, ref);
  std::getline(csv, scr);
  EXPECT_FALSE(std::getline(csv, extra));
  EXPECT_NE(header.find("abs_dC"), std::string::npos);
  EXPECT_EQ(ref.rfind("reference,ok,reference,", 0), 0u) << ref;
  EXPECT_EQ(scr.rfind("screening,ok,screening,0.25,", 0), 0u) << scr;
  // The reference's own errors are 0, its speed-up 1, and --seeds replaced the design's seed.
  EXPECT_NE(ref.find(",0,0,0,"), std::string::npos) << ref;
  EXPECT_EQ(ref.substr(ref.size() - 4), ",1,3") << ref;
  EXPECT_EQ(scr.substr(scr.size() - 2), ",3") << scr;
  EXPECT_TRUE(fs::exists(dir / "fidelity.png"));
  fs::remove_all(dir);
}

// With two seeds every variant runs with each, against the reference of its own seed, and the
// reference's seed-to-seed |ΔC| is reported as the noise floor.
TEST(FidelityStudy, EachSeedHasItsOwnReferenceAndTheirScatterIsTheNoiseFloor) {
  const fs::path dir =
      fs::temp_directory_path() / ("fracopt-bench-fidelity-seeds-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string cmd = std::string(FRACOPT_EXE) + " bench fidelity --design " +
                          FRACOPT_SOURCE_DIR + "/tests/sim/data/tiny-coupled.json --out " +
                          dir.string() + " --threads 1 --only screening --seeds 3,4 2>&1";
  std::string out;
  ASSERT_EQ(fracopt::testing::run_command(cmd, &out), 0) << out;
  EXPECT_NE(out.find("seed-to-seed |dC| (the noise floor)"), std::string::npos) << out;
  std::ifstream csv(dir / "fidelity.csv");
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> rows;
  while (std::getline(csv, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 4u);
  const std::string names[] = {"reference,", "screening,", "reference,", "screening,"};
  const std::string seeds[] = {",3", ",3", ",4", ",4"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[i].rfind(names[i], 0), 0u) << rows[i];
    EXPECT_EQ(rows[i].substr(rows[i].size() - 2), seeds[i]) << rows[i];
  }
  // The second seed's reference is its own baseline: no error, speed-up 1.
  EXPECT_NE(rows[2].find(",0,0,0,"), std::string::npos) << rows[2];
  EXPECT_EQ(rows[2].substr(rows[2].size() - 4), ",1,4") << rows[2];
  // The chart can be drawn again from the CSV alone (rows of one-seed runs put together).
  fs::remove(dir / "fidelity.png");
  std::string redraw;
  ASSERT_EQ(
      fracopt::testing::run_command(
          std::string(FRACOPT_EXE) + " bench fidelity --redraw --out " + dir.string() + " 2>&1",
          &redraw),
      0)
      << redraw;
  EXPECT_NE(redraw.find("the noise floor"), std::string::npos) << redraw;
  EXPECT_TRUE(fs::exists(dir / "fidelity.png"));
  fs::remove_all(dir);
}

TEST(FidelityStudy, RepeatedSeedIsBadInput) {
  const std::string cmd = std::string(FRACOPT_EXE) + " bench fidelity --design " +
                          FRACOPT_SOURCE_DIR +
                          "/tests/sim/data/tiny-coupled.json --out /tmp/x --seeds 2,2 2>&1";
  std::string out;
  EXPECT_EQ(fracopt::testing::run_command(cmd, &out), 2) << out;
  EXPECT_NE(out.find("--seeds lists 2 twice"), std::string::npos) << out;
}

TEST(FidelityStudy, UnknownVariantIsBadInput) {
  const std::string cmd = std::string(FRACOPT_EXE) + " bench fidelity --design " +
                          FRACOPT_SOURCE_DIR +
                          "/tests/sim/data/tiny-coupled.json --out /tmp/x --only nonsense 2>&1";
  std::string out;
  EXPECT_EQ(fracopt::testing::run_command(cmd, &out), 2) << out;
  EXPECT_NE(out.find("no variant named nonsense"), std::string::npos) << out;
}

}  // namespace
}  // namespace fracopt::sim
