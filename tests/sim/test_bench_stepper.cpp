// The control period's ESC side: when each ESC latches the pulse requested at a period's start.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/bench_stepper.hpp"

namespace {

struct LatchCase {
  const char* name;
  double frame_rate_hz;  // 0: the ESC was never given a frame rate
  double phase;          // fraction of a frame
  double delay_s;        // computation delay
  double latched_after_one_us;
  double latched_after_two_us;
};

// Ts = 20 ms, plant step 1 ms; 1200 µs held from the start, 1600 µs requested in both periods.
const LatchCase kCases[] = {
    {"no_frames_hold_the_start_pulse", 0.0, 0.0, 0.0, 1200.0, 1200.0},
    {"frame_at_period_start_without_delay_latches_at_once", 50.0, 0.0, 0.0, 1600.0, 1600.0},
    {"frame_just_before_the_delay_latches_a_period_late", 50.0, 0.0, 0.001, 1200.0, 1600.0},
    {"frame_mid_period_latches_in_the_same_period", 50.0, 0.5, 0.0, 1600.0, 1600.0},
    {"delay_past_the_frame_waits_a_frame", 50.0, 0.5, 0.011, 1200.0, 1600.0},
    {"fast_frames_latch_after_the_delay", 400.0, 0.0, 0.015, 1600.0, 1600.0},
};

class Latch : public testing::TestWithParam<LatchCase> {};

TEST_P(Latch, PulseReachesTheRotorAtTheFrameAfterTheDelay) {
  const LatchCase& p = GetParam();
  sim::SimConfig c;
  c.loop.compute_delay_s = p.delay_s;
  sim::BenchStart start;
  start.esc_phase[0] = start.esc_phase[1] = p.phase;
  start.pulse_us[0] = start.pulse_us[1] = 1200.0;
  sim::BenchStepper bench(c, start);
  for (int i = 0; i < 2; ++i) bench.set_frame_rate_hz(i, p.frame_rate_hz);
  const double requested[2] = {1600.0, 1600.0};
  bench.advance_period(requested);
  EXPECT_EQ(bench.latched_pulse_us(0), p.latched_after_one_us);
  EXPECT_EQ(bench.latched_pulse_us(1), p.latched_after_one_us);
  bench.advance_period(requested);
  EXPECT_EQ(bench.latched_pulse_us(0), p.latched_after_two_us);
  EXPECT_EQ(bench.period(), 2);
  EXPECT_DOUBLE_EQ(bench.time_s(), 0.04);
}

std::string case_name(const testing::TestParamInfo<LatchCase>& info) { return info.param.name; }
INSTANTIATE_TEST_SUITE_P(BenchStepper, Latch, testing::ValuesIn(kCases), case_name);

TEST(BenchStepper, RotorsSpinUpTowardsTheLatchedPulse) {
  sim::SimConfig c;
  sim::BenchStart start;
  start.pulse_us[0] = start.pulse_us[1] = 1500.0;
  start.rotors_at_speed = false;
  sim::BenchStepper bench(c, start);
  EXPECT_EQ(bench.state().speed_rad_s[0], 0.0);
  const double held[2] = {1500.0, 1500.0};
  bench.advance_period(held);
  const double steady = sim::steady_speed_rad_s(1500.0, c.rotor[0]);
  // First-order lag from rest: ω(Ts) = ω_ss·(1 − e^(−Ts/τ_up)), to RK4's accuracy.
  EXPECT_NEAR(bench.state().speed_rad_s[0], steady * (1.0 - std::exp(-0.02 / c.rotor[0].tau_up_s)),
              1e-6 * steady);
}

}  // namespace
