// `bicopter infer`: bad benches, targets, designs, scenario directories and options are
// `file:line:col: error: ...` (or the option's error), exit 2, nothing written; a tiny budget
// writes a bench that loads and a report with every figure.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "run_bicopter.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = BICOPTER_SOURCE_DIR;

struct Case {
  const char* name;
  std::string file;    // written to DIR/input.toml when not empty
  std::string args;    // INPUT stands for that file, DIR for the test's directory
  std::string expect;  // in the output, with the same tokens
};

// The case's name in test listings (not its bytes).
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string substitute(std::string s, const fs::path& dir) {
  for (const auto& [token, path] :
       {std::pair{std::string("INPUT"), (dir / "input.toml").string()}, {"DIR", dir.string()}}) {
    for (std::size_t at = s.find(token); at != std::string::npos; at = s.find(token, at))
      s.replace(at, token.size(), path), at += path.size();
  }
  return s;
}

std::vector<Case> cases() {
  const std::string targets = (kRoot / "data/paper_results.toml").string();
  std::string without_track_15;
  {
    std::ifstream in(targets);
    std::string line;
    bool skip = false;
    while (std::getline(in, line)) {
      if (line.rfind("[", 0) == 0) skip = line == "[experiment.track_15]";
      if (!skip) without_track_15 += line + "\n";
    }
  }
  return {
      {"bad_bench", "[bench]\nname = 'x'\ndescription = 'y'\n[plant]\ninertia_kg_m2 = 'heavy'\n",
       "--bench INPUT", "INPUT:5:"},
      {"bench_outside_tables", "[bench]\nname = 'x'\ndescription = 'y'\n[loop]\nduration_s = 3.0\n",
       "--bench INPUT", "INPUT:5:14: error: 'loop.duration_s' is not a bench key"},
      {"missing_targets", "", "--targets DIR/none.toml", "DIR/none.toml:1:1: error: cannot open"},
      {"targets_without_a_test", without_track_15, "--targets INPUT",
       "INPUT:1:1: error: the paper-results file gives no figure for track_15"},
      {"bad_design", "[design]\nname = 'x'\nwhat = 1\n", "--design INPUT", "INPUT:3:"},
      // A design with rate terms is another controller: refused at its first such key.
      {"design_with_rate_terms", "",
       "--design " + (kRoot / "models/paper_tsk.design.toml").string(),
       (kRoot / "models/paper_tsk.design.toml").string() +
           ":123:22: error: rotor1.rate_pct_per_deg_s is 2.25: infer designs the paper's e-only "
           "controller"},
      {"no_scenarios", "", "--scenarios DIR",
       "DIR/track_10.toml:1:1: error: cannot open the scenario of the paper's experiment "
       "track_10"},
      {"out_is_a_directory", "", "--out DIR", "DIR"},
      {"unknown_reading", "", "--reading sideways", "--reading: sideways not in"},
      {"budget_zero", "", "--budget 0", "--budget: Value 0 not in range"},
  };
}

class InferErrors : public ::testing::TestWithParam<Case> {};

TEST_P(InferErrors, AreReportedAtTheirPlaceAndWriteNothing) {
  const Case& c = GetParam();
  const fs::path dir = fs::temp_directory_path() / (std::string("infer_cli_") + c.name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  if (!c.file.empty()) std::ofstream(dir / "input.toml") << c.file;
  const fs::path out = dir / "bench.toml";
  std::string args = "infer --quiet --budget 2 --threads 1";
  if (c.args.find("--targets") == std::string::npos)
    args += " --targets " + (kRoot / "data/paper_results.toml").string();
  if (c.args.find("--design") == std::string::npos)
    args += " --design " + (kRoot / "models/paper_e_only.design.toml").string();
  if (c.args.find("--scenarios") == std::string::npos)
    args += " --scenarios " + (kRoot / "scenarios").string();
  if (c.args.find("--out") == std::string::npos) args += " --out " + out.string();
  const Result r = run(args + " " + substitute(c.args, dir));
  EXPECT_EQ(r.code, 2) << r.output;
  const std::string expect = substitute(c.expect, dir);
  EXPECT_NE(r.output.find(expect), std::string::npos)
      << "want: " << expect << "\ngot: " << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir / "bench_infer.md"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Table, InferErrors, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) {
                           return std::string(i.param.name);
                         });

TEST(InferCli, ATinyBudgetWritesABenchThatLoadsAndAReportWithEveryFigure) {
  const fs::path dir = fs::temp_directory_path() / "infer_cli_tiny";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "rig.toml";
  const Result r =
      run("infer --budget 3 --threads 2 --targets " + (kRoot / "data/paper_results.toml").string() +
          " --design " + (kRoot / "models/paper_e_only.design.toml").string() + " --scenarios " +
          (kRoot / "scenarios").string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("calibration figures within 10 %"), std::string::npos) << r.output;
  std::stringstream report;
  report << std::ifstream(dir / "rig_infer.md").rdbuf();
  const std::string md = report.str();
  for (const char* row : {"| track_10 | rmse_deg | calibration | 0.2049 |",
                          "| track_12 | rmse_deg | validation | 0.3269 |",
                          "| mc_step_10 | steady_state_error_deg | validation | 0.2268 ± 0.055 |",
                          "| robust_rotor1_high | max_abs_error_deg | shown | 3.81 |",
                          "| `command_mapping.authority_us` |"})
    EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
  // The bench loads where every bench does, and a run on it works.
  const Result on = run("run " + (kRoot / "scenarios/step_10.toml").string() + " --bench " +
                        out.string() + " --out " + (dir / "run").string() + " --no-plots");
  EXPECT_EQ(on.code, 0) << on.output;
  fs::remove_all(dir);
}

}  // namespace
