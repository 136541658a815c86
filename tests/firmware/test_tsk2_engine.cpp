// The firmware's two-input TSK: the generated model (core/models/tsk2_model.hpp) is the
// shipped model (models/tsk2.fll) in float, bit for bit, the cycle flies it as ControllerKind
// Tsk2, and the t2_* parameters' defaults are the shipped profile's settings.
#include <gtest/gtest.h>

#include <string>

#include "bicopter/interop/evaluate.hpp"
#include "core/control_cycle.hpp"
#include "core/models/tsk2_model.hpp"
#include "core/params.hpp"
#include "sim/fuzzy_model.hpp"
#include "sim/scenario.hpp"

#ifndef BICOPTER_SOURCE_DIR
#error "BICOPTER_SOURCE_DIR must name the repository"
#endif

namespace {

const std::string kRoot = BICOPTER_SOURCE_DIR;

TEST(Tsk2Engine, GeneratedHeaderIsTheShippedModelInFloat) {
  // The model file through the simulator's path (grid check, premise inputs clamped, every
  // rule of positive degree fires), built in float.
  const bicopter::interop::Model m = sim::load_fuzzy_model(kRoot + "/models/tsk2.fll");
  sim::Issues issues;
  sim::Tsk2Engine desktop;
  ASSERT_TRUE(sim::build_tsk2_engine(m, desktop, issues));
  auto spec = bicopter::interop::make_spec(m);
  ASSERT_TRUE(spec);
  spec.value->firing_threshold = 0.0;
  spec.value->inputs[0].clamp = spec.value->inputs[1].clamp = true;
  control::Tsk2RuleBase<float> from_file;  // the general engine, not the fast path
  ASSERT_EQ(bicopter::interop::build_engine(*spec.value, from_file), tsk::Status::Ok);

  fw::ControlCycle cycle;
  control::Tsk2Engine<float> engine;
  ASSERT_EQ(cycle.configure_tsk2(fw::kTsk2Model, {}, engine), tsk::Status::Ok);
  ASSERT_EQ(cycle.tsk2_law().engine().get(), &engine);  // read in place
  const control::Tsk2Engine<float>& shipped = engine;   // the grid fast path
  int compared = 0;
  for (float e = -35.0f; e <= 35.0f; e += 0.35f) {
    for (float de = -120.0f; de <= 120.0f; de += 3.7f) {
      const float in[3] = {e, de, 1.5f};
      float a[2], b[2];
      ASSERT_EQ(shipped.evaluate(in, a), tsk::Status::Ok);
      ASSERT_EQ(from_file.evaluate(in, b), tsk::Status::Ok);
      ASSERT_EQ(a[0], b[0]) << "stale core/models/tsk2_model.hpp? at e = " << e << ", de = " << de;
      ASSERT_EQ(a[1], b[1]) << "at e = " << e << ", de = " << de;
      // and the double engine the simulator flies, to float's rounding
      const double ind[3] = {static_cast<double>(e), static_cast<double>(de), 1.5};
      double c[2];
      ASSERT_EQ(desktop.evaluate(ind, c), tsk::Status::Ok);
      EXPECT_NEAR(static_cast<double>(a[0]), c[0], 1e-3) << "at e = " << e << ", de = " << de;
      ++compared;
    }
  }
  EXPECT_GT(compared, 10000);
}

TEST(Tsk2Engine, TheCycleFliesItAsControllerKindFour) {
  fw::ControlCycle cycle;
  cycle.select(fw::ControllerKind::Tsk2);
  EXPECT_EQ(static_cast<int>(fw::ControllerKind::Tsk2), 4);
  EXPECT_FALSE(cycle.controller_valid());  // no engine yet
  control::Tsk2Engine<float> engine;
  ASSERT_EQ(cycle.configure_tsk2(fw::kTsk2Model, {}, engine), tsk::Status::Ok);
  EXPECT_TRUE(cycle.controller_valid());
  // Level bar, reference 5°: e = 5°, so rotor 1 speeds up and rotor 2 slows down.
  cycle.hold(control::deg_to_rad(5.0f));
  fw::ImuSample level;
  level.accel_m_s2[2] = control::kGravity_m_s2<float>;
  const fw::CycleOutput out = cycle.run(level, 0.02f);
  EXPECT_EQ(out.command.status, 0);
  EXPECT_GT(out.command.duty_pct[0], 80.0f);
  EXPECT_LT(out.command.duty_pct[1], 20.0f);
}

TEST(Tsk2Engine, ParameterDefaultsAreTheShippedProfile) {
  const sim::Scenario s = sim::load_scenario(kRoot + "/scenarios/track_10.toml", {},
                                             {kRoot + "/controllers/tsk2.toml"});
  ASSERT_EQ(s.config.controller.kind, sim::ControllerKind::Tsk2);
  const fw::Params p;
  const sim::Tsk2Params& t2 = s.config.controller.tsk2;
  EXPECT_EQ(p.t2_filter_s, static_cast<float>(t2.rate_filter_s));
  EXPECT_EQ(p.t2_integral_limit, static_cast<float>(t2.integral_limit_deg_s));
  EXPECT_EQ(p.t2_integral_band, static_cast<float>(t2.integral_band_deg));
  float v = 0.0f;
  std::size_t row = 0;
  ASSERT_EQ(fw::get_param(p, "t2_filter_s", row, v), fw::Result::Ok);
  fw::Params q;
  EXPECT_EQ(fw::set_param(q, "ctrl", 4.0f, false), fw::Result::Ok);
  EXPECT_EQ(fw::set_param(q, "t2_filter_s", 0.03f, false), fw::Result::Ok);
  EXPECT_NE(fw::set_param(q, "t2_filter_s", 0.03f, true), fw::Result::Ok);  // disarmed only
  EXPECT_NE(fw::set_param(q, "t2_filter_s", 2.0f, false), fw::Result::Ok);  // the sim's range
}

}  // namespace
