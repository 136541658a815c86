// Design files: the shipped paper design loads and its model is up to date; bad input is
// reported at file:line:col.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bicopter/diagnostic.hpp"
#include "design/design.hpp"
#include "sim/scenario.hpp"

namespace {

std::string first_error(const std::string& text) {
  try {
    design::load_design_text(text, "d.toml");
  } catch (const bicopter::InputError& e) {
    return e.diagnostics().front().format();
  }
  return "";
}

const char* kTerms =
    "[[term]]\nname = \"N\"\nshape = \"left_shoulder\"\npoints_deg = [-1.0, 0.0]\n"
    "[[term]]\nname = \"P\"\nshape = \"right_shoulder\"\npoints_deg = [0.0, 1.0]\n";

TEST(DesignFile, ShippedPaperDesign) {
  const design::Design d =
      design::load_design(std::string(BICOPTER_SOURCE_DIR) + "/models/paper_tsk.design.toml");
  ASSERT_EQ(d.header.rules.size(), 15U);
  int triangles = 0;
  for (const sim::TskRule& r : d.header.rules) triangles += r.term.shape == tsk::Shape::Triangle;
  EXPECT_EQ(triangles, 13);
  EXPECT_EQ(d.header.rules.front().name, "VLN");
  EXPECT_EQ(d.header.rules[5].name, "SN");
  EXPECT_EQ(d.header.rules.back().name, "VLP");
  const design::DesignResult r = design::run_design(d);
  for (int j = 0; j < 2; ++j) EXPECT_LE(r.least_squares_gap[j].rms_pct, r.local_gap[j].rms_pct);
  // models/paper_tsk.toml is the design tool's output, not hand-edited: same consequents.
  const sim::TskModel shipped =
      sim::load_tsk_model(std::string(BICOPTER_SOURCE_DIR) + "/models/paper_tsk.toml");
  ASSERT_EQ(shipped.rules.size(), r.model.rules.size());
  for (std::size_t i = 0; i < shipped.rules.size(); ++i) {
    for (int j = 0; j < 2; ++j) {
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(shipped.rules[i].consequent[j][k], r.model.rules[i].consequent[j][k],
                    1e-9 * (1.0 + std::abs(r.model.rules[i].consequent[j][k])))
            << "rule " << shipped.rules[i].name << " rotor " << j + 1 << " coefficient " << k
            << ": regenerate models/paper_tsk.toml with bicopter design";
      }
    }
  }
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
  EXPECT_EQ(first_error(std::string(kTerms) + "[rotor1]\ncurve = [[0.0, 1.0], [0.0, 2.0]]\n" +
                        "[rotor2]\ncurve = [[0.0, 1.0], [1.0, 2.0]]\n"),
            "d.toml:10:22: error: curve: error_deg must increase strictly from point to point");
}

TEST(DesignFile, MissingRotorAndUnknownKeys) {
  EXPECT_EQ(first_error(std::string(kTerms) + "[rotor1]\ncurve = [[0.0, 1.0], [1.0, 2.0]]\n"),
            "d.toml:1:1: error: missing [rotor2] with its curve");
  EXPECT_EQ(first_error("[design]\nfit = \"magic\"\n" + std::string(kTerms)),
            "d.toml:2:7: error: fit: unknown value \"magic\", expected \"least_squares\" or "
            "\"local\"");
  EXPECT_EQ(first_error("[design]\nslope = 3\n"),
            "d.toml:2:9: error: unknown key 'slope' in [design] (expected one of: name, "
            "description, fit, grid_step_deg, rate_filter_s, integral_limit_deg_s, "
            "integral_band_deg, input_range_deg, fallback_duty_pct)");
  EXPECT_EQ(
      first_error("[[term]]\nname = \"A\"\nshape = \"triangle\"\npoints_deg = [1.0, 0.0, 2.0]\n"),
      "d.toml:4:14: error: term 'A': unsorted parameters");
}

TEST(DesignFile, MalformedToml) { EXPECT_EQ(first_error("[design\n").rfind("d.toml:1:", 0), 0U); }

}  // namespace
