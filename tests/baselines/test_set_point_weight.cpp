// Set-point weighting of the observer-based law (control/state_feedback.hpp): the weight b
// scales the reference in the angle term only, so a step kicks the output by b·K_θ·Δr while the
// integral still integrates the whole error y − r.
#include <gtest/gtest.h>

#include "control/state_feedback.hpp"

namespace {

constexpr double kT = 0.01;

// Two states (θ, θ') with Φ = I, Γ = 0 and L = 0, so the estimate stays at the first reading
// and every sample's output can be computed by hand: v = −K_θ·(θ̂ − b·r) − K_θ'·(θ̂' − ṙ) − K_z·z.
control::StateFeedbackParams<double> law(double b) {
  control::StateFeedbackParams<double> p;
  p.gains.states = 2;
  p.gains.phi[0][0] = p.gains.phi[1][1] = 1.0;
  p.gains.k[0] = 2.0;  // µs/°
  p.gains.k[1] = 0.0;
  p.gains.k[2] = 3.0;  // µs/(°·s)
  p.limit_us = 300.0;
  p.reference_rate_feedforward = false;
  p.reference_weight = b;
  return p;
}

TEST(SetPointWeight, ScalesTheReferenceInTheAngleTermAndNotInTheIntegral) {
  const struct {
    double b;
    double first_us;   // 2·(b·10 − 1): the step's kick from 1° below
    double second_us;  // the same less K_z·z, z = T·(1 − 10) after the first sample
  } cases[] = {
      {1.0, 18.0, 18.0 + 3.0 * 0.09},
      {0.5, 8.0, 8.0 + 3.0 * 0.09},
      {0.0, -2.0, -2.0 + 3.0 * 0.09},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.b);
    control::StateFeedback<double> f(law(c.b), 0.1);
    f.reset();
    const double r = control::deg_to_rad(10.0), y = control::deg_to_rad(1.0);
    f.update(r, y, kT);
    EXPECT_NEAR(f.output_us(), c.first_us, 1e-12);
    EXPECT_NEAR(f.integral_deg_s(), kT * (1.0 - 10.0), 1e-12);
    f.update(r, y, kT);
    EXPECT_NEAR(f.output_us(), c.second_us, 1e-12);
    EXPECT_NEAR(f.integral_deg_s(), 2.0 * kT * (1.0 - 10.0), 1e-12);
  }
}

}  // namespace
