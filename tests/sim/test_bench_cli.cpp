// `--bench FILE` on every command that simulates: it changes the result, the manifest records
// it, the reference bench file runs exactly as no --bench, and a bad bench file exits 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "damped_bench.hpp"
#include "run_bicopter.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = BICOPTER_SOURCE_DIR;
const std::string kStep = kSource + "/scenarios/step_10.toml";
const std::string kReference = kSource + "/benches/reference.toml";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(read(p)); }

class BenchCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bench_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    heavy_ = write_damped_bench(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string out(const char* name) const { return (dir_ / name).string(); }
  fs::path dir_;
  std::string heavy_;
};

TEST_F(BenchCli, RunOnABenchChangesTheResultAndTheManifestSaysWhichBench) {
  ASSERT_EQ(run("run " + kStep + " --quiet --no-plots --out " + out("plain")).code, 0);
  const Result r =
      run("run " + kStep + " --bench " + heavy_ + " --quiet --no-plots --out " + out("damped"));
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json plain = read_json(out("plain") + "/manifest.json");
  EXPECT_EQ(plain["bench"]["name"], "reference");
  EXPECT_TRUE(plain["bench"]["file"].is_null());
  const nlohmann::json damped = read_json(out("damped") + "/manifest.json");
  EXPECT_EQ(damped["bench"]["name"], "damped");
  EXPECT_EQ(damped["bench"]["file"], heavy_);
  EXPECT_EQ(damped["bench"]["resolved"], fs::absolute(heavy_).lexically_normal().string());
  EXPECT_EQ(damped["bench"]["content_hash"].get<std::string>().rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(damped["config"]["plant"]["bearing_damping_n_m_s_per_rad"], 0.03);
  const double rmse_plain = read_json(out("plain") + "/metrics.json")["rmse_deg"];
  const double rmse_damped = read_json(out("damped") + "/metrics.json")["rmse_deg"];
  EXPECT_GT(std::abs(rmse_damped - rmse_plain), 1e-3) << rmse_plain << " " << rmse_damped;
}

TEST_F(BenchCli, TheReferenceBenchFileRunsExactlyAsNoBench) {
  ASSERT_EQ(run("run " + kStep + " --quiet --no-plots --out " + out("plain")).code, 0);
  ASSERT_EQ(
      run("run " + kStep + " --bench " + kReference + " --quiet --no-plots --out " + out("file"))
          .code,
      0);
  EXPECT_EQ(read(out("plain") + "/trace.csv"), read(out("file") + "/trace.csv"));
  EXPECT_EQ(read(out("plain") + "/metrics.json"), read(out("file") + "/metrics.json"));
  EXPECT_EQ(read_json(out("file") + "/manifest.json")["bench"]["name"], "reference");
}

TEST_F(BenchCli, ReproduceAndCompareRunOnTheBench) {
  const Result r = run("reproduce --root " + kSource + " --experiments step_10 --bench " + heavy_ +
                       " --quiet --no-plots --out " + out("reproduce"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(read_json(out("reproduce") + "/summary.json")["benches"][0]["bench"]["name"], "damped");
  EXPECT_EQ(
      read_json(out("reproduce") + "/damped/paper_tsk/step_10/manifest.json")["bench"]["file"],
      heavy_);
  EXPECT_NE(read(out("reproduce") + "/report.md").find("Bench: **damped**"), std::string::npos);
  const Result c = run("compare --root " + kSource + " --experiments step_10 --controller " +
                       kSource + "/controllers/pid.toml --bench " + heavy_ +
                       " --quiet --no-plots --out " + out("compare"));
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_EQ(read_json(out("compare") + "/compare.json")["bench"]["name"], "damped");
  EXPECT_EQ(read_json(out("compare") + "/compare/pid/step_10/manifest.json")["bench"]["name"],
            "damped");
}

TEST_F(BenchCli, TuneEvaluatesOnTheBench) {
  const std::string spec = kSource + "/tests/tune/data/short.toml --evaluate";
  const Result plain = run("tune " + spec);
  const Result damped = run("tune " + spec + " --bench " + heavy_);
  ASSERT_EQ(plain.code, 0) << plain.output;
  ASSERT_EQ(damped.code, 0) << damped.output;
  const auto cost = [](const std::string& s) { return std::stod(s.substr(s.find("cost ") + 5)); };
  EXPECT_NE(cost(plain.output), cost(damped.output)) << plain.output << damped.output;
}

TEST_F(BenchCli, ABadBenchFileExitsTwoAndWritesNothing) {
  const std::string bad = (dir_ / "bad.toml").string();
  std::ofstream(bad) << "[bench]\nname = \"b\"\ndescription = \"d\"\n[loop]\nduration_s = 3\n";
  for (const std::string& command :
       {"run " + kStep + " --out " + out("r"),
        "reproduce --root " + kSource + " --experiments step_10 --out " + out("r"),
        "tune " + kSource + "/tests/tune/data/short.toml --evaluate"}) {
    const Result r = run(command + " --bench " + bad);
    EXPECT_EQ(r.code, 2) << command << "\n" << r.output;
    EXPECT_NE(r.output.find(bad + ":5:14: error: 'loop.duration_s' is not a bench key"),
              std::string::npos)
        << command << "\n"
        << r.output;
    EXPECT_FALSE(fs::exists(out("r"))) << command;
  }
}

}  // namespace
