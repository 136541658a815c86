#include "sim/estimator.hpp"

#include "sim/units.hpp"

namespace sim {

double Estimator::update(const ImuSample& s) noexcept {
  if (p_.kind == EstimatorKind::Complementary) {
    angle_ = complementary_.update(s.gyro_rad_s, s.accel_angle_rad, period_s_);
    return angle_;
  }
  if (!started_) {
    started_ = true;
    angle_ = s.accel_angle_rad;
    const double r = deg_to_rad(p_.kalman_accel_sigma_deg);
    variance_ = r * r;
    const double b0 = deg_to_rad(p_.kalman_initial_bias_sigma_dps);
    cov_ = {r * r, 0.0, 0.0, b0 * b0};
    return angle_;
  }
  if (p_.kind == EstimatorKind::KalmanBias) return update_with_bias(s);
  const double predicted = angle_ + s.gyro_rad_s * period_s_;
  const double q = deg_to_rad(p_.kalman_gyro_sigma_dps) * period_s_;
  const double r = deg_to_rad(p_.kalman_accel_sigma_deg);
  variance_ += q * q;
  const double gain = variance_ / (variance_ + r * r);
  angle_ = predicted + gain * (s.accel_angle_rad - predicted);
  variance_ *= 1.0 - gain;
  return angle_;
}

// Two states x = [θ, b]: θ ← θ + (ω − b)·Ts, b a random walk; the accelerometer angle measures θ.
double Estimator::update_with_bias(const ImuSample& s) noexcept {
  const double ts = period_s_;
  angle_ += (s.gyro_rad_s - bias_) * ts;
  // P ← F·P·Fᵀ + Q with F = [[1, −Ts], [0, 1]].
  const double q_angle = deg_to_rad(p_.kalman_gyro_sigma_dps) * ts;
  const double q_bias = deg_to_rad(p_.kalman_bias_walk_dps_rts);
  const double p00 = cov_[0] - ts * (cov_[1] + cov_[2]) + ts * ts * cov_[3] + q_angle * q_angle;
  const double p01 = cov_[1] - ts * cov_[3];
  const double p11 = cov_[3] + q_bias * q_bias * ts;
  const double r = deg_to_rad(p_.kalman_accel_sigma_deg);
  const double innovation_variance = p00 + r * r;
  const double k0 = p00 / innovation_variance;
  const double k1 = p01 / innovation_variance;
  const double innovation = s.accel_angle_rad - angle_;
  angle_ += k0 * innovation;
  bias_ += k1 * innovation;
  cov_[0] = (1.0 - k0) * p00;
  cov_[1] = (1.0 - k0) * p01;
  cov_[2] = cov_[1];
  cov_[3] = p11 - k1 * p01;
  return angle_;
}

void validate(const EstimatorParams& p, Issues& issues, const std::string& prefix) {
  check_range(issues, prefix + ".alpha", p.alpha, 0.5, 0.9999, "");
  check_range(issues, prefix + ".kalman_gyro_sigma_dps", p.kalman_gyro_sigma_dps, 0.01, 100.0,
              "°/s");
  check_range(issues, prefix + ".kalman_accel_sigma_deg", p.kalman_accel_sigma_deg, 0.01, 100.0,
              "deg");
  check_range(issues, prefix + ".kalman_bias_walk_dps_rts", p.kalman_bias_walk_dps_rts, 1e-6, 10.0,
              "°/s/√s");
  check_range(issues, prefix + ".kalman_initial_bias_sigma_dps", p.kalman_initial_bias_sigma_dps,
              0.0, 100.0, "°/s");
}

const char* to_string(EstimatorKind k) noexcept {
  switch (k) {
    case EstimatorKind::Kalman: return "kalman";
    case EstimatorKind::KalmanBias: return "kalman_bias";
    case EstimatorKind::Complementary: break;
  }
  return "complementary";
}

}  // namespace sim
