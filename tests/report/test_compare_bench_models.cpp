// `bicopter compare --bench FILE` flies each TSK profile over the model `reproduce` flies on that
// bench (report/bench_model.hpp): the model designed for the bench, unless the profile was tuned
// on the bench over its model as written, which it keeps flying.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_bicopter.hpp"
#include "test_dir.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = BICOPTER_SOURCE_DIR;
const std::string kPaperRig = kSource + "/benches/paper_rig.toml";
const char* const kExperiment = "track_10";

nlohmann::json read_json(const fs::path& file) {
  nlohmann::json j;
  std::ifstream(file) >> j;
  return j;
}

const nlohmann::json& controller(const nlohmann::json& compare, const std::string& label) {
  for (const nlohmann::json& c : compare["controllers"]) {
    if (c["label"] == label) return c;
  }
  static const nlohmann::json none;
  ADD_FAILURE() << "no controller " << label;
  return none;
}

class CompareBenchModels : public TestDir {};

TEST_F(CompareBenchModels, ATskProfileFliesOnTheBenchWhatReproduceFliesThere) {
  const fs::path cmp = dir_ / "cmp";
  const std::string profiles = " --controller " + kSource + "/controllers/improved_tsk.toml" +
                               " --controller " + kSource + "/controllers/paper_tsk.toml" +
                               " --controller " + kSource + "/controllers/tsk_tuned.toml";
  const Result c = run("compare --quiet --no-plots --root " + kSource + " --bench " + kPaperRig +
                       profiles + " --experiments " + kExperiment + " --out " + cmp.string());
  ASSERT_EQ(c.code, 0) << c.output;
  const fs::path rep = dir_ / "rep";
  const Result r = run("reproduce --quiet --no-plots --root " + kSource + " --bench " + kPaperRig +
                       profiles + " --experiments " + kExperiment + " --out " + rep.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json compared = read_json(cmp / "compare.json");
  const nlohmann::json reproduced = read_json(rep / "summary.json");
  ASSERT_EQ(reproduced["benches"].size(), 1u);
  const nlohmann::json& runs = reproduced["benches"][0]["runs"];
  ASSERT_EQ(runs.size(), 3u);

  // rows: the profile, whether it flies the model designed for paper_rig
  const struct {
    const char* label;
    bool designed;
  } cases[] = {
      {"improved_tsk", true},  // its paper_rig tuning was made on the bench's design
      {"paper_tsk", true},     // not tuned: designed for the bench, as the paper did
      {"tsk_tuned", false},    // its paper_rig tuning was made on models/paper_tsk.toml as written
  };
  for (std::size_t i = 0; i < std::size(cases); ++i) {
    const auto& k = cases[i];
    SCOPED_TRACE(k.label);
    const nlohmann::json& flown = controller(compared, k.label);
    const nlohmann::json& again = runs[i];
    ASSERT_EQ(again["controller"], k.label);
    EXPECT_EQ(flown["model"]["designed_for_bench"], k.designed);
    EXPECT_EQ(flown["model"]["designed_for_bench"], again["model"]["designed_for_bench"]);
    EXPECT_EQ(flown["model"]["file"], again["model"]["file"]);
    EXPECT_TRUE(
        fs::equivalent(flown["profile"].get<std::string>(), again["profile"].get<std::string>()));
    // The same figures, to the last bit.
    const nlohmann::json& ours = flown["experiments"][kExperiment];
    const nlohmann::json& theirs = again["experiments"][kExperiment]["metrics"];
    for (const char* key : {"rmse_deg", "overshoot_pct", "max_abs_error_deg", "iae_deg_s"}) {
      ASSERT_TRUE(ours[key].is_number()) << key;
      EXPECT_EQ(ours[key].get<double>(), theirs[key].get<double>()) << key;
    }
    // The run's manifest names the model it flew, written into the output.
    const nlohmann::json manifest =
        read_json(cmp / "compare" / k.label / kExperiment / "manifest.json");
    if (k.designed) {
      EXPECT_EQ(manifest["model_design"], flown["model"]);
      EXPECT_EQ(manifest["model_file"], (cmp / flown["model"]["file"].get<std::string>()).string());
      EXPECT_TRUE(fs::is_regular_file(manifest["model_file"].get<std::string>()));
    } else {
      EXPECT_FALSE(manifest.contains("model_design"));
      EXPECT_TRUE(fs::equivalent(manifest["model_file"].get<std::string>(),
                                 kSource + "/models/paper_tsk.toml"));
    }
  }
}

}  // namespace
