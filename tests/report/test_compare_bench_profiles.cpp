// `bicopter compare --bench FILE` flies each profile controllers/<name>.toml with its tuning for
// that bench, controllers/<bench>/<name>.toml, when one ships, each TSK profile over the model
// `reproduce` flies there, and ranks by tuning cost only the profiles tuned on the bench with the
// cost most of them share; the others are listed, unranked, with the reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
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
const char* const kTrack10 = "track_10";
// The baselines tuned on paper_rig with their specs' shared cost.
const char* const kBaselines[] = {"lqr",        "mamdani",  "pdc_tsk", "pid", "state_feedback",
                                  "tsk2_tuned", "tsk_tuned"};

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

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

class CompareBench : public TestDir {};

TEST_F(CompareBench, FliesEachProfilesTuningForTheBenchAndRanksThoseWithTheSharedCost) {
  const fs::path out = dir_ / "cmp";
  const Result r = run("compare --quiet --no-plots --out " + out.string() + " --root " + kSource +
                       " --bench " + kPaperRig + " --experiments track_10");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = read_json(out / "compare.json");
  EXPECT_EQ(j["bench"]["name"], "paper_rig");
  EXPECT_EQ(j["reference"], "improved_tsk");
  // Every top-level profile, each flying its paper_rig tuning where one ships.
  std::vector<std::string> want_labels;
  for (const auto& e : fs::directory_iterator(kSource + "/controllers")) {
    if (e.path().extension() == ".toml") want_labels.push_back(e.path().stem().string());
  }
  std::sort(want_labels.begin(), want_labels.end());
  std::vector<std::string> labels;
  std::vector<std::pair<double, std::string>> ranked;
  for (const nlohmann::json& c : j["controllers"]) {
    const std::string label = c["label"];
    labels.push_back(label);
    const fs::path tuned = kSource + "/controllers/paper_rig/" + label + ".toml";
    const fs::path flown =
        fs::exists(tuned) ? tuned : fs::path(kSource + "/controllers/" + label + ".toml");
    EXPECT_TRUE(fs::equivalent(c["profile"].get<std::string>(), flown)) << label;
    EXPECT_EQ(c["tuned_on_this_bench"].get<bool>(), fs::exists(tuned)) << label;
    if (!c["tuning_rank"].is_null()) ranked.emplace_back(c["tuned_cost"].get<double>(), label);
  }
  EXPECT_EQ(labels, want_labels);
  for (const char* b : kBaselines) {
    EXPECT_TRUE(std::any_of(ranked.begin(), ranked.end(), [&](const auto& x) {
      return x.second == b;
    })) << b;
  }
  // Ranks 1..n by the cost the tunings reached, in the table as in compare.json.
  std::sort(ranked.begin(), ranked.end());
  const std::string md = read_text(out / "compare.md");
  for (std::size_t i = 0; i < ranked.size(); ++i) {
    EXPECT_EQ(controller(j, ranked[i].second)["tuning_rank"], i + 1) << ranked[i].second;
    const std::string row =
        "| " + std::to_string(i + 1) + " | " + ranked[i].second + " | `bicopter tune tuning/";
    EXPECT_NE(md.find(row), std::string::npos) << row;
  }
  // The improved TSK was tuned on paper_rig with a cost of its own: listed, not ranked.
  const nlohmann::json& improved = controller(j, "improved_tsk");
  EXPECT_TRUE(improved["tuning_rank"].is_null());
  const std::string why =
      "another cost: its signal, scenarios or weights and constraints differ from the ranked "
      "profiles'";
  EXPECT_EQ(improved["not_ranked"], why);
  EXPECT_NE(md.find("| — | improved_tsk | `bicopter tune tuning/improved_tsk.toml` on "
                    "benches/paper_rig.toml"),
            std::string::npos);
  EXPECT_NE(md.find("(not ranked: " + why + ")"), std::string::npos);
  // A hand-designed profile has no tuning to rank and no reason to give.
  EXPECT_TRUE(controller(j, "paper_tsk")["tuning_rank"].is_null());
  EXPECT_TRUE(controller(j, "paper_tsk")["not_ranked"].is_null());

  // What the comparison shows is what the profile flies on the bench.
  const fs::path single = dir_ / "run";
  ASSERT_EQ(run("run --quiet --no-plots --out " + single.string() + " --bench " + kPaperRig +
                " --controller " + kSource + "/controllers/paper_rig/pid.toml " + kSource +
                "/scenarios/track_10.toml")
                .code,
            0);
  const nlohmann::json m = read_json(single / "metrics.json");
  EXPECT_EQ(controller(j, "pid")["experiments"]["track_10"]["rmse_deg"], m["rmse_deg"]);
}

// A profile given on the command line flies as a default one does: with its tuning for the
// bench where one ships, as itself on the reference bench.
TEST_F(CompareBench, AGivenProfileFliesItsTuningForTheBench) {
  const struct {
    const char* name;
    std::string bench_option;
    std::string flown;
  } cases[] = {
      {"paper_rig", " --bench " + kPaperRig, kSource + "/controllers/paper_rig/pid.toml"},
      {"reference_file", " --bench " + kSource + "/benches/reference.toml",
       kSource + "/controllers/pid.toml"},
      {"reference", "", kSource + "/controllers/pid.toml"},
  };
  for (const auto& c : cases) {
    const fs::path out = dir_ / c.name;
    const Result r = run("compare --quiet --no-plots --out " + out.string() + " --root " + kSource +
                         c.bench_option + " --controller " + kSource +
                         "/controllers/pid.toml --experiments track_10");
    ASSERT_EQ(r.code, 0) << c.name << "\n" << r.output;
    const nlohmann::json j = read_json(out / "compare.json");
    ASSERT_EQ(j["controllers"].size(), 1u) << c.name;
    EXPECT_TRUE(fs::equivalent(j["controllers"][0]["profile"].get<std::string>(), c.flown))
        << c.name;
    EXPECT_EQ(j["controllers"][0]["tuning_rank"], 1) << c.name;
  }
}

TEST_F(CompareBench, AProfileTunedOnAnotherBenchIsNotRanked) {
  // A copy, so that no paper_rig tuning flies in its place.
  const fs::path reference_pid = dir_ / "pid.toml";
  fs::copy_file(kSource + "/controllers/pid.toml", reference_pid);
  const std::string rig_pid = kSource + "/controllers/paper_rig/pid.toml";
  const struct {
    const char* name;
    std::string bench_option;
    bool reference_ranked;
  } cases[] = {{"paper_rig", " --bench " + kPaperRig, false}, {"reference", "", true}};
  for (const auto& c : cases) {
    const fs::path out = dir_ / c.name;
    const Result r = run("compare --quiet --no-plots --out " + out.string() + " --root " + kSource +
                         c.bench_option + " --controller " + reference_pid.string() +
                         " --controller " + rig_pid + " --experiments track_10");
    ASSERT_EQ(r.code, 0) << r.output;
    const nlohmann::json j = read_json(out / "compare.json");
    ASSERT_EQ(j["controllers"].size(), 2u);
    EXPECT_EQ(j["controllers"][0]["label"], "pid");
    EXPECT_EQ(j["controllers"][1]["label"], "pid_2");
    EXPECT_EQ(j["controllers"][0]["tuned_on_this_bench"], c.reference_ranked) << c.name;
    EXPECT_EQ(j["controllers"][1]["tuned_on_this_bench"], !c.reference_ranked) << c.name;
    EXPECT_EQ(j["controllers"][c.reference_ranked ? 1 : 0]["not_ranked"], "another bench");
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

// A bench's tuning that exists but does not load, or a tuned profile whose spec does not, is an
// error at its place (exit 2, nothing written), never skipped.
TEST_F(CompareBench, ATuningOrSpecThatDoesNotLoadIsAnError) {
  const fs::path profiles = dir_ / "profiles";
  fs::create_directories(profiles / "paper_rig");
  fs::copy_file(kSource + "/controllers/pid.toml", profiles / "pid.toml");
  std::ofstream(profiles / "paper_rig" / "pid.toml") << "[controller]\nkind = \n";
  const fs::path spec = dir_ / "broken_spec.toml";
  std::ofstream(spec) << "# a spec\n[tune\n";
  const fs::path respec = dir_ / "respec" / "lqr.toml";
  fs::create_directories(respec.parent_path());
  std::ofstream(respec) << std::regex_replace(
      read_text(kSource + "/controllers/paper_rig/lqr.toml"),
      std::regex("# spec: +tuning/lqr.toml"), "# spec:      " + spec.string());
  const struct {
    const char* name;
    std::string args;
    std::string place;  ///< "file:line:" of the error
  } cases[] = {
      {"compare_tuning",
       "compare --bench " + kPaperRig + " --controller " + (profiles / "pid.toml").string(),
       (profiles / "paper_rig" / "pid.toml").string() + ":2:"},
      {"reproduce_tuning",
       "reproduce --bench " + kPaperRig + " --controller " + (profiles / "pid.toml").string(),
       (profiles / "paper_rig" / "pid.toml").string() + ":2:"},
      {"compare_spec", "compare --bench " + kPaperRig + " --controller " + respec.string(),
       spec.string() + ":2:"},
  };
  for (const auto& c : cases) {
    const fs::path out = dir_ / c.name;
    const Result r = run(c.args + " --quiet --no-plots --root " + kSource +
                         " --experiments track_10 --out " + out.string());
    EXPECT_EQ(r.code, 2) << c.name << "\n" << r.output;
    EXPECT_NE(r.output.find(c.place), std::string::npos) << c.name << "\n" << r.output;
    EXPECT_NE(r.output.find("error:"), std::string::npos) << c.name << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
}

// A TSK profile flies the model `reproduce` flies on the bench (report/bench_model.hpp): the
// model designed for the bench, unless the profile was tuned on the bench over its model as
// written, which it keeps flying.
TEST_F(CompareBench, ATskProfileFliesOnTheBenchWhatReproduceFliesThere) {
  const fs::path cmp = dir_ / "cmp";
  const std::string profiles = " --controller " + kSource + "/controllers/improved_tsk.toml" +
                               " --controller " + kSource + "/controllers/paper_tsk.toml" +
                               " --controller " + kSource + "/controllers/tsk_tuned.toml";
  const Result c = run("compare --quiet --no-plots --root " + kSource + " --bench " + kPaperRig +
                       profiles + " --experiments " + kTrack10 + " --out " + cmp.string());
  ASSERT_EQ(c.code, 0) << c.output;
  const fs::path rep = dir_ / "rep";
  const Result r = run("reproduce --quiet --no-plots --root " + kSource + " --bench " + kPaperRig +
                       profiles + " --experiments " + kTrack10 + " --out " + rep.string());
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
    const nlohmann::json& ours = flown["experiments"][kTrack10];
    const nlohmann::json& theirs = again["experiments"][kTrack10]["metrics"];
    for (const char* key : {"rmse_deg", "overshoot_pct", "max_abs_error_deg", "iae_deg_s"}) {
      ASSERT_TRUE(ours[key].is_number()) << key;
      EXPECT_EQ(ours[key].get<double>(), theirs[key].get<double>()) << key;
    }
    // The run's manifest names the model it flew, written into the output.
    const nlohmann::json manifest =
        read_json(cmp / "compare" / k.label / kTrack10 / "manifest.json");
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
