// `bicopter compare --bench FILE` flies the profiles tuned for that bench (controllers/<bench>/)
// and ranks by tuning cost only the profiles tuned on the bench it runs on.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_bicopter.hpp"
#include "test_dir.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = BICOPTER_SOURCE_DIR;
const std::string kPaperRig = kSource + "/benches/paper_rig.toml";

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class CompareBench : public TestDir {};

TEST_F(CompareBench, FliesTheBenchsProfilesAndRanksThemByTheirTuningCost) {
  const fs::path out = dir_ / "cmp";
  const Result r = run("compare --quiet --no-plots --out " + out.string() + " --root " + kSource +
                       " --bench " + kPaperRig + " --experiments track_10");
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json j;
  std::ifstream(out / "compare.json") >> j;
  EXPECT_EQ(j["bench"]["name"], "paper_rig");
  std::vector<std::string> labels;
  std::vector<std::pair<double, std::string>> by_cost;
  for (const auto& c : j["controllers"]) {
    labels.push_back(c["label"]);
    EXPECT_NE(c["profile"].get<std::string>().find("controllers/paper_rig/"), std::string::npos);
    EXPECT_TRUE(c["tuned_on_this_bench"].get<bool>()) << c["label"];
    by_cost.emplace_back(c["tuned_cost"].get<double>(), c["label"]);
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"lqr", "mamdani", "pdc_tsk", "pid", "state_feedback",
                                              "tsk2_tuned", "tsk_tuned"}));
  std::sort(by_cost.begin(), by_cost.end());
  const std::string md = read_text(out / "compare.md");
  for (std::size_t i = 0; i < by_cost.size(); ++i) {
    const std::string row =
        "| " + std::to_string(i + 1) + " | " + by_cost[i].second + " | `bicopter tune tuning/";
    EXPECT_NE(md.find(row), std::string::npos) << row;
  }

  // What the comparison shows is what the profile flies on the bench.
  const fs::path single = dir_ / "run";
  ASSERT_EQ(run("run --quiet --no-plots --out " + single.string() + " --bench " + kPaperRig +
                " --controller " + kSource + "/controllers/paper_rig/pid.toml " + kSource +
                "/scenarios/track_10.toml")
                .code,
            0);
  nlohmann::json m;
  std::ifstream(single / "metrics.json") >> m;
  const auto pid = std::find_if(j["controllers"].begin(), j["controllers"].end(),
                                [](const nlohmann::json& c) { return c["label"] == "pid"; });
  ASSERT_NE(pid, j["controllers"].end());
  EXPECT_EQ((*pid)["experiments"]["track_10"]["rmse_deg"], m["rmse_deg"]);
}

TEST_F(CompareBench, AProfileTunedOnAnotherBenchIsNotRanked) {
  const std::string reference_pid = kSource + "/controllers/pid.toml";
  const std::string rig_pid = kSource + "/controllers/paper_rig/pid.toml";
  const struct {
    const char* name;
    std::string bench_option;
    bool reference_ranked;
  } cases[] = {{"paper_rig", " --bench " + kPaperRig, false}, {"reference", "", true}};
  for (const auto& c : cases) {
    const fs::path out = dir_ / c.name;
    const Result r = run("compare --quiet --no-plots --out " + out.string() + " --root " + kSource +
                         c.bench_option + " --controller " + reference_pid + " --controller " +
                         rig_pid + " --experiments track_10");
    ASSERT_EQ(r.code, 0) << r.output;
    nlohmann::json j;
    std::ifstream(out / "compare.json") >> j;
    ASSERT_EQ(j["controllers"].size(), 2u);
    EXPECT_EQ(j["controllers"][0]["label"], "pid");
    EXPECT_EQ(j["controllers"][1]["label"], "pid_2");
    EXPECT_EQ(j["controllers"][0]["tuned_on_this_bench"], c.reference_ranked) << c.name;
    EXPECT_EQ(j["controllers"][1]["tuned_on_this_bench"], !c.reference_ranked) << c.name;
    const std::string md = read_text(out / "compare.md");
    const std::string ranked = c.reference_ranked ? "pid" : "pid_2";
    const std::string unranked = c.reference_ranked ? "pid_2" : "pid";
    EXPECT_NE(md.find("| 1 | " + ranked + " | `bicopter tune tuning/pid.toml` on "),
              std::string::npos)
        << c.name;
    const std::size_t row = md.find("| — | " + unranked + " | `bicopter tune");
    ASSERT_NE(row, std::string::npos) << c.name;
    EXPECT_NE(md.find("(not ranked: another bench)", row), std::string::npos) << c.name;
  }
}

}  // namespace
