#include "sim/imu.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sim/units.hpp"

namespace sim {

DlpfSetting dlpf_setting(int cfg) noexcept {
  // MPU-6000/6050 register map, CONFIG (0x1A): accel bandwidth, and the larger of the accel and
  // gyro delays (the estimator fuses both, so the later one bounds the angle's freshness).
  static constexpr DlpfSetting kTable[7] = {{260.0, 0.00098}, {184.0, 0.0020}, {94.0, 0.0030},
                                            {44.0, 0.0049},   {21.0, 0.0085},  {10.0, 0.0138},
                                            {5.0, 0.0190}};
  return kTable[std::clamp(cfg, 0, 6)];
}

Imu::Imu(const ImuParams& p, double sample_period_s, std::uint64_t seed)
    : p_(p), period_s_(sample_period_s), rng_(seed), bias_rad_s_(deg_to_rad(p.gyro_bias_dps)) {
  const double bw = dlpf_setting(p.dlpf_cfg).bandwidth_hz;
  gyro_sigma_rad_s_ = deg_to_rad(p.gyro_noise_density_dps_rthz) * std::sqrt(bw);
  accel_sigma_m_s2_ = p.accel_noise_density_ug_rthz * 1e-6 * kGravity_m_s2 * std::sqrt(bw);
  walk_step_rad_s_ = deg_to_rad(p.gyro_bias_walk_dps_rts) * std::sqrt(period_s_);
  // Sensitivities: 131 LSB/(°/s) at ±250 °/s and 16384 LSB/g at ±2 g, halving per range step.
  gyro_lsb_rad_s_ = deg_to_rad(p.gyro_range_dps / 32768.0);
  accel_lsb_m_s2_ = p.accel_range_g * kGravity_m_s2 / 32768.0;
  gyro_max_rad_s_ = deg_to_rad(p.gyro_range_dps);
  accel_max_m_s2_ = p.accel_range_g * kGravity_m_s2;
}

namespace {
// std::round(q), inline (the libm call was a tenth of the sensor model's time): below 2⁵² in
// magnitude q − trunc(q) is exact, so halves round away from zero as std::round does; the sign
// is copied so −0.3 gives −0, which atan2 tells from +0.
double round_half_away(double q) noexcept {
  if (!(std::fabs(q) < 0x1p52)) return std::round(q);  // large, infinite or NaN
  const double t = static_cast<double>(static_cast<std::int64_t>(q));
  return std::copysign(std::fabs(q - t) >= 0.5 ? t + std::copysign(1.0, q) : t, q);
}

double adc(double value, double lsb, double full_scale) noexcept {
  const double clamped = std::clamp(value, -full_scale, full_scale - lsb);
  return round_half_away(clamped / lsb) * lsb;
}
}  // namespace

ImuSample Imu::sample(const ImuTruth& truth) noexcept {
  bias_rad_s_ += walk_step_rad_s_ * rng_.normal();
  const double ratio = truth.mean_rotor_speed_rad_s / p_.vibration_ref_speed_rad_s;
  const double vibration = p_.vibration_g_rms * kGravity_m_s2 * ratio * ratio;

  const double gyro = truth.rate_rad_s + bias_rad_s_ + gyro_sigma_rad_s_ * rng_.normal();
  const double seen = truth.theta_rad + deg_to_rad(p_.accel_offset_deg);
  // Side by side, so the compiler makes them one sincos call (the draws between would not).
  const double sin_seen = std::sin(seen), cos_seen = std::cos(seen);
  // Lever arm r along the sensor's z axis: tangential r·θ'' on x, centripetal −r·θ'² on z.
  const double ax = kGravity_m_s2 * sin_seen + p_.lever_arm_m * truth.accel_rad_s2 +
                    accel_sigma_m_s2_ * rng_.normal() + vibration * rng_.normal();
  const double az = kGravity_m_s2 * cos_seen -
                    p_.lever_arm_m * truth.rate_rad_s * truth.rate_rad_s +
                    accel_sigma_m_s2_ * rng_.normal() + vibration * rng_.normal();

  ImuSample s;
  s.gyro_rad_s = adc(gyro, gyro_lsb_rad_s_, gyro_max_rad_s_);
  s.accel_x_m_s2 = adc(ax, accel_lsb_m_s2_, accel_max_m_s2_);
  s.accel_z_m_s2 = adc(az, accel_lsb_m_s2_, accel_max_m_s2_);
  s.accel_angle_rad = std::atan2(s.accel_x_m_s2, s.accel_z_m_s2);
  return s;
}

void validate(const ImuParams& p, Issues& issues, const std::string& prefix) {
  const std::string k = prefix + ".";
  if (p.dlpf_cfg < 0 || p.dlpf_cfg > 6) {
    issues.push_back(
        {k + "dlpf_cfg", "must be an integer in [0, 6], got " + std::to_string(p.dlpf_cfg)});
  }
  const double g = p.gyro_range_dps;
  if (g != 250.0 && g != 500.0 && g != 1000.0 && g != 2000.0) {
    issues.push_back({k + "gyro_range_dps", "must be one of 250, 500, 1000, 2000 °/s"});
  }
  const double a = p.accel_range_g;
  if (a != 2.0 && a != 4.0 && a != 8.0 && a != 16.0) {
    issues.push_back({k + "accel_range_g", "must be one of 2, 4, 8, 16 g"});
  }
  check_range(issues, k + "gyro_noise_density_dps_rthz", p.gyro_noise_density_dps_rthz, 0.0, 1.0,
              "°/s/√Hz");
  check_range(issues, k + "gyro_bias_dps", p.gyro_bias_dps, -20.0, 20.0, "°/s");
  check_range(issues, k + "gyro_bias_walk_dps_rts", p.gyro_bias_walk_dps_rts, 0.0, 0.1, "°/s/√s");
  check_range(issues, k + "accel_noise_density_ug_rthz", p.accel_noise_density_ug_rthz, 0.0, 5000.0,
              "µg/√Hz");
  check_range(issues, k + "accel_offset_deg", p.accel_offset_deg, -10.0, 10.0, "deg");
  check_range(issues, k + "vibration_g_rms", p.vibration_g_rms, 0.0, 1.0, "g");
  check_range(issues, k + "vibration_ref_speed_rad_s", p.vibration_ref_speed_rad_s, 10.0, 2000.0,
              "rad/s");
  check_range(issues, k + "lever_arm_m", p.lever_arm_m, 0.0, 0.2, "m");
}

}  // namespace sim
