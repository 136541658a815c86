// controller.model = "x.fll" / "x.fis": errors in the file, and models the controller cannot
// run, are reported at file:line:col (exit code 2 in `bicopter run`).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bicopter/diagnostic.hpp"
#include "sim/scenario.hpp"

namespace fs = std::filesystem;

namespace {

struct Case {
  const char* file;
  const char* text;
  const char* error;  ///< the first diagnostic, after "<dir>/"
};

// A one-input, two-output FLL model the controller runs; the cases break it.
const char* kGoodFll =
    "Engine: e2\nInputVariable: e\n  range: -30 30\n  term: N Triangle -60 -30 30\n"
    "  term: P Triangle -30 30 60\nOutputVariable: rotor1\n  term: a Constant 40\n"
    "  term: b Constant 60\nOutputVariable: rotor2\n  term: a Constant 60\n  term: b Constant 40\n"
    "RuleBlock: r\n  rule: if e is N then rotor1 is a and rotor2 is a\n"
    "  rule: if e is P then rotor1 is b and rotor2 is b\n";

const Case kCases[] = {
    {"bad.fis", "[System]\nName=x\n", "bad.fis:2:6: error: expected a quoted string like 'name'"},
    {"bad.fll", "Engine: x\nInputVariable: e\n  range: 1\n",
     "bad.fll:3:10: error: range needs 2 numbers (min max), found 1"},
    {"one_output.fll",
     "Engine: x\nInputVariable: e\n  range: -1 1\n  term: Z Triangle -1 0 1\n"
     "OutputVariable: u\n  term: c Constant 1\nRuleBlock: r\n  rule: if e is Z then u is c\n",
     "one_output.fll:1:1: error: model needs 2 outputs (rotor 1, rotor 2 duty-%); it has 1"},
};

std::string first_error(const fs::path& model) {
  try {
    const sim::Scenario s = sim::load_scenario_text(
        "[controller]\nkind = \"tsk\"\nmodel = \"" + model.string() + "\"\n", "s.toml");
    sim::make_controller(s);
  } catch (const bicopter::InputError& e) {
    return e.diagnostics().front().format();
  }
  return "no error";
}

TEST(FuzzyModelFiles, ErrorsPointIntoTheModelFile) {
  const fs::path dir = fs::temp_directory_path() / "bicopter_fuzzy_model_errors";
  fs::create_directories(dir);
  for (const Case& c : kCases) {
    std::ofstream(dir / c.file) << c.text;
    EXPECT_EQ(first_error(dir / c.file), (dir / c.error).string()) << c.file;
  }
  std::ofstream(dir / "good.fll") << kGoodFll;
  EXPECT_EQ(first_error(dir / "good.fll"), "no error");
  fs::remove_all(dir);
}

}  // namespace
