// The report from synthetic results files: files written, numbers from the file, schedule rows
// recomputed from the stored optimum, hostile strings escaped, bad files refused.
#include "fracopt/report/report.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"
#include "fracopt/field/stage_design.hpp"
#include "fracopt/io/hdf5_file.hpp"
#include "fracopt/io/hdf5_util.hpp"
#include "fracopt/io/results_writer.hpp"
#include "fracopt/report/document.hpp"
#include "fracopt/report/gnuplot.hpp"

namespace {

namespace fs = std::filesystem;
using fracopt::InputError;
using namespace fracopt::report;
using nlohmann::json;

constexpr const char* kHostile = "<script>alert(1)</script>";

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Well X on the paper's slot (the bank fixtures below are 300 mm long) with hostile free text in
// name, description, well and formation.
json hostile_well_x() {
  json d =
      json::parse(slurp(fs::path(FRACOPT_SOURCE_DIR) / "tests/field/data/well-x-paper-scale.json"));
  d["name"] = kHostile;
  d["description"] = std::string("desc ") + kHostile + " & more";
  d["stage"]["well"] = kHostile;
  d["stage"]["formation"] = "Longmaxi <b>bold</b>";
  return d;
}

class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fracopt_report_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A simulate file: summary C = 0.4321, 5 series rows, one snapshot of 200 particles.
  fs::path write_simulate(const json& design, double bank_left_m = 0.0, double bank_right_m = 0.3) {
    const fs::path path = dir_ / "run.h5";
    const fracopt::io::GridInfo grid{{100, 30, 1}, {0, 0, -1e-3}, {3e-3, 2e-3, 2e-3}};
    fracopt::io::ResultsWriter w(path, design.dump(), "fracopt.design/1", grid);
    for (int i = 0; i < 5; ++i)
      w.append_series({0.5 * i, 100u * i, 60u * i, 5u * i, 0.002 * i, 0.1 * i});
    // Three pillars of stacked particles (a pulsed bank), every third particle in no cluster.
    const std::size_t n = 3000;
    std::vector<double> x, y, z, v(n, 0.0), r(n, 0.2e-3), age(n, 1.0);
    std::vector<std::int32_t> cl;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t pillar = i % 3, k = i / 3, col = k % 40, layer = k / 40;
      x.push_back(0.04 + 0.1 * pillar + 0.4e-3 * col + 0.2e-3 * (layer % 2));
      y.push_back(0.2e-3 + 0.35e-3 * layer);
      z.push_back(0.0);
      cl.push_back(i % 3 == 0 ? -1 : static_cast<std::int32_t>(pillar + 3 * (layer / 8)));
    }
    w.write_snapshot(2.0, {x, y, z, v, v, v, r, age, cl});
    fracopt::io::Summary s;
    s.design = "x";
    s.pore_volume_ratio = 0.4321;
    s.bank.left_m = bank_left_m;
    s.bank.right_m = bank_right_m;
    s.bank.equilibrium_height_m = 0.008;
    s.bank.volume_m3 = 1e-6;
    s.bank.particle_volume_m3 = 3e-7;
    for (int j = 0; j < 100; ++j) {
      s.bank.columns_x_m.push_back(1.5e-3 + 3e-3 * j);
      s.bank.height_m.push_back(0.004 + 0.006 * std::exp(-0.03 * j));
    }
    s.particles = {400, 240, 20, 140, 7};
    s.stages = {{"softening", 0.0}, {"height_growth", 1.2}};
    s.fidelity = {{"preset", "screening"}, {"sleeping", true}};
    s.wall_time_s = 12.5;
    s.diagnostics = {std::string("diag ") + kHostile};
    fracopt::io::ObjectiveSummary o;
    o.pore_score = 0.3456;
    o.window_start_s = 1.0;
    o.window_end_s = 2.0;
    o.end_time_s = 2.0;
    o.samples = 20;
    o.pore_volume_ratio_mean = 0.4111;
    o.pore_volume_ratio_std = 0.0222;
    o.pore_score_mean = 0.3333;
    o.pore_score_std = 0.0111;
    o.reference_volume_m3 = 3e-7;
    o.formulation = {{"outline", "envelope"},         {"average_window", "final pulse period"},
                     {"settle_rule", "displacement"}, {"settle_displacement_m", 2e-4},
                     {"settle_window_s", 0.2},        {"stop_rule", "settle_after"}};
    s.objective = o;
    w.write_summary(s);
    w.close();
    return path;
  }

  // The simulate file plus /evaluations, /optimum and /stage_design as the optimizer writes them.
  fs::path write_optimize(const json& design) {
    const fs::path path = write_simulate(design);
    H5::H5File f(path.string(), H5F_ACC_RDWR);
    // /evaluations with the optimizer's layout (io/evaluation_table.hpp): 8-byte fields.
    const std::vector<std::string> vars = {"velocity_m_s", "viscosity_mPa_s", "concentration",
                                           "gap_s"};
    struct Row {
      double x[4];
      const char* phase;
      const char* fidelity;
      const char* status;
      double c, wall;
    };
    std::vector<Row> rows = {
        {{0.22, 15, 0.05, 0.2}, "screen", "screening", "ok", 0.30, 40},
        {{0.30, 40, 0.07, 0.8}, "screen", "screening", "ok", 0.36, 42},
        {{0.27, 30, 0.06, 0.5}, "screen", "screening", "failed", NAN, NAN},
        {{0.28, 35, 0.065, 0.45}, "screen", "screening", "ok", 0.41, 39},
        {{0.28, 35, 0.065, 0.45}, "confirm", "standard", "ok", 0.39, 300},
        {{0.28, 35, 0.065, 0.45}, "confirm", "standard", "ok", 0.40, 310},
    };
    // Twenty more screening points scattered over the bounds (a fixed LCG, no seeding).
    std::uint64_t lcg = 12345;
    const auto uniform = [&lcg] {
      lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<double>(lcg >> 11) / 9007199254740992.0;
    };
    for (int i = 0; i < 20; ++i) {
      Row row{{0.2 + 0.15 * uniform(), 10 + 50 * uniform(), 0.04 + 0.04 * uniform(),
               0.1 + 0.9 * uniform()},
              "screen",
              "screening",
              "ok",
              0.0,
              35 + 10 * uniform()};
      row.c = 0.38 - 3.0 * std::pow(row.x[0] - 0.28, 2) - 2.0 * std::pow(row.x[3] - 0.45, 2);
      rows.insert(rows.begin() + 3, row);
    }
    const std::size_t rs = 8 * 11;
    H5::CompType t(rs);
    const H5::StrType vstr(H5::PredType::C_S1, H5T_VARIABLE);
    t.insertMember("index", 0, H5::PredType::NATIVE_UINT64);
    t.insertMember("phase", 8, vstr);
    for (int k = 0; k < 4; ++k) t.insertMember(vars[k], 16 + 8 * k, H5::PredType::NATIVE_DOUBLE);
    t.insertMember("fidelity", 48, vstr);
    t.insertMember("seed", 56, H5::PredType::NATIVE_UINT64);
    t.insertMember("status", 64, vstr);
    t.insertMember("pore_volume_ratio", 72, H5::PredType::NATIVE_DOUBLE);
    t.insertMember("wall_time_s", 80, H5::PredType::NATIVE_DOUBLE);
    std::vector<unsigned char> buf(rows.size() * rs);
    for (std::size_t i = 0; i < rows.size(); ++i) {
      unsigned char* p = buf.data() + i * rs;
      const std::uint64_t idx = i, seed = 1 + i;
      std::memcpy(p, &idx, 8);
      std::memcpy(p + 8, &rows[i].phase, 8);
      std::memcpy(p + 16, rows[i].x, 32);
      std::memcpy(p + 48, &rows[i].fidelity, 8);
      std::memcpy(p + 56, &seed, 8);
      std::memcpy(p + 64, &rows[i].status, 8);
      std::memcpy(p + 72, &rows[i].c, 8);
      std::memcpy(p + 80, &rows[i].wall, 8);
    }
    const hsize_t dims[1] = {rows.size()};
    H5::DataSet ds = f.createDataSet("evaluations", t, H5::DataSpace(1, dims));
    ds.write(buf.data(), t);
    fracopt::io::h5::write_string_attribute(ds, "variables", json(vars).dump());
    fracopt::io::h5::write_string_attribute(ds, "units",
                                            json({{"velocity_m_s", "m/s"}, {"gap_s", "s"}}).dump());

    optimum_ = {
        {"schema", "fracopt.optimum/1"},
        {"completed", true},
        {"algorithm", "surrogate"},
        {"termination", "budget"},
        {"bounds",
         {{"velocity_m_s", {0.2, 0.35}},
          {"viscosity_mPa_s", {10, 60}},
          {"concentration", {0.04, 0.08}},
          {"gap_s", {0.1, 1.0}}}},
        {"x",
         {{"velocity_m_s", 0.28},
          {"viscosity_mPa_s", 35.0},
          {"concentration", 0.065},
          {"gap_s", 0.45}}},
        {"pore_volume_ratio",
         {{"mean", 0.395}, {"std_dev", 0.00707}, {"replicas", 2}, {"fidelity", "standard"}}},
        {"evaluations",
         {{"new", 6}, {"from_journal", 0}, {"failed", 1}, {"cache_hits", 0}, {"total", 6}}}};
    H5::Group og = f.createGroup("optimum");
    fracopt::io::h5::write_string_attribute(og, "json", optimum_.dump());
    // /stage_design as the optimizer stores it: the optimum mapped by field::StageDesign.
    const auto d = fracopt::design::parse_design(
        [&] {
          json j = design;
          j["name"] = "ok";
          return j.dump();
        }(),
        "test");
    stage_ =
        fracopt::field::build_stage_design(d, fracopt::field::model_point_with(d, optimum_["x"]));
    H5::Group sg = f.createGroup("stage_design");
    fracopt::io::h5::write_string_attribute(sg, "json", fracopt::field::to_json(stage_).dump());
    return path;
  }

  fs::path dir_;
  json optimum_;
  fracopt::field::StageDesign stage_;
};

TEST(ReportText, EscapingAndBase64) {
  EXPECT_EQ(html_escape(kHostile), "&lt;script&gt;alert(1)&lt;/script&gt;");
  EXPECT_EQ(html_escape("a\"b'&"), "a&quot;b&#39;&amp;");
  EXPECT_EQ(markdown_escape("a|b_c <x>\nd"), "a\\|b\\_c &lt;x&gt; d");
  EXPECT_EQ(base64("Man"), "TWFu");  // RFC 4648 examples
  EXPECT_EQ(base64("Ma"), "TWE=");
  EXPECT_EQ(base64("M"), "TQ==");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

// A bank of one 3 mm column in the 75 mm quarter-scale slot is flagged, not passed off as a
// sandbank (the well-X optimum's bank was such a column).
TEST_F(Report, AOneColumnBankIsCalledMarginal) {
  const json d = json::parse(slurp(fs::path(FRACOPT_SOURCE_DIR) / "designs/well-x-stage.json"));
  const auto out = write_report(write_simulate(d, 0.027, 0.030), dir_ / "rep");
  const std::string md = slurp(out.markdown);
  EXPECT_NE(md.find("27.0 mm / 30.0 mm (4 % of the slot length: a marginal deposit"),
            std::string::npos);
  EXPECT_NE(md.find("A 75 × 15 × 2 mm slot"), std::string::npos);
}

// Issue 17: the stage design sets the schedule beside the same stage pumped continuously and
// the stage's own plan (well X: 12 m3/min as pumped), each difference said as what it is.
TEST_F(Report, StageDesignComparesTheScheduleWithContinuousAndTheStagesPlan) {
  const json d = json::parse(slurp(fs::path(FRACOPT_SOURCE_DIR) / "designs/well-x-stage.json"));
  const auto out = write_report(write_simulate(d, 0.027, 0.030), dir_ / "rep");
  const std::string md = slurp(out.markdown);
  EXPECT_NE(md.find("**Against the stage's plan**"), std::string::npos);
  EXPECT_NE(md.find("| pumping time (min) |"), std::string::npos);
  // 0.27 m/s is 5.02 m3/min: slower than the plan's 12, so it pumps longer; its gaps carry no
  // sand, so it places less than continuous pumping would.
  EXPECT_NE(md.find("Against the same stage pumped continuously"), std::string::npos);
  EXPECT_NE(md.find("t saved ("), std::string::npos);
  EXPECT_NE(md.find("min more ("), std::string::npos);
  EXPECT_NE(md.find("at 12.0 m³/min"), std::string::npos);
  EXPECT_NE(md.find("clean fluid the same"), std::string::npos);

  json plain = d;  // no reference rate: no pumping time compared, and the report says why
  plain["stage"].erase("reference_pump_rate_m3_min");
  const std::string md2 =
      slurp(write_report(write_simulate(plain, 0.027, 0.030), dir_ / "rep2").markdown);
  EXPECT_NE(md2.find("not given"), std::string::npos);
  EXPECT_NE(md2.find("/stage/reference\\_pump\\_rate\\_m3\\_min"), std::string::npos);  // escaped
}

TEST_F(Report, SimulateFileGivesBothFilesWithItsNumbersAndEscapedStrings) {
  const fs::path h5 = write_simulate(hostile_well_x());
  const auto out = write_report(h5, dir_ / "rep");
  ASSERT_TRUE(fs::exists(out.html));
  ASSERT_TRUE(fs::exists(out.markdown));
  const std::string html = slurp(out.html), md = slurp(out.markdown);
  for (const auto* text : {&html, &md}) {
    EXPECT_NE(text->find("0.432"), std::string::npos);  // C = 0.4321
    EXPECT_EQ(text->find("<script"), std::string::npos);
    EXPECT_EQ(text->find("<b>bold"), std::string::npos);
    EXPECT_NE(text->find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
    EXPECT_NE(text->find("400 / 240 / 20 / 140"), std::string::npos);  // particle counts
    EXPECT_NE(text->find("What the model does not capture"), std::string::npos);
    EXPECT_NE(text->find("A 300 × 60 × 2 mm slot"), std::string::npos);  // the design's slot
    EXPECT_NE(text->find("0.0 mm / 300.0 mm (100 % of the slot length)"), std::string::npos);
    EXPECT_EQ(text->find("marginal deposit"), std::string::npos);
    // Issue 16: the pore score, the time averages and the formulation that made them.
    EXPECT_NE(text->find("0.346"), std::string::npos);          // S at the end
    EXPECT_NE(text->find("0.411 ± 0.022"), std::string::npos);  // C over the window
    EXPECT_NE(text->find("0.333 ± 0.011"), std::string::npos);  // S over the window
    EXPECT_NE(text->find("20 samples"), std::string::npos);
    EXPECT_NE(text->find("outline envelope"), std::string::npos);
    EXPECT_NE(text->find("displacement below 0.2 mm over 0.2 s"), std::string::npos);
  }
  // A simulate file with a stage still gets the field mapping of its own point (0.27 m/s):
  // 0.27 x 0.3096 x 60 = 5.01552 m3/min.
  EXPECT_NE(html.find("5.02 m³/min"), std::string::npos);
  // No leftover temporary files.
  for (const auto& e : fs::recursive_directory_iterator(dir_ / "rep"))
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << e.path();
}

TEST_F(Report, ChartsAreDrawnByGnuplotAndEmbedded) {
  if (!Gnuplot().available()) GTEST_SKIP() << "gnuplot not installed";
  const auto out = write_report(write_simulate(hostile_well_x()), dir_ / "rep");
  EXPECT_TRUE(out.warnings.empty()) << out.warnings.front();
  const std::string html = slurp(out.html);
  for (const char* chart : {"charts/bank_profile.svg", "charts/sandbank.png",
                            "charts/pore_ratio_and_height.svg", "charts/particle_counts.svg"}) {
    ASSERT_TRUE(fs::exists(dir_ / "rep" / chart)) << chart;
    const std::string bytes = slurp(dir_ / "rep" / chart);
    if (std::string(chart).ends_with(".svg")) {
      EXPECT_NE(bytes.find("<svg"), std::string::npos);
      EXPECT_NE(html.find("data:image/svg+xml;base64," + base64(bytes)), std::string::npos);
    } else {
      EXPECT_EQ(bytes.substr(0, 4), "\x89PNG");
      EXPECT_NE(html.find("data:image/png;base64," + base64(bytes)), std::string::npos);
    }
  }
  EXPECT_NE(slurp(out.markdown).find("](charts/bank_profile.svg)"), std::string::npos);
}

TEST_F(Report, OptimizeFileScheduleMatchesTheStoredOptimum) {
  const fs::path h5 = write_optimize(hostile_well_x());
  const auto out = write_report(h5, dir_ / "rep");
  const std::string md = slurp(out.markdown), html = slurp(out.html);
  // For looking at the page by hand: FRACOPT_REPORT_SAMPLE_DIR=/tmp/x keeps a copy.
  if (const char* keep = std::getenv("FRACOPT_REPORT_SAMPLE_DIR")) {
    fs::create_directories(keep);
    fs::copy(dir_, keep, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  }
  // The optimum 0.28 m/s maps to 0.28 x 0.3096 x 60 = 5.20128 m3/min, 32.715 bbl/min.
  EXPECT_NEAR(stage_.pump_rate_m3_min, 5.20128, 1e-9);
  EXPECT_NE(md.find("5.20 m³/min = 32.7 bbl/min"), std::string::npos);
  // Recompute the schedule from the stored optimum and find its rows: pad 180 m3 and the first
  // pulse, clean 5.20128 x (0.5 x 500 / 60) x (1 - 0.065) = 20.2633 m3.
  ASSERT_GE(stage_.schedule.size(), 3u);
  EXPECT_NEAR(stage_.schedule[1].clean_m3, 5.20128 * 250.0 / 60.0 * 0.935, 1e-9);
  for (std::size_t i : {0u, 1u, 2u}) {
    const auto& r = stage_.schedule[i];
    const std::string row = "| " + std::to_string(r.step) + " | " + r.fluid;
    EXPECT_NE(md.find(row), std::string::npos) << row;
    EXPECT_NE(md.find(fixed(r.clean_m3, 1) + " | " + fixed(r.slurry_m3, 1) + " | " +
                      fixed(r.proppant_kg, 0)),
              std::string::npos)
        << "step " << r.step;
  }
  EXPECT_NE(md.find(fixed(stage_.total_proppant_kg, 0)), std::string::npos);
  EXPECT_NE(md.find(fixed(100 * stage_.proppant_saved_fraction, 1) + " %"), std::string::npos);
  EXPECT_NE(md.find("0.395 ± 0.007"), std::string::npos);  // confirmed optimum and its spread
  EXPECT_NE(md.find("| velocity\\_m\\_s | m/s | 0.2 | 0.35 | 0.28 |"), std::string::npos);
  EXPECT_NE(html.find("Optimization history"), std::string::npos);
  // The optimum screened at 0.41 and confirmed at 0.39 and 0.40: mean 0.395, std-dev
  // sqrt(2 x 0.005^2) = 0.00707, difference 0.41 - 0.395 = 0.015.
  EXPECT_NE(md.find("| 0.410 | 0.395 ± 0.007 (2) | standard | 0.015 |"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  bool from_file = false;
  const json sd = stage_design_of(read_report_input(h5), &from_file);
  EXPECT_TRUE(from_file);
  if (Gnuplot().available()) {
    EXPECT_TRUE(fs::exists(dir_ / "rep/charts/history.svg"));
    EXPECT_TRUE(fs::exists(dir_ / "rep/charts/variables.svg"));
  }
}

// What the run maximised is named wherever its numbers are: /optimum's mean and the objective
// column are the pore score S for a max_pore_score run (the well-X main job), C otherwise.
TEST_F(Report, TheMaximisedObjectiveIsNamedWhereItsNumbersStand) {
  const std::string c_md =
      slurp(write_report(write_optimize(hostile_well_x()), dir_ / "c").markdown);
  EXPECT_NE(c_md.find("confirmed pore volume ratio C: **0.395"), std::string::npos);
  EXPECT_NE(c_md.find("pore volume ratio C at the optimum: **0.395"), std::string::npos);
  json d = hostile_well_x();
  d["optimization"]["objective"] = "max_pore_score";
  const std::string s_md = slurp(write_report(write_optimize(d), dir_ / "s").markdown);
  EXPECT_NE(s_md.find("confirmed pore score S: **0.395"), std::string::npos);
  EXPECT_NE(s_md.find("pore score S at the optimum: **0.395"), std::string::npos);
  EXPECT_EQ(s_md.find("confirmed pore volume ratio C"), std::string::npos);
  if (Gnuplot().available()) {
    EXPECT_NE(s_md.find("![Pore score S per evaluation]"), std::string::npos);
    EXPECT_NE(s_md.find("![Pore score S against each variable]"), std::string::npos);
    EXPECT_NE(slurp(dir_ / "s/charts/history.svg").find("pore score S"), std::string::npos);
  }
}

TEST_F(Report, NoStageBlockSaysSoInsteadOfGuessing) {
  json d = json::parse(slurp(fs::path(FRACOPT_SOURCE_DIR) / "designs/paper-base-case.json"));
  ASSERT_FALSE(d.contains("stage"));
  const auto out = write_report(write_simulate(d), dir_ / "rep");
  const std::string md = slurp(out.markdown);
  EXPECT_NE(md.find("No field mapping: the design has no stage block"), std::string::npos);
  EXPECT_EQ(md.find("Pump schedule"), std::string::npos);
}

TEST_F(Report, MissingGnuplotLeavesChartsOutWithANote) {
  ReportOptions o;
  o.gnuplot = (dir_ / "no-such-gnuplot").string();
  const auto out = write_report(write_simulate(hostile_well_x()), dir_ / "rep", o);
  EXPECT_FALSE(out.warnings.empty());
  EXPECT_TRUE(out.charts.empty());
  EXPECT_NE(slurp(out.html).find("not drawn"), std::string::npos);
}

TEST_F(Report, BadResultsFilesAreInputErrorsAndWriteNothing) {
  const fs::path rep = dir_ / "rep";
  EXPECT_THROW(write_report(dir_ / "missing.h5", rep), InputError);
  { std::ofstream(dir_ / "text.h5") << "not hdf5 at all"; }
  EXPECT_THROW(write_report(dir_ / "text.h5", rep), InputError);
  const fs::path good = write_simulate(hostile_well_x());
  const std::string bytes = slurp(good);
  { std::ofstream(dir_ / "half.h5", std::ios::binary) << bytes.substr(0, bytes.size() / 2); }
  EXPECT_THROW(write_report(dir_ / "half.h5", rep), InputError);
  {
    H5::H5File f = fracopt::io::create_hdf5_file((dir_ / "other.h5").string());
    fracopt::io::h5::write_string_attribute(f, "schema", "fracopt.results/9");
  }
  try {
    write_report(dir_ / "other.h5", rep);
    ADD_FAILURE() << "another schema accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fracopt.results/9"), std::string::npos);
  }
  {
    // HDF5, but not ours
    H5::H5File f = fracopt::io::create_hdf5_file((dir_ / "plain.h5").string());
  }
  EXPECT_THROW(write_report(dir_ / "plain.h5", rep), InputError);
  EXPECT_FALSE(fs::exists(rep));
}

}  // namespace
