#include "sim/estimator.hpp"

#include "sim/units.hpp"

namespace sim {

double Estimator::update(const ImuSample& s) noexcept {
  if (!started_) {
    started_ = true;
    angle_ = s.accel_angle_rad;
    const double r = deg_to_rad(p_.kalman_accel_sigma_deg);
    variance_ = r * r;
    return angle_;
  }
  const double predicted = angle_ + s.gyro_rad_s * period_s_;
  if (p_.kind == EstimatorKind::Complementary) {
    angle_ = p_.alpha * predicted + (1.0 - p_.alpha) * s.accel_angle_rad;
    return angle_;
  }
  const double q = deg_to_rad(p_.kalman_gyro_sigma_dps) * period_s_;
  const double r = deg_to_rad(p_.kalman_accel_sigma_deg);
  variance_ += q * q;
  const double gain = variance_ / (variance_ + r * r);
  angle_ = predicted + gain * (s.accel_angle_rad - predicted);
  variance_ *= 1.0 - gain;
  return angle_;
}

void validate(const EstimatorParams& p, Issues& issues, const std::string& prefix) {
  check_range(issues, prefix + ".alpha", p.alpha, 0.5, 0.9999, "");
  check_range(issues, prefix + ".kalman_gyro_sigma_dps", p.kalman_gyro_sigma_dps, 0.01, 100.0,
              "°/s");
  check_range(issues, prefix + ".kalman_accel_sigma_deg", p.kalman_accel_sigma_deg, 0.01, 100.0,
              "deg");
}

const char* to_string(EstimatorKind k) noexcept {
  return k == EstimatorKind::Kalman ? "kalman" : "complementary";
}

}  // namespace sim
