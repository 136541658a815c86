// docs/plant.md §10's randomisation ranges, uniform draws around the bench (the table is there).
//
// The ranges are written as §10 states them, for the reference bench (the built-in defaults,
// benches/reference.toml). A physical parameter's draw is the given bench's value times the factor
// range/reference value, an offset or pulse its value plus range − reference value: the reference
// bench draws exactly §10's ranges, any other bench the same relative spread around its own values.
//
// Only the rig's physics and what its calibration leaves behind are drawn. What the rig's builder
// configures — the ESC frame rate and pulse resolution the firmware writes, the IMU's DLPF_CFG,
// the complementary filter's α, the command mapping — is the bench file's, in every trial: a
// rig does not change its settings between runs, and the bench states them.
#include <algorithm>

#include "sim/montecarlo.hpp"
#include "sim/rng.hpp"

namespace sim {

namespace {
// The sensor's true offsets, which the calibration phase of every trial then measures: the
// trials draw physical values, never a residual (docs/simulator.md, "Calibration"). These are
// datasheet tolerances of any MPU6050 on any bar, so they stay absolute.
// MPU-6000/6050 Product Specification rev. 3.4, §6.1: initial zero-rate output tolerance.
constexpr double kGyroZeroRateDps = 20.0;
// The tilt a level bar reads: §6.2's X zero-g tolerance (±50 mg, asin 0.05 = 2.87°), the sense
// axis misalignment its ±2 % cross-axis sensitivity implies (asin 0.02 = 1.15°), and the board
// on the bar (stated inference: M3 screws in 3.4 mm holes 15 mm apart tilt it up to 1.5°).
constexpr double kAccelTiltDeg = 2.87 + 1.15 + 1.5;
// How level the bar is held while the level calibration runs (stated inference: a bench is
// levelled with a digital angle gauge or spirit level read to 0.1°).
constexpr double kLevelHoldDeg = 0.1;

double signed_uniform(Rng& rng, double magnitude_hi) {
  const double m = rng.uniform(0.0, magnitude_hi);
  return rng.uniform() < 0.5 ? -m : m;
}

/// The factor that maps the reference bench's value `ref` onto a draw from [lo, hi].
double factor(Rng& rng, double ref, double lo, double hi) {
  return rng.uniform(lo / ref, hi / ref);
}

/// `bench` scaled as [lo, hi] is around `ref`.
double scaled(Rng& rng, double bench, double ref, double lo, double hi) {
  return bench * factor(rng, ref, lo, hi);
}

/// `bench` shifted as [lo, hi] is around `ref` (offsets, pulses, and values whose reference is 0).
double shifted(Rng& rng, double bench, double ref, double lo, double hi) {
  return bench + rng.uniform(lo - ref, hi - ref);
}
}  // namespace

void randomise(SimConfig& c, Rng& rng) {
  const SimConfig bench = c;
  const SimConfig ref;  // the reference bench: the built-in defaults
  // The integrator's step, not the bench: the scenario's step or half of it (RK4 accuracy).
  if (rng.uniform() < 0.5) c.loop.plant_step_s = 0.5 * bench.loop.plant_step_s;

  const PlantParams& bp = bench.plant;
  const PlantParams& rp = ref.plant;
  PlantParams& p = c.plant;
  p.arm_m = scaled(rng, bp.arm_m, rp.arm_m, 0.20, 0.30);
  p.inertia_kg_m2 = scaled(rng, bp.inertia_kg_m2, rp.inertia_kg_m2, 0.008, 0.030);
  p.restoring_n_m_per_rad =
      scaled(rng, bp.restoring_n_m_per_rad, rp.restoring_n_m_per_rad, 0.02, 0.12);
  p.bearing_damping_n_m_s_per_rad =
      scaled(rng, bp.bearing_damping_n_m_s_per_rad, rp.bearing_damping_n_m_s_per_rad, 0.003, 0.010);
  p.aero_damping_scale = scaled(rng, bp.aero_damping_scale, rp.aero_damping_scale, 0.5, 1.5);
  p.coulomb_torque_n_m = scaled(rng, bp.coulomb_torque_n_m, rp.coulomb_torque_n_m, 0.0, 0.003);

  const RotorParams& b1 = bench.rotor[0];
  const RotorParams& b2 = bench.rotor[1];
  const RotorParams& ref1 = ref.rotor[0];
  const RotorParams& ref2 = ref.rotor[1];
  RotorParams& r1 = c.rotor[0];
  RotorParams& r2 = c.rotor[1];
  r1.thrust_coeff_n_s2 = b1.thrust_coeff_n_s2 * rng.uniform(0.85, 1.15);
  r1.max_thrust_n = scaled(rng, b1.max_thrust_n, ref1.max_thrust_n, 7.0, 9.5);
  // One factor for both rotors' expo (the reference bench's are equal); e > 1 would make the
  // thrust curve negative near the dead zone, so a draw stops at 1.
  const double expo = factor(rng, ref1.thrust_expo, 0.3, 1.0);
  r1.thrust_expo = std::clamp(b1.thrust_expo * expo, 0.0, 1.0);
  r2.thrust_expo = std::clamp(b2.thrust_expo * expo, 0.0, 1.0);
  r1.start_pulse_us = shifted(rng, b1.start_pulse_us, ref1.start_pulse_us, 1050.0, 1150.0);
  // Spin-down keeps the bench's ratio to spin-up (1.5 on the reference bench: 0.03–0.17 s).
  r1.tau_up_s = scaled(rng, b1.tau_up_s, ref1.tau_up_s, 0.03, 0.17 / 1.5);
  r1.tau_down_s = r1.tau_up_s * (b1.tau_down_s / b1.tau_up_s);
  // Rotor 2 against rotor 1's draw: §10's ±10 % (±30 µs) between two motors of one type,
  // re-expressed around the bench's own asymmetry as around the reference bench's.
  r2.thrust_coeff_n_s2 =
      r1.thrust_coeff_n_s2 * scaled(rng, b2.thrust_coeff_n_s2 / b1.thrust_coeff_n_s2,
                                    ref2.thrust_coeff_n_s2 / ref1.thrust_coeff_n_s2, 0.9, 1.1);
  r2.max_thrust_n = r1.max_thrust_n * scaled(rng, b2.max_thrust_n / b1.max_thrust_n,
                                             ref2.max_thrust_n / ref1.max_thrust_n, 0.9, 1.1);
  r2.start_pulse_us =
      r1.start_pulse_us + shifted(rng, b2.start_pulse_us - b1.start_pulse_us,
                                  ref2.start_pulse_us - ref1.start_pulse_us, -30.0, 30.0);
  r2.tau_up_s =
      r1.tau_up_s * scaled(rng, b2.tau_up_s / b1.tau_up_s, ref2.tau_up_s / ref1.tau_up_s, 0.9, 1.1);
  r2.tau_down_s = r2.tau_up_s * (b2.tau_down_s / b2.tau_up_s);

  ImuParams& i = c.imu;
  i.gyro_bias_dps = signed_uniform(rng, kGyroZeroRateDps);
  i.accel_offset_deg = signed_uniform(rng, kAccelTiltDeg);
  i.vibration_g_rms = scaled(rng, bench.imu.vibration_g_rms, ref.imu.vibration_g_rms, 0.0, 0.1);
  i.lever_arm_m = shifted(rng, bench.imu.lever_arm_m, ref.imu.lever_arm_m, 0.0, 0.05);
  c.calibration.level_hold_deg = signed_uniform(rng, kLevelHoldDeg);
}

}  // namespace sim
