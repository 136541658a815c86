// `bicopter reproduce` and `bicopter compare` end to end: every experiment and metric key in
// summary.json, pass/miss consistent with the numbers, bad input → exit 2 and no output.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "run_bicopter.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kRoot = std::string(" --root ") + BICOPTER_SOURCE_DIR;

class Reproduce : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bicopter_report_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t hidden_leftovers() const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) n += e.path().filename().string()[0] == '.';
    return n;
  }
  fs::path dir_;
};

TEST_F(Reproduce, SummaryHasEveryExperimentItsMetricsAndComputedVerdicts) {
  const fs::path out = dir_ / "out";
  const auto start = std::chrono::steady_clock::now();
  const Result r = run("reproduce --quiet --no-plots --out " + out.string() + kRoot);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_LT(seconds, 60.0);
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  EXPECT_EQ(s["note"], "simulated on a reconstructed plant, not hardware measurements");
  const char* ids[] = {"step_10",
                       "track_10",
                       "track_12",
                       "track_15",
                       "track_17",
                       "track_20",
                       "robust_rotor1_high",
                       "robust_rotor2_high",
                       "robust_alternating",
                       "robust_rotor1_high_additive",
                       "robust_rotor2_high_additive",
                       "robust_alternating_additive",
                       "mc_track_10",
                       "mc_track_20",
                       "mc_step_10"};
  ASSERT_EQ(s["experiments"].size(), std::size(ids));
  for (const char* id : ids) {
    const nlohmann::json& e = s["experiments"][id];
    ASSERT_TRUE(e.is_object()) << id;
    nlohmann::json m;
    std::ifstream(out / id / "metrics.json") >> m;
    EXPECT_EQ(e["metrics"], m) << id;  // the keys (and values) of metrics.json
    for (const char* k : {"rmse_deg", "iae_deg_s", "steady_state_error_deg", "overshoot_pct",
                          "settling_time_s", "max_abs_error_deg"}) {
      EXPECT_TRUE(e["metrics"].contains(k)) << id << " " << k;
      EXPECT_TRUE(e["metrics"]["estimate"].contains(k)) << id << " " << k;
    }
    for (const char* f : {"trace.csv", "manifest.json"}) EXPECT_TRUE(fs::exists(out / id / f));
    if (e["kind"] == "monte_carlo") {
      EXPECT_EQ(e["trials"], 50) << id;
      EXPECT_TRUE(e["metrics"]["std"].contains("rmse_deg")) << id;
      EXPECT_EQ(e["stability"]["trials"], 50) << id;
      EXPECT_EQ(e["pass"], e["stability"]["stable"] == 50) << id;
    }
    if (e["kind"] == "tracking") {
      const nlohmann::json& t = e["metrics"];
      const bool expected = t["rmse_deg"].get<double>() <= 0.2049 &&
                            t["overshoot_pct"].get<double>() <= 2.9 &&
                            t["steady_state_error_deg"].get<double>() <= 0.415 &&
                            t["max_abs_error_deg"].get<double>() <= 0.86;
      EXPECT_EQ(e["pass"], expected) << id;
      ASSERT_EQ(e["checks"].size(), 4u);
      EXPECT_DOUBLE_EQ(e["checks"][0]["value"].get<double>(), t["rmse_deg"].get<double>());
    }
    if (e["kind"] == "step") {
      EXPECT_TRUE(e["pass"].is_null());
    }
  }
  EXPECT_DOUBLE_EQ(s["experiments"]["track_10"]["paper"]["rmse_deg"]["value"].get<double>(),
                   0.2049);
  // The comparison covers every profile in controllers/, whichever profiles ship there.
  std::set<std::string> shipped, compared;
  for (const auto& f : fs::directory_iterator(fs::path(BICOPTER_SOURCE_DIR) / "controllers"))
    if (f.path().extension() == ".toml") shipped.insert(f.path().stem().string());
  for (const auto& c : s["comparison"]["controllers"])
    compared.insert(c["label"].get<std::string>());
  EXPECT_GE(shipped.size(), 2u);
  EXPECT_EQ(compared, shipped);
  std::ifstream md(out / "report.md");
  std::string first, second;
  std::getline(md, first);
  std::getline(md, second);
  std::getline(md, second);
  EXPECT_NE(second.find("simulations on a reconstructed plant, not hardware measurements"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_TRUE(fs::exists(out / "figures" / "track_10_lyapunov_v.svg"));
  EXPECT_TRUE(fs::exists(out / "figures" / "compare_track_20_angle.svg"));
  EXPECT_EQ(hidden_leftovers(), 0u);
}

TEST_F(Reproduce, BadControllerExitsTwoAndWritesNothing) {
  const fs::path out = dir_ / "out";
  Result r = run("reproduce --out " + out.string() + kRoot + " --controller " +
                 (dir_ / "missing.toml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("missing.toml:1:1: error: cannot open controller profile"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));
  std::ofstream(dir_ / "bad.toml") << "[controller]\nkind = \"fuzzy\"\n";
  r = run("reproduce --out " + out.string() + kRoot + " --controller " +
          (dir_ / "bad.toml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("bad.toml:2:8: error:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  r = run("reproduce --out " + out.string() + kRoot + " --experiments track_10,nope");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown experiment 'nope'"), std::string::npos) << r.output;
  r = run("compare --out " + out.string() + kRoot + " --controller " +
          (dir_ / "missing.toml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(hidden_leftovers(), 0u);
}

TEST_F(Reproduce, CompareRunsEachProfileAndSaysWhereTskWinsAndLoses) {
  const fs::path out = dir_ / "cmp";
  const std::string c = std::string(BICOPTER_SOURCE_DIR) + "/controllers/";
  const Result r =
      run("compare --quiet --out " + out.string() + kRoot + " --controller " + c +
          "pid.toml --controller " + c + "initial_tsk.toml --experiments track_10,mc_step_10");
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json j;
  std::ifstream(out / "compare.json") >> j;
  ASSERT_EQ(j["controllers"].size(), 2u);
  EXPECT_EQ(j["controllers"][0]["label"], "pid");
  EXPECT_EQ(j["reference"], "initial_tsk");
  for (const auto& ctl : j["controllers"]) {
    EXPECT_GT(ctl["update_ns_median"].get<double>(), 0.0);
    EXPECT_EQ(ctl["experiments"]["mc_step_10"]["trials"], 50);
    for (const char* key :
         {"effort_variation_pct", "effort_rms_pct", "effort_delta_rms_pct", "effort_hf_pct"})
      EXPECT_TRUE(ctl["experiments"]["track_10"]["effort"][key].is_number()) << key;
    EXPECT_TRUE(
        fs::exists(out / "compare" / ctl["label"].get<std::string>() / "track_10" / "trace.csv"));
  }
  std::ifstream md(out / "compare.md");
  std::string text, line;
  while (std::getline(md, line)) text += line + "\n";
  EXPECT_NE(text.find("**track_10**: initial_tsk wins on"), std::string::npos);
  // The tuning of each: pid.toml's header records its tuning, initial_tsk.toml is hand-made.
  EXPECT_TRUE(j["controllers"][0]["tuned_cost"].is_number());
  EXPECT_TRUE(j["controllers"][1]["tuned_cost"].is_null());
  EXPECT_NE(text.find("| 1 | pid | `bicopter tune tuning/pid.toml` on the reference bench"),
            std::string::npos);
  EXPECT_NE(text.find("| — | initial_tsk | not tuned"), std::string::npos);
  EXPECT_NE(text.find("The paper's Table 9 (literature values"), std::string::npos);
}

}  // namespace
