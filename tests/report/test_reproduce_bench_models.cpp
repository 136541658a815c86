// `bicopter reproduce` flies, on each bench, the TSK models designed for that bench from their
// design files (the design path `infer` uses), writes them to models/<bench>_<controller>.toml
// and records them in summary.json and every run's manifest; the written model is reusable and
// is what flew.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_bicopter.hpp"
#include "test_dir.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = BICOPTER_SOURCE_DIR;

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A model file without its leading comment (what generated it): its text with every number
// replaced by "#", and the numbers.
struct Body {
  std::string text;
  std::vector<double> numbers;
};

Body body(const std::string& model) {
  static const std::regex number(R"([-+]?[0-9]+\.?[0-9]*(e[-+]?[0-9]+)?)");
  Body b;
  const std::string rest = model.substr(model.find("\n\n") + 2);
  b.text = std::regex_replace(rest, number, "#");
  for (auto it = std::sregex_iterator(rest.begin(), rest.end(), number);
       it != std::sregex_iterator(); ++it)
    b.numbers.push_back(std::stod(it->str()));
  return b;
}

// Same model: same text, numbers equal to 1e-9 (a design reproduces the shipped one to
// rounding).
bool same_model(const Body& a, const Body& b) {
  if (a.text != b.text || a.numbers.size() != b.numbers.size()) return false;
  for (std::size_t i = 0; i < a.numbers.size(); ++i)
    if (std::fabs(a.numbers[i] - b.numbers[i]) > 1e-9) return false;
  return true;
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// benches/reference.toml with rotor 2 5 % stronger than rotor 1 instead of 5 % weaker.
std::string write_mismatched_bench(const fs::path& dir) {
  std::string text = read(kSource + "/benches/reference.toml");
  replace(text, "thrust_coeff_n_s2 = 1.4534999999999999e-05", "thrust_coeff_n_s2 = 1.6065e-05");
  replace(text, "max_thrust_n = 7.6 ", "max_thrust_n = 8.4 ");
  replace(text, "name = \"reference\"", "name = \"mismatched\"");
  const std::string file = (dir / "mismatched.toml").string();
  std::ofstream(file) << text;
  return file;
}

class ReproduceBenchModels : public TestDir {};

TEST_F(ReproduceBenchModels, EachBenchFliesTheModelsDesignedForIt) {
  const fs::path out = dir_ / "out";
  const std::string mismatched = write_mismatched_bench(dir_);
  const Result r =
      run("reproduce --quiet --no-plots --experiments track_10 --root " + kSource + " --out " +
          out.string() + " --bench " + kSource + "/benches/reference.toml --bench " + mismatched);
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json s;
  std::ifstream(out / "summary.json") >> s;
  ASSERT_EQ(s["benches"].size(), 2u);
  const std::string report = read(out / "report.md");
  // rows: controller, its design file, the model the repository ships for the reference bench
  const struct {
    const char* controller;
    const char* design;
    const char* shipped;
  } controllers[] = {{"paper_tsk", "paper_e_only.design.toml", "paper_e_only.toml"},
                     {"improved_tsk", "paper_tsk.design.toml", "paper_tsk.toml"}};
  for (const nlohmann::json& bench : s["benches"]) {
    const std::string label = bench["label"];
    const double ratio = label == "reference" ? 0.95 : 1.05;
    ASSERT_EQ(bench["runs"].size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      SCOPED_TRACE(label + " " + controllers[i].controller);
      const nlohmann::json& run_json = bench["runs"][i];
      const nlohmann::json& model = run_json["model"];
      const std::string file = label + "_" + controllers[i].controller + ".toml";
      EXPECT_EQ(model["designed_for_bench"], true);
      EXPECT_EQ(model["file"], "models/" + file);
      EXPECT_EQ(model["bench"], label);
      EXPECT_EQ(fs::path(model["design_file"].get<std::string>()).filename(),
                controllers[i].design);
      EXPECT_NEAR(model["thrust_ratio"].get<double>(), ratio, 1e-9);
      // The manifest names the written model and how it was made.
      nlohmann::json manifest;
      std::ifstream(out / run_json["dir"].get<std::string>() / "track_10" / "manifest.json") >>
          manifest;
      EXPECT_EQ(manifest["model_file"], (out / "models" / file).string());
      EXPECT_EQ(manifest["model_design"], model);
      // On the reference bench the design is the shipped model; on the other, rotor 2 differs.
      const std::string written = read(out / "models" / file);
      const std::string shipped = read(kSource + "/models/" + controllers[i].shipped);
      EXPECT_NE(written.find("for the " + label + " bench"), std::string::npos) << written;
      EXPECT_NE(report.find("On the " + label + " bench, **" + controllers[i].controller +
                            "** flies [models/" + file + "]"),
                std::string::npos);
      EXPECT_EQ(same_model(body(written), body(shipped)), label == "reference") << written;
      // The written model is reusable, and it is what flew: `bicopter run` with it under the
      // controller's profile (its other keys, such as the reference feedforward) gives the
      // reproduction's figures exactly.
      const fs::path again = dir_ / ("run_" + file);
      const Result rerun =
          run("run " + kSource + "/scenarios/track_10.toml --quiet --no-plots --bench " +
              (label == "reference" ? kSource + "/benches/reference.toml" : mismatched) +
              " --controller " + kSource + "/controllers/" + controllers[i].controller + ".toml" +
              " --set 'controller.model=\"" + (out / "models" / file).string() + "\"' --out " +
              again.string());
      ASSERT_EQ(rerun.code, 0) << rerun.output;
      nlohmann::json metrics;
      std::ifstream(again / "metrics.json") >> metrics;
      EXPECT_EQ(metrics["estimate"]["rmse_deg"],
                run_json["experiments"]["track_10"]["metrics"]["estimate"]["rmse_deg"]);
      EXPECT_EQ(metrics["rmse_deg"], run_json["experiments"]["track_10"]["metrics"]["rmse_deg"]);
    }
  }
}

}  // namespace
