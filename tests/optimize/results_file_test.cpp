#include <filesystem>
#include <unistd.h>

#include <H5Cpp.h>
#include <gtest/gtest.h>

#include "fracopt/io/evaluation_table.hpp"
#include "fracopt/optimize/optimizer.hpp"
#include "fracopt/optimize/test_functions.hpp"

namespace fo = fracopt::optimize;
namespace ft = fracopt::optimize::testing;

TEST(ResultsFile, EvaluationsAndOptimumRoundTrip) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kNoisy);
  fo::OptimizerOptions o;
  o.algorithm = fo::Algorithm::kLnBobyqa;
  o.max_evaluations = 30;
  o.confirm_candidates = 2;
  o.confirm_replicas = 3;
  const auto s = fo::Optimizer(f.variables, o).run(ft::make_evaluator(f));
  ASSERT_TRUE(s.completed);

  const auto dir =
      std::filesystem::temp_directory_path() / ("fracopt_results_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "opt.h5").string();
  fo::write_results(path, s, [](H5::H5File& file) { file.createGroup("design"); });
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  H5::H5File file(path, H5F_ACC_RDONLY);
  const auto table = fracopt::io::read_evaluation_table(file);
  EXPECT_EQ(table.variable_names, (std::vector<std::string>{"velocity_m_s", "viscosity_mPa_s",
                                                            "concentration", "gap_s"}));
  EXPECT_EQ(table.variable_units, (std::vector<std::string>{"m/s", "mPa*s", "1", "s"}));
  ASSERT_EQ(table.records.size(), s.records.size());
  int confirms = 0;
  for (std::size_t i = 0; i < s.records.size(); ++i) {
    EXPECT_EQ(table.records[i].x, s.records[i].x);
    EXPECT_EQ(table.records[i].seed, s.records[i].seed);
    EXPECT_EQ(table.records[i].fidelity, s.records[i].fidelity);
    EXPECT_EQ(table.records[i].pore_volume_ratio, s.records[i].pore_volume_ratio);
    confirms += table.records[i].phase == "confirm";
  }
  EXPECT_EQ(confirms, 2 * 3);

  const nlohmann::json opt = fracopt::io::read_optimum(file);
  EXPECT_EQ(opt.at("schema").get<std::string>(), "fracopt.optimum/1");
  EXPECT_EQ(opt["pore_volume_ratio"]["mean"].get<double>(), s.best_value);
  EXPECT_EQ(opt["pore_volume_ratio"]["replicas"], 3);
  EXPECT_EQ(opt["pore_volume_ratio"]["fidelity"], "standard");
  EXPECT_EQ(opt.at("x").at("gap_s").get<double>(), s.best_x[3]);
  EXPECT_EQ(opt["candidates"].size(), 2u);
  EXPECT_TRUE(opt["failure_policy"].get<std::string>().find("penal") != std::string::npos ||
              opt["failure_policy"].get<std::string>().find("scored") != std::string::npos);
  EXPECT_TRUE(file.nameExists("design"));
  std::filesystem::remove_all(dir);
}

TEST(RunSummary, BriefReportNamesTheEssentials) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kSmooth);
  fo::OptimizerOptions o;
  o.algorithm = fo::Algorithm::kGnDirectL;
  o.max_evaluations = 50;
  const auto s = fo::Optimizer(f.variables, o).run(ft::make_evaluator(f));
  const std::string r = s.brief_report();
  EXPECT_NE(r.find("GN_DIRECT_L"), std::string::npos) << r;
  EXPECT_NE(r.find("evaluation budget reached (50)"), std::string::npos) << r;
  EXPECT_NE(r.find("MAXEVAL_REACHED"), std::string::npos) << r;
  EXPECT_NE(r.find("velocity_m_s="), std::string::npos) << r;
  EXPECT_NE(r.find("3 replicas"), std::string::npos) << r;
}
