// `bicopter reproduce` flies a profile on a bench with the profile's tuning for that bench when
// one ships (controllers/<bench>/<name>.toml, written by `bicopter tune --bench`), records it in
// summary.json, every run's manifest and the report (tune.Profiles/ShippedProfile checks that
// the shipped tuning still costs what its header records).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_bicopter.hpp"
#include "test_dir.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = BICOPTER_SOURCE_DIR;
const std::string kTuned = kSource + "/controllers/paper_rig/improved_tsk.toml";
const char* const kTunedKeys[] = {"inner_slope_scale", "quick_slope_scale", "outer_slope_scale",
                                  "rate_scale",        "integral_scale",    "rate_filter_s"};

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The number after `key = ` at the start of a line of `text` (NaN when there is none).
double value_of(const std::string& text, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("\n" + key + " = ([-+0-9.eE]+)"))) return std::nan("");
  return std::stod(m[1].str());
}

// What the header line `# label   text` says.
std::string header(const std::string& text, const std::string& label) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("# " + label + ": +([^\n]*)"))) return "";
  return m[1].str();
}

nlohmann::json read_json(const fs::path& file) {
  nlohmann::json j;
  std::ifstream(file) >> j;
  return j;
}

class ReproduceBenchTuning : public TestDir {};

TEST_F(ReproduceBenchTuning, TheImprovedTskFliesTheTuningOfEachBenchThatHasOne) {
  const fs::path out = dir_ / "out";
  const Result r = run("reproduce --quiet --no-plots --experiments track_10 --root " + kSource +
                       " --out " + out.string() + " --bench " + kSource +
                       "/benches/reference.toml --bench " + kSource + "/benches/paper_rig.toml");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json s = read_json(out / "summary.json");
  const std::string tuned_text = read(kTuned);
  const std::string report = read(out / "report.md");
  ASSERT_EQ(s["benches"].size(), 2u);
  for (const nlohmann::json& bench : s["benches"]) {
    const std::string label = bench["label"];
    for (const nlohmann::json& run_json : bench["runs"]) {
      const std::string controller = run_json["controller"];
      SCOPED_TRACE(label + " " + controller);
      const nlohmann::json manifest =
          read_json(out / run_json["dir"].get<std::string>() / "track_10" / "manifest.json");
      const nlohmann::json& flown = manifest["config"]["controller"]["tsk"];
      const bool tuned = label == "paper_rig" && controller == "improved_tsk";
      if (!tuned) {
        // No tuning ships for it: the profile as given, every key leaving the model as it is.
        EXPECT_TRUE(run_json["tuning"].is_null());
        EXPECT_EQ(fs::path(run_json["profile"].get<std::string>()).filename(),
                  controller + ".toml");
        EXPECT_EQ(flown["rate_scale"], 1.0);
        EXPECT_EQ(flown["integral_scale"], 1.0);
        continue;
      }
      const nlohmann::json& tuning = run_json["tuning"];
      ASSERT_TRUE(tuning.is_object());
      EXPECT_TRUE(fs::equivalent(tuning["profile"].get<std::string>(), kTuned));
      EXPECT_TRUE(fs::equivalent(run_json["profile"].get<std::string>(), kTuned));
      EXPECT_TRUE(fs::equivalent(manifest["controller_profiles"][0].get<std::string>(), kTuned));
      EXPECT_EQ(tuning["command"], header(tuned_text, "command"));
      EXPECT_EQ(tuning["command"],
                "bicopter tune tuning/improved_tsk.toml --bench benches/paper_rig.toml --out "
                "controllers/paper_rig/improved_tsk.toml");
      for (const char* key : kTunedKeys) {
        const double want = value_of(tuned_text, key);
        ASSERT_FALSE(std::isnan(want)) << key;
        EXPECT_NE(want, key == std::string("rate_filter_s") ? 0.0 : 1.0) << key;
        EXPECT_EQ(tuning["keys"][key], want) << key;
        EXPECT_EQ(flown[key], want) << key;
      }
      EXPECT_NE(report.find("On the paper_rig bench, **improved_tsk** flies its tuning for that "
                            "bench"),
                std::string::npos);
      // What flew is the tuned profile over the model designed for the bench: `bicopter run`
      // with both gives the reproduction's figures exactly.
      const fs::path again = dir_ / "again";
      const Result rerun =
          run("run " + kSource + "/scenarios/track_10.toml --quiet --no-plots --bench " + kSource +
              "/benches/paper_rig.toml --controller " + kTuned + " --set 'controller.model=\"" +
              (out / run_json["model"]["file"].get<std::string>()).string() + "\"' --out " +
              again.string());
      ASSERT_EQ(rerun.code, 0) << rerun.output;
      const nlohmann::json metrics = read_json(again / "metrics.json");
      const nlohmann::json& ours = run_json["experiments"]["track_10"]["metrics"];
      EXPECT_EQ(metrics["estimate"]["rmse_deg"], ours["estimate"]["rmse_deg"]);
      EXPECT_EQ(metrics["max_abs_error_deg"], ours["max_abs_error_deg"]);
    }
  }
}

}  // namespace
