// The paper's numbers file: the shipped one loads with a source for every number, and bad
// files are rejected with file:line:col.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bicopter/diagnostic.hpp"
#include "bicopter/report/paper_results.hpp"
#include "bicopter/report/suite.hpp"

namespace {

const std::string kData = std::string(BICOPTER_SOURCE_DIR) + "/data/paper_results.toml";

TEST(PaperResults, ShippedFileHasTheTextsNumbersWithSources) {
  const bicopter::PaperResults p = bicopter::load_paper_results(kData);
  ASSERT_NE(p.find("track_10", "rmse_deg"), nullptr);
  EXPECT_DOUBLE_EQ(*p.find("track_10", "rmse_deg")->value, 0.2049);
  EXPECT_DOUBLE_EQ(*p.find("track_20", "max_abs_error_deg")->value, 0.86);
  EXPECT_DOUBLE_EQ(*p.find("track_12", "overshoot_pct")->value, 1.8333);
  EXPECT_EQ(p.find("track_12", "max_abs_error_deg"), nullptr);  // not reported
  EXPECT_EQ(p.find("mc_step_10", "steady_state_error_deg")->display(), "0.2268 ± 0.055");
  for (const auto& [id, e] : p.experiments) {
    for (const auto& [key, v] : e.metrics) EXPECT_FALSE(v.source.empty()) << id << " " << key;
  }
  // Every experiment of the suite has an entry (even if only notes), and nothing else does.
  for (const bicopter::ExperimentSpec& s : bicopter::paper_suite())
    EXPECT_EQ(p.experiments.count(s.id), 1u) << s.id;
  EXPECT_EQ(p.experiments.size(), bicopter::paper_suite().size());
  EXPECT_EQ(p.literature.size(), 5u);
  EXPECT_DOUBLE_EQ(p.targets.tracking_rmse_deg, 0.2049);
  EXPECT_DOUBLE_EQ(p.targets.tracking_overshoot_pct, 2.9);
  EXPECT_DOUBLE_EQ(p.targets.tracking_steady_state_error_deg, 0.415);
  EXPECT_DOUBLE_EQ(p.targets.tracking_max_abs_error_deg, 0.86);
  EXPECT_DOUBLE_EQ(p.targets.robust_max_deviation_deg, 3.81);
  EXPECT_DOUBLE_EQ(p.targets.mc_final_error_deg, 1.0);
}

// A file of this test's own: ctest runs the tests of this file in parallel processes.
std::string scratch_path() {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return (std::filesystem::temp_directory_path() / ("paper_bad_" + test + ".toml")).string();
}

std::string first_error(const std::string& text) {
  const std::string path = scratch_path();
  std::ofstream(path) << text;
  try {
    bicopter::load_paper_results(path);
  } catch (const bicopter::InputError& e) {
    return e.diagnostics().front().format().substr(path.size());
  }
  return "no error";
}

// Every error of a paper-results file at once, each at its place.
std::vector<std::string> all_errors(const std::string& text) {
  const std::string path = scratch_path();
  std::ofstream(path) << text;
  std::vector<std::string> v;
  try {
    bicopter::load_paper_results(path);
  } catch (const bicopter::InputError& e) {
    for (const bicopter::Diagnostic& d : e.diagnostics())
      v.push_back(d.format().substr(path.size()));
  }
  return v;
}

TEST(PaperResults, BadFilesNameTheLineAndColumn) {
  const std::string targets =
      "[targets]\ntracking_rmse_deg = 0.2\ntracking_overshoot_pct = 2\n"
      "tracking_steady_state_error_deg = 0.4\n"
      "tracking_max_abs_error_deg = 0.8\nrobust_max_deviation_deg = 3\n"
      "mc_final_error_deg = 1\nreturn_band_deg = 1\nreturn_hold_s = 1\n";
  EXPECT_EQ(first_error(targets), "no error");
  EXPECT_EQ(first_error("[experiment.a]\nrmse_deg = { value = 1 }\n" + targets),
            ":2:12: error: experiment.a.rmse_deg: every reported number needs a source");
  EXPECT_EQ(first_error("[experiment.a]\nrmse = { value = 1, source = \"x\" }\n" + targets),
            ":2:8: error: unknown metric 'experiment.a.rmse'");
  EXPECT_EQ(first_error("[experiment.a]\nrmse_deg = { value = \"1\", source = \"x\" }\n" + targets),
            ":2:12: error: experiment.a.rmse_deg: needs a value or a text");
  EXPECT_EQ(
      all_errors("[experiment.a]\nrmse_deg = { value = \"1\", source = \"x\" }\n" + targets),
      (std::vector<std::string>{":2:12: error: experiment.a.rmse_deg: needs a value or a text",
                                ":2:22: error: experiment.a.rmse_deg.value: expected a number"}));
  EXPECT_EQ(first_error("[paper]\ncitation = \"x\"\n"),
            ":1:1: error: the [targets] table is missing");
  EXPECT_EQ(first_error("[targets]\ntracking_rmse_deg = 0.2\n"),
            ":1:1: error: targets.tracking_overshoot_pct is missing");
  EXPECT_EQ(first_error("x = = 1").rfind(":1:5: error: malformed TOML: ", 0), 0u);
}

TEST(PaperResults, EveryErrorAtOnceWithSuggestions) {
  EXPECT_EQ(all_errors("[experiment.a]\nrmse_dg = { value = 1, source = \"x\" }\n"
                       "iae_deg_s = { value = \"1\", sourc = \"y\" }\n"
                       "[[literature]]\nref = \"r\"\nmethd = \"m\"\n"
                       "[targets]\ntracking_rmse_deg = \"low\"\n"),
            (std::vector<std::string>{
                ":2:11: error: unknown metric 'experiment.a.rmse_dg' (did you mean 'rmse_deg'?)",
                ":3:13: error: experiment.a.iae_deg_s: every reported number needs a source",
                ":3:13: error: experiment.a.iae_deg_s: needs a value or a text",
                ":3:23: error: experiment.a.iae_deg_s.value: expected a number",
                ":3:36: error: unknown key 'experiment.a.iae_deg_s.sourc' (did you mean "
                "'experiment.a.iae_deg_s.source'?)",
                ":4:1: error: literature: ref and source are required",
                ":6:9: error: unknown key 'literature.methd' (did you mean 'literature.method'?)",
                ":7:1: error: targets.tracking_overshoot_pct is missing",
                ":7:1: error: targets.tracking_steady_state_error_deg is missing",
                ":7:1: error: targets.tracking_max_abs_error_deg is missing",
                ":7:1: error: targets.robust_max_deviation_deg is missing",
                ":7:1: error: targets.mc_final_error_deg is missing",
                ":7:1: error: targets.return_band_deg is missing",
                ":7:1: error: targets.return_hold_s is missing",
                ":8:21: error: targets.tracking_rmse_deg: expected a number"}));
}

}  // namespace
