// The speed-vs-accuracy study's variants: reference first, each single-knob variant differs from
// reference in exactly its knob, and `fracopt bench fidelity` measures them against reference.
#include "fracopt/sim/fidelity_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/design/load.hpp"
#include "fracopt/io/fidelity_csv.hpp"

#include "../common/run_command.hpp"

namespace fracopt::sim {
namespace {

namespace fs = std::filesystem;

design::Design tiny() {
  return design::load_design_file(std::string(FRACOPT_SOURCE_DIR) +
                                  "/tests/sim/data/tiny-coupled.json");
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

std::vector<std::string> csv_rows(const fs::path& file) {
  std::ifstream csv(file);
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> rows;
  while (std::getline(csv, line)) rows.push_back(line);
  return rows;
}

// Where a named column sits in this version's fidelity.csv.
std::size_t column(const std::string& name) {
  const std::vector<std::string> h = cells(fracopt::io::kFidelityCsvHeader);
  const auto it = std::find(h.begin(), h.end(), name);
  EXPECT_NE(it, h.end()) << name;
  return static_cast<std::size_t>(it - h.begin());
}

// Columns 20..22 of a row: speed-up, seed, scene (the columns after them came later).
constexpr std::size_t kSeedCol = 21, kSceneCol = 22;
std::string tail3(const std::string& row) {
  const auto c = cells(row);
  return c.size() <= kSceneCol ? "" : c[kSeedCol - 1] + "," + c[kSeedCol] + "," + c[kSceneCol];
}

std::string bench(const std::string& design, const fs::path& dir, const std::string& extra) {
  return std::string(FRACOPT_EXE) + " bench fidelity --design " + design + " --out " +
         dir.string() + " --threads 1 " + extra + " 2>&1";
}

// The bench's printed line for `variant`, its words single-spaced up to " of " the file.
std::string printed_row(const std::string& out, const std::string& variant) {
  std::stringstream ss(out);
  for (std::string line; std::getline(ss, line);) {
    std::stringstream words(line);
    std::string w, joined;
    if (!(words >> w) || w != variant) continue;
    joined = w;
    while (words >> w && w != "of") joined += " " + w;
    return joined;
  }
  return "";
}

// The scene column of a row (io::scene_fingerprint: FNV-1a 64 of the design file's bytes).
std::string io_scene(const std::string& design) {
  std::ifstream in(design, std::ios::binary);
  std::uint64_t h = 14695981039346656037ull;
  for (char ch; in.get(ch);) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

const std::string kTinyDesign =
    std::string(FRACOPT_SOURCE_DIR) + "/tests/sim/data/tiny-coupled.json";

int differing_knobs(const Fidelity& a, const Fidelity& b) {
  int n = 0;
  n += a.stiffness_scale != b.stiffness_scale;
  n += a.rayleigh_fraction != b.rayleigh_fraction || a.steps_per_contact != b.steps_per_contact;
  n += a.cfd_dt_s != b.cfd_dt_s;
  n += a.fluid_model != b.fluid_model;
  n += a.sleeping != b.sleeping;
  n += a.adhesive_steps_per_contact != b.adhesive_steps_per_contact;
  n += a.coarse_grain != b.coarse_grain;
  n += a.contact_damping != b.contact_damping;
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
  // The reference's own errors are 0, its speed-up 1, and --seeds replaced the design's seed;
  // every row names the scene it was measured on.
  EXPECT_NE(ref.find(",0,0,0,"), std::string::npos) << ref;
  EXPECT_EQ(tail3(ref).rfind("1,3,fnv1a64:", 0), 0u) << ref;
  EXPECT_EQ(cells(scr).at(kSeedCol), "3") << scr;
  EXPECT_EQ(cells(scr).at(kSceneCol), cells(ref).at(kSceneCol));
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
  const std::string seeds[] = {"3", "3", "4", "4"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[i].rfind(names[i], 0), 0u) << rows[i];
    EXPECT_EQ(cells(rows[i]).at(kSeedCol), seeds[i]) << rows[i];
  }
  // The second seed's reference is its own baseline: no error, speed-up 1.
  EXPECT_NE(rows[2].find(",0,0,0,"), std::string::npos) << rows[2];
  EXPECT_EQ(tail3(rows[2]).rfind("1,4,", 0), 0u) << rows[2];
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

// --append picks a study up where it stopped: what the file holds for this scene, seed and knobs
// is not run again, the kept reference is the baseline of the new rows, and the chart is redrawn
// from all of them.
TEST(FidelityStudy, AppendRunsOnlyWhatTheFileLacksAgainstTheKeptReference) {
  const fs::path dir =
      fs::temp_directory_path() / ("fracopt-bench-fidelity-append-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // The bookkeeping is under test, not the physics: the tiny scene cut short, its coating weaker
  // so that reference's step is not the adhesive contact's.
  const fs::path design = dir / "short.json";
  {
    std::ifstream in(kTinyDesign);
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    const auto replace = [&](const std::string& from, const std::string& to) {
      const auto at = s.find(from);
      ASSERT_NE(at, std::string::npos) << from;
      s.replace(at, from.size(), to);
    };
    replace("\"duration_s\": 0.1", "\"duration_s\": 0.04");
    replace("\"max_adhesion_force_N\": 1e-4", "\"max_adhesion_force_N\": 1e-5");
    std::ofstream(design) << s;
  }
  std::string out;
  ASSERT_EQ(fracopt::testing::run_command(bench(design.string(), dir, "--only screening --seeds 3"),
                                          &out),
            0)
      << out;
  const std::vector<std::string> before = csv_rows(dir / "fidelity.csv");
  ASSERT_EQ(before.size(), 2u);
  fs::remove(dir / "fidelity.png");
  ASSERT_EQ(fracopt::testing::run_command(
                bench(design.string(), dir,
                      "--append --only screening,reference+cfd_step_3e-4 --seeds 3"),
                &out),
            0)
      << out;
  EXPECT_EQ(printed_row(out, "reference"), "reference 3 kept from line 2") << out;
  EXPECT_EQ(printed_row(out, "screening"), "screening 3 kept from line 3") << out;
  EXPECT_EQ(printed_row(out, "reference+cfd_step_3e-4").find("kept"), std::string::npos) << out;
  const std::vector<std::string> after = csv_rows(dir / "fidelity.csv");
  ASSERT_EQ(after.size(), 3u);
  EXPECT_EQ(after[0], before[0]);
  EXPECT_EQ(after[1], before[1]);
  const auto ref = cells(after[0]), knob = cells(after[2]);
  ASSERT_EQ(knob.size(), ref.size());
  EXPECT_EQ(knob[0], "reference+cfd_step_3e-4");
  // Column 9 is C, 16 |ΔC|: the new row's error is against the kept reference's C.
  EXPECT_NEAR(std::stod(knob[16]), std::fabs(std::stod(knob[9]) - std::stod(ref[9])), 2e-6);
  EXPECT_EQ(knob.at(kSceneCol), ref.at(kSceneCol));
  EXPECT_TRUE(fs::exists(dir / "fidelity.png"));

  // Another design's rows are not mixed in: the file names the scene of each row.
  const fs::path other = dir / "other.json";
  {
    std::ifstream in(design);
    std::ofstream o(other);
    o << in.rdbuf() << "\n";
  }
  ASSERT_EQ(fracopt::testing::run_command(
                bench(other.string(), dir, "--append --only screening --seeds 3"), &out),
            2)
      << out;
  EXPECT_NE(out.find("fidelity.csv: line 2: --append: the row was measured on another scene"),
            std::string::npos)
      << out;
  EXPECT_EQ(csv_rows(dir / "fidelity.csv"), after);
  fs::remove_all(dir);
}

// A file written before rows named their scene cannot be matched to a design: refused, kept.
TEST(FidelityStudy, AppendToAFileWithoutSceneColumnIsBadInput) {
  const fs::path dir =
      fs::temp_directory_path() / ("fracopt-bench-fidelity-old-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string old =
      "variant,status,preset,stiffness_scale,dem_dt_s,rayleigh_fraction,steps_per_contact,"
      "cfd_dt_s,fluid_model,pore_volume_ratio,placed_fraction,exited_fraction,injected,settled,"
      "clusters,largest_cluster,abs_dC,abs_dplaced,abs_dexited,wall_time_s,speedup_vs_reference,"
      "seed\n"
      "reference,ok,reference,1,2e-07,0.3,20,0.0001,depth_averaged,0.8,0.04,0.7,10,1,1,1,0,0,0,"
      "10,1,3\n";
  { std::ofstream(dir / "fidelity.csv") << old; }
  std::string out;
  EXPECT_EQ(fracopt::testing::run_command(bench(kTinyDesign, dir, "--append --seeds 3"), &out), 2)
      << out;
  EXPECT_NE(out.find("fidelity.csv: line 1: expected a column named scene"), std::string::npos)
      << out;
  std::ifstream in(dir / "fidelity.csv");
  std::stringstream kept;
  kept << in.rdbuf();
  EXPECT_EQ(kept.str(), old);
  fs::remove_all(dir);
}

// The levers of issue 15 (4a, 4b) are screening with one or two knobs changed; screening's own
// adhesive count is 5 (above a resting packing's damped floor), reference and standard resolve
// the adhesive contact as they always did, and screening's former 4 stays a variant.
TEST(FidelityStudy, LeverVariantsAreScreeningWithTheirKnobs) {
  const auto v = fidelity_variants(tiny());
  const auto find = [&](const std::string& name) -> const Fidelity& {
    for (const auto& x : v)
      if (x.name == name) return x.fidelity;
    ADD_FAILURE() << name;
    return v[0].fidelity;
  };
  const Fidelity& scr = find("screening");
  EXPECT_EQ(scr.adhesive_steps_per_contact, 5.0);
  EXPECT_EQ(find("reference").adhesive_steps_per_contact, 0.0);
  EXPECT_EQ(find("standard").adhesive_steps_per_contact, 0.0);
  const auto lever = [&](const std::string& name, double s, double n) {
    const Fidelity& f = find(name);
    EXPECT_EQ(differing_knobs(f, scr),
              (s != scr.stiffness_scale) + (n != scr.adhesive_steps_per_contact))
        << name;
    EXPECT_EQ(f.stiffness_scale, s) << name;
    EXPECT_EQ(f.adhesive_steps_per_contact, n) << name;
  };
  lever("screening+adhesive_steps_4", 0.25, 4.0);
  lever("screening+adhesive_steps_3", 0.25, 3.0);
  lever("screening+adhesive_steps_2", 0.25, 2.0);
  lever("screening+soft_0_05", 0.05, 5.0);
  lever("screening+soft_0_05+adhesive_steps_2", 0.05, 2.0);
  // Implicit damping: screening's own count, then the counts it makes stable (docs/dem.md).
  for (const auto& [name, n] : {std::pair{"screening+implicit_damping", 5.0},
                                std::pair{"screening+implicit_damping+adhesive_steps_2_5", 2.5},
                                std::pair{"screening+implicit_damping+adhesive_steps_1_5", 1.5}}) {
    const Fidelity& f = find(name);
    EXPECT_EQ(f.contact_damping, design::ContactDamping::kImplicit) << name;
    EXPECT_EQ(f.adhesive_steps_per_contact, n) << name;
    EXPECT_EQ(differing_knobs(f, scr), 1 + (n != scr.adhesive_steps_per_contact)) << name;
  }
  for (const char* preset : {"reference", "standard", "screening"})
    EXPECT_EQ(find(preset).contact_damping, design::ContactDamping::kExplicit) << preset;
  const Fidelity& slept = find("screening+sleeping");
  EXPECT_TRUE(slept.sleeping);
  EXPECT_EQ(differing_knobs(slept, scr), 1);
  // Coarse graining: no preset uses it; its variants differ from their base in k alone, with
  // k³ the parcel's grains.
  for (const char* base : {"reference", "screening"}) {
    EXPECT_EQ(find(base).coarse_grain, 1.0) << base;
    for (const int grains : {2, 4, 8}) {
      const std::string name = std::string(base) + "+parcels_of_" + std::to_string(grains);
      const Fidelity& f = find(name);
      EXPECT_EQ(differing_knobs(f, find(base)), 1) << name;
      EXPECT_NEAR(f.coarse_grain * f.coarse_grain * f.coarse_grain, grains, 1e-12) << name;
    }
  }
  EXPECT_EQ(find("standard").coarse_grain, 1.0);
}

// The fluid step: every preset takes reference's (the coarser ones biased the transport,
// docs/simulation.md), and the variants that keep the former steps measurable differ from their
// base in the fluid step alone.
TEST(FidelityStudy, PresetsTakeReferencesFluidStepAndTheFormerStepsStayVariants) {
  const auto v = fidelity_variants(tiny());
  const auto find = [&](const std::string& name) -> const Fidelity* {
    for (const auto& x : v)
      if (x.name == name) return &x.fidelity;
    ADD_FAILURE() << name;
    return nullptr;
  };
  const Fidelity* ref = find("reference");
  ASSERT_NE(ref, nullptr);
  EXPECT_EQ(ref->cfd_dt_s, 1e-4);
  for (const char* preset : {"standard", "screening"}) {
    const Fidelity* f = find(preset);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->cfd_dt_s, ref->cfd_dt_s) << preset;
  }
  for (const auto& [name, base, dt] : {std::tuple{"reference+cfd_step_3e-4", "reference", 3e-4},
                                       std::tuple{"reference+cfd_step_5e-4", "reference", 5e-4},
                                       std::tuple{"screening+cfd_step_5e-4", "screening", 5e-4}}) {
    const Fidelity* f = find(name);
    const Fidelity* b = find(base);
    ASSERT_TRUE(f && b) << name;
    EXPECT_EQ(f->cfd_dt_s, dt) << name;
    EXPECT_EQ(differing_knobs(*f, *b), 1) << name;
  }
}

// A file written before the adhesive step knob (no adhesive_steps_per_contact, cpu_s,
// bank_height_m) is read and appended to: its rows are kept, in this version's columns, with the
// adhesive step of 0 they ran with, and its reference is the baseline of the new rows.
TEST(FidelityStudy, AppendKeepsTheRowsOfAFileFromBeforeTheAdhesiveStepKnob) {
  const fs::path dir =
      fs::temp_directory_path() / ("fracopt-bench-fidelity-v0-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string scene = io_scene(kTinyDesign);
  const std::string old_header =
      "variant,status,preset,stiffness_scale,dem_dt_s,rayleigh_fraction,steps_per_contact,"
      "cfd_dt_s,fluid_model,pore_volume_ratio,placed_fraction,exited_fraction,injected,settled,"
      "clusters,largest_cluster,abs_dC,abs_dplaced,abs_dexited,wall_time_s,speedup_vs_reference,"
      "seed,scene\n";
  const Fidelity ref = fidelity_variants(tiny())[0].fidelity;
  char knobs[128];
  std::snprintf(knobs, sizeof knobs, "reference,%g,2e-07,%g,%g,%.4g,depth_averaged",
                ref.stiffness_scale, ref.rayleigh_fraction, ref.steps_per_contact, ref.cfd_dt_s);
  const std::string old_row =
      std::string("reference,ok,") + knobs + ",0.5,0.04,0.7,10,1,1,1,0,0,0,10,1,3," + scene + "\n";
  { std::ofstream(dir / "fidelity.csv") << old_header << old_row; }
  std::string out;
  ASSERT_EQ(fracopt::testing::run_command(
                bench(kTinyDesign, dir, "--append --only screening --seeds 3"), &out),
            0)
      << out;
  EXPECT_EQ(printed_row(out, "reference"), "reference 3 kept from line 2") << out;
  std::ifstream in(dir / "fidelity.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind(old_header.substr(0, old_header.size() - 1), 0), 0u) << header;
  EXPECT_NE(header.find(",adhesive_steps_per_contact,cpu_s,bank_height_m,baseline,sleeping"),
            std::string::npos);
  const std::vector<std::string> rows = csv_rows(dir / "fidelity.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], old_row.substr(0, old_row.size() - 1) + ",0,nan,nan,reference,0,1,explicit");
  const auto scr = cells(rows[1]);
  ASSERT_EQ(scr.size(), cells(rows[0]).size());
  EXPECT_EQ(scr[0], "screening");
  // |ΔC| against the kept reference's C of 0.5.
  EXPECT_NEAR(std::stod(scr[16]), std::fabs(std::stod(scr[9]) - 0.5), 2e-6);
  EXPECT_EQ(scr[column("contact_damping")], "explicit");
  EXPECT_EQ(scr[column("coarse_grain")], "1");  // grains
  EXPECT_EQ(scr[column("sleeping")], "0");
  EXPECT_EQ(scr[column("baseline")], "reference");
  EXPECT_EQ(scr[column("adhesive_steps_per_contact")], "5");  // screening's own count
  EXPECT_GT(std::stod(scr[column("cpu_s")]), 0.0);
  fs::remove_all(dir);
}

// A row written before the coarse_grain column ran grains: --append must not take it for a
// parcel variant of the same name (it runs the variant), and keeps it as grains.
TEST(FidelityStudy, RowsFromBeforeTheCoarseGrainColumnAreGrains) {
  const fs::path dir =
      fs::temp_directory_path() / ("fracopt-bench-fidelity-cg-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::string out;
  ASSERT_EQ(fracopt::testing::run_command(
                bench(kTinyDesign, dir, "--baseline screening --only screening --seeds 3"), &out),
            0)
      << out;
  std::vector<std::string> rows = csv_rows(dir / "fidelity.csv");
  ASSERT_EQ(rows.size(), 1u);
  std::ifstream in(dir / "fidelity.csv");
  std::string header;
  std::getline(in, header);
  in.close();
  // The file as the build before the column wrote it: no coarse_grain column (nor the later
  // contact_damping), and a row under the parcel variant's name that measured grains.
  const auto drop_two = [](const std::string& line) {
    const std::string one = line.substr(0, line.rfind(','));
    return one.substr(0, one.rfind(','));
  };
  ASSERT_EQ(header.substr(drop_two(header).size()), ",coarse_grain,contact_damping");
  std::string parcels_row = drop_two(rows[0]);
  parcels_row.replace(0, std::string("screening").size(), "screening+parcels_of_8");
  {
    std::ofstream(dir / "fidelity.csv") << drop_two(header) << "\n"
                                        << drop_two(rows[0]) << "\n"
                                        << parcels_row << "\n";
  }
  ASSERT_EQ(fracopt::testing::run_command(
                bench(kTinyDesign, dir,
                      "--append --baseline screening --only screening+parcels_of_8 --seeds 3"),
                &out),
            0)
      << out;
  EXPECT_EQ(printed_row(out, "screening"), "screening 3 kept from line 2") << out;
  EXPECT_EQ(printed_row(out, "screening+parcels_of_8").find("kept"), std::string::npos) << out;
  rows = csv_rows(dir / "fidelity.csv");
  ASSERT_EQ(rows.size(), 3u);
  const std::size_t coarse = column("coarse_grain"), damping = column("contact_damping");
  EXPECT_EQ(cells(rows[0])[coarse], "1");
  EXPECT_EQ(cells(rows[1])[coarse], "1") << "the old row stays what it measured: grains";
  EXPECT_EQ(cells(rows[1])[damping], "explicit") << "and its dashpot was explicit";
  EXPECT_EQ(cells(rows[2])[0], "screening+parcels_of_8");
  EXPECT_EQ(cells(rows[2])[coarse], "2");
  fs::remove_all(dir);
}

// Where reference cannot be afforded another variant is the baseline: it runs first, the others'
// errors are against it, and every row says which it was.
TEST(FidelityStudy, AnotherBaselineRunsFirstAndIsNamedInEveryRow) {
  const fs::path dir =
      fs::temp_directory_path() / ("fracopt-bench-fidelity-base-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::string out;
  ASSERT_EQ(fracopt::testing::run_command(
                bench(kTinyDesign, dir,
                      "--baseline screening --only screening+adhesive_steps_2 --seeds 3"),
                &out),
            0)
      << out;
  const std::vector<std::string> rows = csv_rows(dir / "fidelity.csv");
  ASSERT_EQ(rows.size(), 2u);
  const auto base = cells(rows[0]), lever = cells(rows[1]);
  EXPECT_EQ(base[0], "screening");
  EXPECT_EQ(lever[0], "screening+adhesive_steps_2");
  EXPECT_EQ(base[column("baseline")], "screening");
  EXPECT_EQ(lever[column("baseline")], "screening");
  EXPECT_NEAR(std::stod(lever[16]), std::fabs(std::stod(lever[9]) - std::stod(base[9])), 2e-6);
  EXPECT_EQ(fracopt::testing::run_command(bench(kTinyDesign, dir, "--baseline nonsense"), &out), 2)
      << out;
  EXPECT_NE(out.find("--baseline: no variant named nonsense"), std::string::npos) << out;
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
