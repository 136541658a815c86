// sim/estimator.hpp — the on-board angle estimate the controller sees (docs/plant.md §5.4).
//
//   complementary (default): θ̂_k = α·(θ̂_{k−1} + ω_gyro·Ts) + (1 − α)·θ_acc, the firmware's
//                            filter (control/complementary_filter.hpp)
//   kalman (1 state):        predict θ̂ += ω_gyro·Ts, P += (σ_gyro·Ts)²;
//                            gain K = P/(P + σ_acc²), θ̂ += K·(θ_acc − θ̂), P = (1 − K)·P
//   kalman_bias (2 states):  θ and the gyro bias b; predict θ̂ += (ω_gyro − b̂)·Ts, b a random
//                            walk (σ_b·√Ts per step); update both from θ_acc. Removes the
//                            gyro-bias error a complementary filter keeps (≈ bias·τ_cf).
// Both start from the first accelerometer angle.
#ifndef SIM_ESTIMATOR_HPP
#define SIM_ESTIMATOR_HPP

#include <array>
#include <string>

#include "control/complementary_filter.hpp"
#include "sim/imu.hpp"
#include "sim/issue.hpp"

namespace sim {

enum class EstimatorKind { Complementary, Kalman, KalmanBias };

struct EstimatorParams {
  EstimatorKind kind = EstimatorKind::Complementary;
  double alpha = 0.98;                     ///< complementary weight of the gyro path, [0.5, 0.9999]
  double kalman_gyro_sigma_dps = 4.0;      ///< process noise, [0.01, 100]
  double kalman_accel_sigma_deg = 3.0;     ///< measurement noise, [0.01, 100]
  double kalman_bias_walk_dps_rts = 0.01;  ///< kalman_bias: bias random walk, [1e-6, 10]
  double kalman_initial_bias_sigma_dps = 0.5;  ///< kalman_bias: initial bias spread, [0, 100]
};

class Estimator {
 public:
  Estimator(const EstimatorParams& p, double period_s) : p_(p), period_s_(period_s) {
    complementary_.set_alpha(p.alpha);
  }
  /// Fuses one sample; returns θ̂ [rad].
  double update(const ImuSample& s) noexcept;
  double angle_rad() const noexcept { return angle_; }
  double gyro_bias_rad_s() const noexcept { return bias_; }  ///< kalman_bias's estimate, else 0

 private:
  EstimatorParams p_;
  double period_s_;
  double angle_ = 0.0;
  double update_with_bias(const ImuSample& s) noexcept;
  double variance_ = 0.0;
  double bias_ = 0.0;
  std::array<double, 4> cov_{};  ///< kalman_bias covariance, row-major
  control::ComplementaryFilter<double> complementary_;
  bool started_ = false;
};

void validate(const EstimatorParams& p, Issues& issues, const std::string& prefix = "estimator");
const char* to_string(EstimatorKind k) noexcept;

}  // namespace sim

#endif  // SIM_ESTIMATOR_HPP
