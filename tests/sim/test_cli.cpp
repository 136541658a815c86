// The bicopter program: help, good runs, and bad input → file:line:col, exit 2, no output.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "run_bicopter.hpp"

namespace fs = std::filesystem;

namespace {

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bicopter_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  fs::path dir_;
};

const std::string kScenarios = std::string(BICOPTER_SOURCE_DIR) + "/scenarios/";

TEST_F(Cli, HelpExplainsTheCommands) {
  const Result top = run("--help");
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.output.find("run"), std::string::npos);
  const Result sub = run("run --help");
  EXPECT_EQ(sub.code, 0);
  EXPECT_NE(sub.output.find("--set"), std::string::npos);
  EXPECT_NE(sub.output.find("--out"), std::string::npos);
}

TEST_F(Cli, RunWritesTraceMetricsManifestAndPlots) {
  const fs::path out = dir_ / "out";
  const Result r = run("run " + kScenarios + "track_10.toml --quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"trace.csv", "metrics.json", "manifest.json", "plot.gp", "angle.png",
                        "angle.svg", "error.png", "error.svg", "commands.png", "commands.svg"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  nlohmann::json m;
  std::ifstream(out / "metrics.json") >> m;
  for (const char* k : {"rmse_deg", "iae_deg_s", "max_abs_error_deg", "steady_state_error_deg",
                        "overshoot_pct", "settling_time_s"}) {
    EXPECT_TRUE(m.contains(k)) << k;
    EXPECT_TRUE(m["estimate"].contains(k)) << k;
  }
  nlohmann::json manifest;
  std::ifstream(out / "manifest.json") >> manifest;
  EXPECT_EQ(manifest["seed"], 1);
  EXPECT_TRUE(manifest.contains("git_revision"));
  EXPECT_EQ(manifest["config"]["trajectory"]["move"][0]["target_deg"], 10.0);
  std::ifstream trace(out / "trace.csv");
  std::string header;
  std::getline(trace, header);
  EXPECT_EQ(header.rfind("t_s,reference_deg,theta_deg,theta_est_deg,", 0), 0u);
  const std::string lyapunov = ",lyapunov_v_j,lyapunov_vdot_w";
  ASSERT_GE(header.size(), lyapunov.size());
  EXPECT_EQ(header.substr(header.size() - lyapunov.size()), lyapunov);
}

TEST_F(Cli, BadInputExitsTwoWithFileLineColumnAndLeavesNothing) {
  const struct {
    const char* text;
    const char* expected;
  } cases[] = {
      {"[plant]\nmass = 1\n", ":2:8: error: unknown key 'plant.mass'"},
      {"[plant]\narm_m = true\n", ":2:9: error: plant.arm_m: expected a number"},
      {"[plant]\narm_m = 7\n", ":2:9: error: plant.arm_m must be in [0.05, 1] m, got 7"},
      {"[plant]\narm_m = = 1\n", ":2:9: error: malformed TOML"},
  };
  for (const auto& c : cases) {
    const std::string file = write("bad.toml", c.text);
    const fs::path out = dir_ / "never";
    const Result r = run("run " + file + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << c.text;
    EXPECT_NE(r.output.find(file + c.expected), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
  std::size_t leftovers = 0;
  for (const auto& e : fs::directory_iterator(dir_))
    leftovers += e.path().filename().string()[0] == '.';
  EXPECT_EQ(leftovers, 0u);
}

TEST_F(Cli, BadOverrideAndMissingFileExitTwo) {
  Result r = run("run " + kScenarios + "track_10.toml --set imu.dlpf_cfg=8 --out " +
                 (dir_ / "x").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--set 1:1:14: error: imu.dlpf_cfg must be an integer in [0, 6], got 8"),
            std::string::npos)
      << r.output;
  r = run("run " + (dir_ / "missing.toml").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("missing.toml:1:1: error: cannot open scenario file"), std::string::npos);
  r = run("run");  // missing argument
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

TEST_F(Cli, ExistingOutputIsReplacedOnlyWhenTheRunSucceeds) {
  const fs::path out = dir_ / "out";
  const std::string good = "run " + kScenarios + "step_10.toml --quiet --no-plots --out ";
  ASSERT_EQ(run(good + out.string() + " --set seed=2").code, 0);
  std::ofstream(out / "keep.txt") << "old";  // inside bicopter's own output
  const std::string bad = write("bad.toml", "[plant]\narm_m = 7\n");
  EXPECT_EQ(run("run " + bad + " --out " + out.string()).code, 2);
  EXPECT_TRUE(fs::exists(out / "keep.txt"));
  EXPECT_EQ(run(good + out.string()).code, 0);
  EXPECT_FALSE(fs::exists(out / "keep.txt"));
  EXPECT_TRUE(fs::exists(out / "metrics.json"));
}

TEST_F(Cli, MamdaniFllWritesTheScenariosController) {
  const fs::path out = dir_ / "m.fll";
  const Result r = run("mamdani-fll " + kScenarios +
                       "track_10.toml --set controller.kind=mamdani "
                       "--set controller.mamdani.output_range_us=80 --out " +
                       out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::stringstream file;
  file << std::ifstream(out).rdbuf();
  const std::string text = file.str();
  EXPECT_NE(text.find("  range: -80 80\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  defuzzifier: Centroid 100\n"), std::string::npos);
  EXPECT_NE(text.find("  rule: if e is NVB and de is PVB then u is ZE\n"), std::string::npos);
  std::size_t rules = 0;
  for (std::size_t at = text.find("rule: "); at != std::string::npos;
       at = text.find("rule: ", at + 1))
    ++rules;
  EXPECT_EQ(rules, 81u);
  // Only a Mamdani scenario has a Mamdani controller to write.
  const Result pid = run("mamdani-fll " + kScenarios + "track_10.toml --set controller.kind=pid");
  EXPECT_EQ(pid.code, 2);
  EXPECT_NE(pid.output.find("not \"mamdani\""), std::string::npos) << pid.output;
}

}  // namespace
