// Design files: the shipped paper design loads and its model is up to date; bad input is
// reported at file:line:col.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bicopter/diagnostic.hpp"
#include "design/design.hpp"
#include "sim/fuzzy_model.hpp"
#include "sim/scenario.hpp"
#include "sim/toml_file.hpp"

namespace {

// Every diagnostic, one per line, in file order.
std::string errors(const std::string& text) {
  std::string s;
  try {
    design::load_design_text(text, "d.toml");
  } catch (const bicopter::InputError& e) {
    for (const bicopter::Diagnostic& d : e.diagnostics()) s += d.format() + "\n";
  }
  return s;
}

const char* kTerms =
    "[[term]]\nname = \"N\"\nshape = \"left_shoulder\"\npoints_deg = [-1.0, 0.0]\n"
    "[[term]]\nname = \"P\"\nshape = \"right_shoulder\"\npoints_deg = [0.0, 1.0]\n";

// The shipped designs: the paper's e-only form and the project's improved TSK (the same layout
// and curves plus common rate and integral terms).
class ShippedDesign : public ::testing::TestWithParam<const char*> {};

TEST_P(ShippedDesign, HasThePapersLayoutAndItsModelIsUpToDate) {
  const std::string models = std::string(BICOPTER_SOURCE_DIR) + "/models/";
  const design::Design d = design::load_design(models + GetParam() + ".design.toml");
  ASSERT_EQ(d.header.rules.size(), 15U);
  int triangles = 0;
  for (const sim::TskRule& r : d.header.rules) triangles += r.term.shape == tsk::Shape::Triangle;
  EXPECT_EQ(triangles, 13);
  EXPECT_EQ(d.header.rules.front().name, "VLN");
  EXPECT_EQ(d.header.rules[5].name, "SN");
  EXPECT_EQ(d.header.rules.back().name, "VLP");
  const design::DesignResult r = design::run_design(d);
  for (int j = 0; j < 2; ++j) EXPECT_LE(r.least_squares_gap[j].rms_pct, r.local_gap[j].rms_pct);
  // The shipped model is the design tool's output, not hand-edited: same consequents.
  const sim::TskModel shipped = sim::load_tsk_model(models + GetParam() + ".toml");
  ASSERT_EQ(shipped.rules.size(), r.model.rules.size());
  for (std::size_t i = 0; i < shipped.rules.size(); ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(shipped.rules[i].consequent[j][k], r.model.rules[i].consequent[j][k],
                    1e-9 * (1.0 + std::abs(r.model.rules[i].consequent[j][k])))
            << "rule " << shipped.rules[i].name << " rotor " << j + 1 << " coefficient " << k
            << ": regenerate models/" << GetParam() << ".toml with bicopter design";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ShippedDesign, ::testing::Values("paper_tsk", "paper_e_only"));

// Whether every rule of the model a controller profile flies has zero rate and integral
// coefficients (the paper's consequents a_i·e + b_i), after checking the paper's 15 terms.
bool flies_e_only(const std::string& profile) {
  const sim::Scenario s =
      sim::load_scenario(std::string(BICOPTER_SOURCE_DIR) + "/scenarios/track_10.toml", {},
                         {std::string(BICOPTER_SOURCE_DIR) + "/controllers/" + profile});
  EXPECT_EQ(s.config.controller.kind, sim::ControllerKind::Tsk) << profile;
  const sim::TskModel m = sim::load_tsk_model(s.model_file);
  EXPECT_EQ(m.rules.size(), 15U) << profile;
  // The inference the controller builds from it: both rotors by weighted average.
  const bicopter::interop::Model fuzzy = sim::to_fuzzy_model(m);
  EXPECT_EQ(fuzzy.outputs.size(), 2U) << profile;
  for (const bicopter::interop::OutputVariable& o : fuzzy.outputs)
    EXPECT_EQ(o.defuzzifier, bicopter::interop::Defuzzifier::WeightedAverage) << profile;
  bool e_only = true;
  for (const sim::TskRule& r : m.rules) {
    for (int j = 0; j < 2; ++j)
      e_only = e_only && r.consequent[j][2] == 0.0 && r.consequent[j][3] == 0.0;
  }
  return e_only;
}

TEST(DesignFile, ThePaperProfileIsThePapersFormAndTheImprovedOneIsNot) {
  EXPECT_TRUE(flies_e_only("paper_tsk.toml"));
  EXPECT_FALSE(flies_e_only("improved_tsk.toml"));
}

TEST(DesignFile, ModelRoundTripsThroughTheWriter) {
  const design::Design d =
      design::load_design(std::string(BICOPTER_SOURCE_DIR) + "/models/paper_tsk.design.toml");
  const design::DesignResult r = design::run_design(d);
  std::ostringstream text;
  sim::write_tsk_model(r.model, text);
  const sim::TskModel back = sim::load_tsk_model_text(text.str(), "round-trip");
  for (double e = -12.0; e <= 12.0; e += 0.01) {
    for (int j = 0; j < 2; ++j)
      ASSERT_NEAR(design::realised(back, j, e), design::realised(r.model, j, e), 1e-8);
  }
  EXPECT_EQ(back.name, r.model.name);
  EXPECT_EQ(back.description, r.model.description);
}

TEST(DesignFile, CurveMustIncrease) {
  EXPECT_EQ(errors(std::string(kTerms) + "[rotor1]\ncurve = [[0.0, 1.0], [0.0, 2.0]]\n" +
                   "[rotor2]\ncurve = [[0.0, 1.0], [1.0, 2.0]]\n"),
            "d.toml:10:22: error: curve: error_deg must increase strictly from point to point\n");
}

TEST(DesignFile, MissingRotorAndUnknownKeys) {
  const std::string no_rotors =
      "d.toml:1:1: error: missing [rotor1] with its curve\n"
      "d.toml:1:1: error: missing [rotor2] with its curve\n";
  EXPECT_EQ(errors(std::string(kTerms) + "[rotor1]\ncurve = [[0.0, 1.0], [1.0, 2.0]]\n"),
            "d.toml:1:1: error: missing [rotor2] with its curve\n");
  EXPECT_EQ(errors("[design]\nfit = \"magic\"\n" + std::string(kTerms)),
            no_rotors +
                "d.toml:2:7: error: fit: unknown value \"magic\", expected \"least_squares\" or "
                "\"local\"\n");
  EXPECT_EQ(errors("[design]\nslope = 3\n"),
            "d.toml:1:1: error: a design needs at least two [[term]]\n" + no_rotors +
                "d.toml:2:9: error: unknown key 'slope' in [design] (expected one of: name, "
                "description, fit, grid_step_deg, rate_filter_s, integral_limit_deg_s, "
                "integral_band_deg, input_range_deg, fallback_duty_pct)\n");
  EXPECT_EQ(errors("[[term]]\nname = \"A\"\nshape = \"triangle\"\npoints_deg = [1.0, 0.0, 2.0]\n"),
            "d.toml:1:1: error: a design needs at least two [[term]]\n" + no_rotors +
                "d.toml:4:14: error: term 'A': unsorted parameters\n");
}

// Every error of a design file at once, with suggestions; and the controller's refusal of the
// designed model at the design file's key.
struct Case {
  const char* name;
  std::string text;
  std::vector<std::string> errors;  // "file:line:col: error: message"
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class DesignErrors : public ::testing::TestWithParam<Case> {};

TEST_P(DesignErrors, ReportsEveryErrorAtItsPlace) {
  std::vector<std::string> got;
  try {
    design::load_design_text(GetParam().text, "d.toml");
  } catch (const bicopter::InputError& e) {
    for (const bicopter::Diagnostic& d : e.diagnostics()) got.push_back(d.format());
  }
  EXPECT_EQ(got, GetParam().errors);
}

const std::string kRotors =
    "[rotor1]\ncurve = [[0.0, 1.0], [1.0, 2.0]]\n[rotor2]\ncurve = [[0.0, 1.0], [1.0, 2.0]]\n";

INSTANTIATE_TEST_SUITE_P(
    All, DesignErrors,
    ::testing::Values(
        Case{"header_typo",
             "[design]\ngrid_stp_deg = 0.1\n" + std::string(kTerms) + kRotors,
             {"d.toml:2:16: error: unknown key 'grid_stp_deg' in [design] (did you mean "
              "'grid_step_deg'?)"}},
        Case{"rotor_typo",
             std::string(kTerms) + kRotors + "rate_pct_per_deg = 0.1\n",
             {"d.toml:13:20: error: unknown key 'rate_pct_per_deg' in [rotor2] (did you mean "
              "'rate_pct_per_deg_s'?)"}},
        Case{
            "several_at_once",
            "[design]\nname = 1\n" + std::string(kTerms) +
                "[rotor1]\ncurve = [[0.0, 1.0], [0.0, 2.0]]\n",
            {"d.toml:1:1: error: missing [rotor2] with its curve",
             "d.toml:2:8: error: name: expected a string",
             "d.toml:12:22: error: curve: error_deg must increase strictly from point to point"}}));

TEST(DesignFile, ControllerRefusalPointsAtTheDesignKey) {
  const design::Design d = design::load_design_text(
      "[design]\ninput_range_deg = [-1.0, 1.0]\nrate_filter_s = 3\n"
      "[[term]]\nname = \"N\"\nshape = \"left_shoulder\"\npoints_deg = [-0.5, 0.5]\n"
      "[[term]]\nname = \"P\"\nshape = \"right_shoulder\"\npoints_deg = [-0.5, 0.5]\n" +
          kRotors,
      "d.toml");
  const design::DesignResult r = design::run_design(d);
  sim::Issues issues;
  EXPECT_EQ(sim::TskController::create(r.model, issues), nullptr);
  bicopter::DiagnosticList diags;
  sim::report_issues(diags, issues, d.places, d.file);
  const std::vector<bicopter::Diagnostic> all = diags.all();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].format(), "d.toml:3:17: error: model.rate_filter_s must be in [0, 1] s, got 3");
}

}  // namespace
