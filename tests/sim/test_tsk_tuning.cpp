// The TSK controller's tuning keys applied to its model (sim/tsk_tuning.hpp): band slopes,
// rate and integral coefficients, the rate filter, and the models they cannot apply to.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/fuzzy_model.hpp"
#include "sim/tsk_tuning.hpp"

namespace {

namespace interop = bicopter::interop;

// A partition of triangles peaking at `peaks` (shoulders at the ends); rotor 1's curve is
// 50 + 10·e at the peaks, rotor 2's 50 − 10·e; a_d = ±2, a_i = ±5, no rate filter.
sim::TskModel model(const std::vector<double>& peaks) {
  sim::TskModel m;
  m.name = "test";
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    sim::TskRule r;
    r.name = "r" + std::to_string(i);
    const double p = peaks[i];
    if (i == 0) {
      r.term = tsk::left_shoulder(p, peaks[1]);
    } else if (i + 1 == peaks.size()) {
      r.term = tsk::right_shoulder(peaks[i - 1], p);
    } else {
      r.term = tsk::triangle(peaks[i - 1], p, peaks[i + 1]);
    }
    for (int j = 0; j < 2; ++j) {
      const double sign = j == 0 ? 1.0 : -1.0;
      r.consequent[j][0] = 50.0 + sign * 10.0 * p;
      r.consequent[j][2] = sign * 2.0;
      r.consequent[j][3] = sign * 5.0;
    }
    m.rules.push_back(r);
  }
  return m;
}

// Rotor j's curve value a_e·p + k at each peak, and its a_d and a_i (equal in every rule).
struct Curve {
  std::vector<double> values;
  double rate = 0.0, integral = 0.0;
};
Curve curve(const interop::Model& m, std::size_t j, const std::vector<double>& peaks) {
  Curve c;
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    const std::vector<double>& k = m.outputs[j].terms[i].params;
    c.values.push_back(k[0] * peaks[i] + k[3]);
    c.rate = k[1];
    c.integral = k[2];
  }
  return c;
}

struct Case {
  const char* name;
  sim::TskTuning tuning;
  std::vector<double> rotor1;  // at the peaks −2, −1, 0, 1, 2
  double rate, integral, filter_s;
};

// Bands [0, 1] inner; [1, 2] half quick (to 1.5), half outer.
sim::TskTuning tuning(double inner, double quick, double outer, double rate, double integral,
                      double filter_s) {
  return {1.0, 1.5, inner, quick, outer, rate, integral, filter_s};
}

TEST(TskTuning, ScalesBandSlopesCoefficientsAndFilter) {
  const double nan = std::nan("");
  const Case cases[] = {
      {"defaults change nothing", sim::TskTuning{}, {30, 40, 50, 60, 70}, 2.0, 5.0, 0.0},
      {"inner band doubled", tuning(2, 1, 1, 1, 1, nan), {20, 30, 50, 70, 80}, 2.0, 5.0, 0.0},
      // [1, 2]: mean scale 0.5·1 + 0.5·3 = 2
      {"outer bands", tuning(1, 1, 3, 1, 1, nan), {20, 40, 50, 60, 80}, 2.0, 5.0, 0.0},
      {"rate, integral, filter",
       tuning(1, 1, 1, 0.5, 3, 0.02),
       {30, 40, 50, 60, 70},
       1.0,
       15.0,
       0.02},
  };
  const std::vector<double> peaks = {-2, -1, 0, 1, 2};
  const interop::Model original = sim::to_fuzzy_model(model(peaks));
  for (const Case& c : cases) {
    sim::Issues issues;
    const interop::Model m = sim::apply_tuning(original, c.tuning, issues);
    EXPECT_TRUE(issues.empty()) << c.name;
    const Curve r1 = curve(m, 0, peaks), r2 = curve(m, 1, peaks);
    for (std::size_t i = 0; i < peaks.size(); ++i) {
      EXPECT_NEAR(r1.values[i], c.rotor1[i], 1e-12) << c.name << " peak " << peaks[i];
      EXPECT_NEAR(r2.values[i], 100.0 - c.rotor1[i], 1e-12) << c.name << " peak " << peaks[i];
    }
    EXPECT_DOUBLE_EQ(r1.rate, c.rate) << c.name;
    EXPECT_DOUBLE_EQ(r2.rate, -c.rate) << c.name;
    EXPECT_DOUBLE_EQ(r1.integral, c.integral) << c.name;
    EXPECT_DOUBLE_EQ(m.signals.rate_filter_s, c.filter_s) << c.name;
  }
}

TEST(TskTuning, SlopesNeedATermPeakingAtZero) {
  const interop::Model m = sim::to_fuzzy_model(model({-1.5, -0.5, 0.5, 1.5}));
  sim::Issues issues;
  sim::apply_tuning(m, tuning(2, 1, 1, 1, 1, std::nan("")), issues);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "controller.tsk.inner_slope_scale");
  issues.clear();
  sim::apply_tuning(m, tuning(1, 1, 1, 2, 1, std::nan("")), issues);  // the rate needs no peak
  EXPECT_TRUE(issues.empty());
}

TEST(TskTuning, ValidationNamesTheKey) {
  struct Bad {
    sim::TskTuning t;
    const char* key;
  };
  sim::TskTuning bands;
  bands.quick_band_deg = 0.4;  // below the inner band's 0.5
  sim::TskTuning scale;
  scale.rate_scale = -1.0;
  sim::TskTuning filter;
  filter.rate_filter_s = 2.0;
  sim::TskTuning feedforward;
  feedforward.feedforward_inertia_scale = -0.5;
  for (const Bad& b :
       {Bad{bands, "controller.tsk.quick_band_deg"}, Bad{scale, "controller.tsk.rate_scale"},
        Bad{filter, "controller.tsk.rate_filter_s"},
        Bad{feedforward, "controller.tsk.feedforward_inertia_scale"}}) {
    sim::Issues issues;
    sim::validate(b.t, issues);
    ASSERT_EQ(issues.size(), 1u) << b.key;
    EXPECT_EQ(issues[0].key, b.key);
  }
  sim::Issues none;
  sim::validate(sim::TskTuning{}, none);
  EXPECT_TRUE(none.empty());
}

}  // namespace
