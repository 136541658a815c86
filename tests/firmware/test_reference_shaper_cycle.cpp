// The control cycle flies the reference shaper between the move and the law, as the simulator
// does (sim/shaped_controller.hpp): the same filter, restarted at arming, off by default.
#include <gtest/gtest.h>

#include <vector>

#include "control/reference_shaper.hpp"
#include "core/control_cycle.hpp"
#include "core/params.hpp"

namespace fw {
namespace {

using control::deg_to_rad;
constexpr float kTs = 0.02f;

ImuSample level() {
  ImuSample s{};
  s.accel_m_s2[2] = control::kGravity_m_s2<float>;
  return s;
}

// The references the cycle flies for a 10° step after one sample at 0°.
std::vector<float> step_references(ControlCycle& cycle, int samples) {
  cycle.select(ControllerKind::Pid);
  cycle.reset_law();
  cycle.hold(0.0f);
  std::vector<float> r;
  r.push_back(cycle.run(level(), kTs).ref_rad);
  cycle.hold(deg_to_rad(10.0f));
  for (int k = 1; k < samples; ++k) r.push_back(cycle.run(level(), kTs).ref_rad);
  return r;
}

TEST(ReferenceShaperCycle, OffByDefaultTheStepIsFlownAsItIs) {
  ControlCycle cycle;
  const std::vector<float> r = step_references(cycle, 3);
  EXPECT_EQ(r[1], deg_to_rad(10.0f));
}

TEST(ReferenceShaperCycle, OnTheStepIsTheFiltersMove) {
  ControlCycle cycle;
  const float rate = deg_to_rad(47.1f), accel = deg_to_rad(55.4f);
  cycle.set_reference_shaper(rate, accel);
  const std::vector<float> r = step_references(cycle, 100);
  control::ReferenceShaper<float> filter;
  filter.set_limits(rate, accel);
  EXPECT_EQ(r[0], filter.next(0.0f, kTs));
  for (std::size_t k = 1; k < r.size(); ++k) EXPECT_EQ(r[k], filter.next(deg_to_rad(10.0f), kTs));
  EXPECT_LT(r[1], deg_to_rad(0.1f));          // one period of 55.4 °/s² from rest
  EXPECT_EQ(r.back(), deg_to_rad(10.0f));     // arrived (0.85 s of 2 s)
  EXPECT_EQ(cycle.last_ref_rad(), r.back());  // what the law flew
  // Arming restarts it on the reference, at rest.
  const std::vector<float> again = step_references(cycle, 3);
  EXPECT_EQ(again[1], r[1]);
}

TEST(ReferenceShaperCycle, ParametersAreMagnitudes) {
  Params p;
  EXPECT_EQ(set_param(p, "shaper_accel_deg_s2", 55.4f, true), Result::Ok);
  EXPECT_EQ(set_param(p, "shaper_rate_deg_s", 47.1f, true), Result::Ok);
  EXPECT_EQ(set_param(p, "shaper_accel_deg_s2", -1.0f, false), Result::OutOfRange);
  EXPECT_EQ(set_param(p, "shaper_rate_deg_s", 2e4f, false), Result::OutOfRange);
  EXPECT_EQ(p.shaper_accel_deg_s2, 55.4f);
  EXPECT_EQ(Params{}.shaper_accel_deg_s2, 0.0f);  // off by default
}

}  // namespace
}  // namespace fw
