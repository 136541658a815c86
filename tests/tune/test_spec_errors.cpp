// Bad tuning specs: every mistake reported at its file:line:col, all at once.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tune/spec.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kData = std::string(TUNE_DATA_DIR);

// A valid spec with `replace` substituted for `line` (1-based) of the template.
std::string spec_text(int line = 0, const std::string& replace = "") {
  const std::string lines[] = {
      "[tune]",                                    // 1
      "start = \"" + kData + "/start_pid.toml\"",  // 2
      "algorithm = \"LN_SBPLX\"",                  // 3
      "[[parameter]]",                             // 4
      "key = \"controller.pid.kp_us_per_deg\"",    // 5
      "lower = 0.5",                               // 6
      "upper = 20.0",                              // 7
      "[[scenario]]",                              // 8
      "path = \"" + kData + "/short_step.toml\"",  // 9
      "[[cost]]",                                  // 10
      "metric = \"iae_deg_s\"",                    // 11
      "[[constraint]]",                            // 12
      "metric = \"stop_contact_s\"",               // 13
      "max = 0.0",                                 // 14
  };
  std::string s;
  int i = 1;
  for (const std::string& l : lines) s += (i++ == line ? replace : l) + "\n";
  return s;
}

class SpecErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tune_spec_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The diagnostics of loading `text`, formatted "file:line:col: error: ...", one per line.
  std::string errors(const std::string& text) {
    const std::string path = (dir_ / "spec.toml").string();
    std::ofstream(path) << text;
    try {
      (void)tune::load_spec(path);
    } catch (const bicopter::InputError& e) {
      std::string s;
      for (const bicopter::Diagnostic& d : e.diagnostics()) s += d.format() + "\n";
      return s;
    }
    return "";
  }
  std::string at(int line, int col) const {
    return (dir_ / "spec.toml").string() + ":" + std::to_string(line) + ":" + std::to_string(col) +
           ": error: ";
  }
  fs::path dir_;
};

TEST_F(SpecErrors, TheTemplateIsValid) { EXPECT_EQ(errors(spec_text()), ""); }

TEST_F(SpecErrors, UnknownScenarioKey) {
  const std::string e = errors(spec_text(5, "key = \"controller.pid.kp\""));
  EXPECT_NE(e.find(at(5, 7) + "unknown scenario key 'controller.pid.kp'"), std::string::npos) << e;
}

TEST_F(SpecErrors, UnknownSpecKey) {
  const std::string e = errors(spec_text(3, "algorithm_name = \"LN_SBPLX\""));
  EXPECT_NE(e.find(at(3, 18) + "unknown key 'algorithm_name' in [tune]"), std::string::npos) << e;
}

TEST_F(SpecErrors, NonControllerAndNonRealKeys) {
  EXPECT_NE(errors(spec_text(5, "key = \"plant.inertia_kg_m2\"")).find("not a controller key"),
            std::string::npos);
  EXPECT_NE(errors(spec_text(5, "key = \"controller.kind\"")).find("cannot be tuned"),
            std::string::npos);
}

TEST_F(SpecErrors, LowerNotBelowUpper) {
  const std::string e = errors(spec_text(7, "upper = 0.5"));
  EXPECT_NE(e.find(at(7, 9) + "upper (0.500000) must be greater than lower (0.500000)"),
            std::string::npos)
      << e;
}

TEST_F(SpecErrors, LogScaleNeedsPositiveBounds) {
  const std::string e = errors(spec_text(6, "lower = 0.0\nlog = true"));
  EXPECT_NE(e.find(at(7, 7) + "a log-scale parameter needs lower > 0"), std::string::npos) << e;
}

TEST_F(SpecErrors, StartOutsideTheBounds) {
  const std::string e = errors(spec_text(6, "lower = 2.0"));  // the start profile has kp 1.5
  EXPECT_NE(e.find(at(4, 1) + "controller.pid.kp_us_per_deg: the start profile's value 1.500000 "
                              "is outside [2.000000, 20.000000]"),
            std::string::npos)
      << e;
}

TEST_F(SpecErrors, BoundTheSimulatorRejects) {
  const std::string e = errors(spec_text(7, "upper = 20000.0"));
  EXPECT_NE(e.find(at(4, 1) + "controller.pid.kp_us_per_deg: the simulator rejects the bound"),
            std::string::npos)
      << e;
}

TEST_F(SpecErrors, MissingScenario) {
  const std::string e = errors(spec_text(9, "path = \"no_such_scenario.toml\""));
  EXPECT_NE(e.find(at(9, 8) + "cannot open scenario file"), std::string::npos) << e;
}

TEST_F(SpecErrors, BadAlgorithmName) {
  const std::string e = errors(spec_text(3, "algorithm = \"LN_FASTEST\""));
  EXPECT_NE(e.find(at(3, 13) + "unknown algorithm 'LN_FASTEST' (local algorithms: LN_BOBYQA"),
            std::string::npos)
      << e;
  // A gradient-based NLopt algorithm is not accepted either: the cost has no gradient.
  EXPECT_NE(errors(spec_text(3, "algorithm = \"LD_LBFGS\"")).find("unknown algorithm 'LD_LBFGS'"),
            std::string::npos);
}

TEST_F(SpecErrors, UnknownMetricAndScenarioName) {
  std::string e = errors(spec_text(11, "metric = \"iae\""));
  EXPECT_NE(e.find(at(11, 10) + "unknown metric 'iae'"), std::string::npos) << e;
  e = errors(spec_text(14, "max = 0.0\nscenarios = [\"nowhere\"]"));
  EXPECT_NE(e.find(at(15, 14) + "no [[scenario]] is named 'nowhere'"), std::string::npos) << e;
}

TEST_F(SpecErrors, ConstraintNeedsOneBound) {
  const std::string e = errors(spec_text(14, "penalty = 5.0"));
  EXPECT_NE(e.find(at(12, 1) + "[[constraint]] needs exactly one of max or min"), std::string::npos)
      << e;
}

TEST_F(SpecErrors, AllMistakesAtOnce) {
  std::string text = spec_text(3, "algorithm = \"LN_FASTEST\"");
  text.replace(text.find("upper = 20.0"), 12, "upper = 0.1");
  const std::string e = errors(text);
  EXPECT_NE(e.find(at(3, 13)), std::string::npos) << e;
  EXPECT_NE(e.find(at(7, 9)), std::string::npos) << e;
}

TEST_F(SpecErrors, MalformedToml) {
  const std::string e = errors("[tune\n");
  EXPECT_NE(e.find(at(1, 6) + "malformed TOML"), std::string::npos) << e;
}

// Exact diagnostics, all of them: a template line replaced, each expected error as
// {line, column, message} in the spec file.
struct Expected {
  int line;
  int column;
  std::string message;
};
struct Case {
  const char* name;
  int line;
  std::string replace;
  std::vector<Expected> errors;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class SpecCases : public SpecErrors, public ::testing::WithParamInterface<Case> {};

TEST_P(SpecCases, ReportsEveryErrorAtItsPlace) {
  const Case& c = GetParam();
  std::string want;
  for (const Expected& e : c.errors) want += at(e.line, e.column) + e.message + "\n";
  EXPECT_EQ(errors(spec_text(c.line, c.replace)), want);
}

INSTANTIATE_TEST_SUITE_P(
    All, SpecCases,
    ::testing::Values(Case{"tune_key_typo",
                           3,
                           "algoritm = \"LN_SBPLX\"",
                           {{3, 12,
                             "unknown key 'algoritm' in [tune] (did you mean 'algorithm'?)"}}},
                      Case{"parameter_key_typo",
                           6,
                           "lowr = 0.5",
                           {{4, 1, "[[parameter]] needs lower and upper bounds"},
                            {6, 8, "unknown key 'lowr' in [[parameter]] (did you mean 'lower'?)"}}},
                      Case{"design_for_bench_without_a_design",
                           3,
                           "algorithm = \"LN_SBPLX\"\ndesign_for_bench = true",
                           {{4, 20,
                             "design_for_bench needs a start profile whose one-input TSK model "
                             "<name>.toml has its design file <name>.design.toml beside it"}}},
                      Case{"wrong_types_at_once",
                           3,
                           "algorithm = 3\nmax_evals = \"many\"\nxtol_rel = true",
                           {{3, 13, "tune.algorithm: expected a string"},
                            {4, 13, "tune.max_evals: expected an integer"},
                            {5, 12, "tune.xtol_rel: expected a number"}}}));

}  // namespace
