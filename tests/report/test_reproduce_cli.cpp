// `bicopter reproduce` and `bicopter compare` end to end: every experiment and metric key in
// summary.json, pass/miss consistent with the numbers, bad input → exit 2 and no output.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "damped_bench.hpp"
#include "run_bicopter.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kRoot = std::string(" --root ") + BICOPTER_SOURCE_DIR;
const std::string kReferenceBench = std::string(BICOPTER_SOURCE_DIR) + "/benches/reference.toml";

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

// A batch's trials.csv counted by how its trials end: no stop (45° on every bench here) and
// |e| < 1° over the steady window on the true angle and on the estimate.
struct EndCounts {
  int trials = 0, converged = 0, true_misses = 0, estimate_misses = 0;
};
EndCounts end_counts(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  auto cells = [](const std::string& l) {
    std::vector<std::string> v;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) v.push_back(c);
    return v;
  };
  std::getline(in, line);
  const std::vector<std::string> header = cells(line);
  auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t angle = column("max_abs_angle_deg"), truth = column("final_max_abs_error_deg"),
                    estimate = column("estimate_final_max_abs_error_deg");
  EndCounts n;
  while (std::getline(in, line)) {
    const std::vector<std::string> row = cells(line);
    if (row.size() != header.size()) continue;
    const bool contact = !(std::stod(row[angle]) < 45.0);
    const bool true_miss = !(std::stod(row[truth]) < 1.0);
    const bool estimate_miss = !(std::stod(row[estimate]) < 1.0);
    ++n.trials;
    n.true_misses += true_miss ? 1 : 0;
    n.estimate_misses += estimate_miss ? 1 : 0;
    n.converged += !contact && !true_miss && !estimate_miss ? 1 : 0;
  }
  return n;
}

TEST_F(Reproduce, EveryBenchAndControllerHasEveryExperimentItsMetricsAndComputedChecks) {
  const fs::path out = dir_ / "out";
  const std::string damped = write_damped_bench(dir_);
  const auto start = std::chrono::steady_clock::now();
  const Result r = run("reproduce --quiet --no-plots --out " + out.string() + kRoot + " --bench " +
                       kReferenceBench + " --bench " + damped);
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
  // The benches in the order given, each under the two default controllers.
  ASSERT_EQ(s["benches"].size(), 2u);
  EXPECT_EQ(s["benches"][0]["label"], "reference");
  EXPECT_EQ(s["benches"][1]["label"], "damped");
  EXPECT_EQ(s["benches"][1]["bench"]["name"], "damped");
  std::size_t checked_cases = 0;
  for (const nlohmann::json& bench : s["benches"]) {
    ASSERT_EQ(bench["runs"].size(), 2u);
    EXPECT_EQ(bench["runs"][0]["controller"], "paper_tsk");
    EXPECT_EQ(bench["runs"][1]["controller"], "improved_tsk");
    for (const nlohmann::json& run : bench["runs"]) {
      const fs::path dir = out / run["dir"].get<std::string>();
      EXPECT_EQ(run["dir"],
                bench["label"].get<std::string>() + "/" + run["controller"].get<std::string>());
      ASSERT_EQ(run["experiments"].size(), std::size(ids));
      EXPECT_EQ(run["estimator_sensitivity"]["experiments"].size(), 5u);
      for (const char* id : ids) {
        const nlohmann::json& e = run["experiments"][id];
        ASSERT_TRUE(e.is_object()) << id;
        nlohmann::json m, manifest;
        std::ifstream(dir / id / "metrics.json") >> m;
        std::ifstream(dir / id / "manifest.json") >> manifest;
        EXPECT_EQ(e["metrics"], m) << dir << " " << id;  // the keys (and values) of metrics.json
        EXPECT_EQ(manifest["bench"]["name"], bench["bench"]["name"]) << dir << " " << id;
        for (const char* k : {"rmse_deg", "iae_deg_s", "steady_state_error_deg", "overshoot_pct",
                              "settling_time_s", "max_abs_error_deg"}) {
          EXPECT_TRUE(e["metrics"].contains(k)) << id << " " << k;
          EXPECT_TRUE(e["metrics"]["estimate"].contains(k)) << id << " " << k;
        }
        EXPECT_TRUE(fs::exists(dir / id / "trace.csv"));
        if (e["kind"] == "monte_carlo") {
          EXPECT_EQ(e["trials"], 50) << id;
          EXPECT_TRUE(e["metrics"]["std"].contains("rmse_deg")) << id;
          EXPECT_EQ(e["stability"]["trials"], 50) << id;
          EXPECT_EQ(e["pass"], e["stability"]["converged"] == 50) << id;
          // The counts, recomputed from each trial's row: the whole last second on both signals.
          const EndCounts n = end_counts(dir / id / "trials.csv");
          EXPECT_EQ(n.trials, 50) << id;
          EXPECT_EQ(e["stability"]["converged"], n.converged) << dir << " " << id;
          EXPECT_EQ(e["stability"]["true_final_misses"], n.true_misses) << dir << " " << id;
          EXPECT_EQ(e["stability"]["estimate_final_misses"], n.estimate_misses) << dir << id;
          EXPECT_EQ(e["stability"]["window_s"], 1.0) << id;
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
          EXPECT_TRUE(fs::exists(dir / "sensitivity" / "kalman_bias" / id / "metrics.json"));
          // The reproduction's check of this case: the estimate against the paper's figures.
          const nlohmann::json& est = t["estimate"];
          const nlohmann::json& paper = e["paper"];
          const auto limit = [&](const char* key, double target) {
            return paper.contains(key) ? paper[key]["value"].get<double>() : target;
          };
          const bool met =
              est["rmse_deg"].get<double>() <= limit("rmse_deg", 0.2049) &&
              est["overshoot_pct"].get<double>() <= limit("overshoot_pct", 2.9) &&
              est["steady_state_error_deg"].get<double>() <=
                  limit("steady_state_error_deg", 0.415) &&
              est["max_abs_error_deg"].get<double>() <= limit("max_abs_error_deg", 0.86);
          for (const nlohmann::json& c : s["checks"]) {
            if (c["bench"] == bench["label"] && c["controller"] == run["controller"] &&
                c["check"] == std::string(id) + " on the estimate") {
              EXPECT_EQ(c["met"], met) << bench["label"] << " " << run["controller"] << " " << id;
              ++checked_cases;
            }
          }
        }
        if (e["kind"] == "step") {
          EXPECT_TRUE(e["pass"].is_null());
        }
      }
    }
  }
  EXPECT_EQ(checked_cases, 2u * 2u * 5u);
  // Per bench and controller: five cases, every case, Monte Carlo convergence.
  EXPECT_EQ(s["checks"].size(), 2u * 2u * 7u);
  EXPECT_DOUBLE_EQ(
      s["benches"][0]["runs"][0]["experiments"]["track_10"]["paper"]["rmse_deg"]["value"]
          .get<double>(),
      0.2049);
  std::ifstream md(out / "report.md");
  std::string text, line;
  while (std::getline(md, line)) text += line + "\n";
  EXPECT_NE(text.find("simulations on a reconstructed plant, not hardware measurements"),
            std::string::npos);
  EXPECT_NE(text.find("inferred from the paper's own reported figures"), std::string::npos);
  for (const char* heading :
       {"## The paper's figures against ours, on the estimate", "## Checks of the reproduction",
        "## Monte Carlo statistics", "## The forced-rotor test, in both readings",
        "## The design of paper_tsk on the damped bench (paper Figures 8–10)",
        "## improved_tsk on the damped bench"})
    EXPECT_NE(text.find(heading), std::string::npos) << heading;
  EXPECT_NE(text.find("No rate or integral term: the paper's form."), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_TRUE(fs::exists(out / "figures" / "damped_improved_tsk_track_10_lyapunov_v.svg"));
  EXPECT_TRUE(fs::exists(out / "figures" / "damped_paper_tsk_design_membership.svg"));
  EXPECT_TRUE(fs::exists(out / "models" / "damped_improved_tsk.toml"));
  EXPECT_EQ(hidden_leftovers(), 0u);
}

TEST_F(Reproduce, WithoutBenchItRunsEveryBenchOfTheRootOnce) {
  // A root whose benches/ holds the reference bench and a damped one; the rest is the source's.
  const fs::path root = dir_ / "root";
  fs::create_directories(root / "benches");
  for (const char* sub : {"scenarios", "controllers", "models", "data"})
    fs::create_directory_symlink(fs::path(BICOPTER_SOURCE_DIR) / sub, root / sub);
  fs::copy_file(kReferenceBench, root / "benches" / "reference.toml");
  fs::copy_file(write_damped_bench(dir_), root / "benches" / "damped.toml");
  const fs::path out = dir_ / "out";
  const Result r =
      run("reproduce --quiet --no-plots --experiments step_10 --root " + root.string() + " --out " +
          out.string() + " --controller " + (root / "controllers" / "pid.toml").string() +
          " --controller " + (root / "controllers" / "pid.toml").string());
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  ASSERT_EQ(s["benches"].size(), 2u);  // sorted by file name
  EXPECT_EQ(s["benches"][0]["label"], "damped");
  EXPECT_EQ(s["benches"][1]["label"], "reference");
  ASSERT_EQ(s["benches"][0]["runs"].size(), 1u);  // the profile given twice runs once
  EXPECT_TRUE(fs::exists(out / "damped" / "pid" / "step_10" / "trace.csv"));
  EXPECT_TRUE(s["checks"].empty());  // no tracking case, no batch: nothing to check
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
