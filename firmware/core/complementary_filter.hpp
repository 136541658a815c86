// core/complementary_filter.hpp — the bar-angle estimator.
//
//   theta_k = alpha * (theta_{k-1} + omega_gyro * dt) + (1 - alpha) * theta_acc
//
// The gyro carries the fast motion, the accelerometer's gravity direction removes the drift
// (time constant alpha*dt/(1-alpha): 0.98 s at alpha = 0.98 and 50 Hz). The first sample after
// reset() starts the estimate at the accelerometer angle instead of at zero. An update that
// would make the estimate non-finite (finite but extreme inputs can overflow) is refused: the
// estimate keeps its last finite value, valid() turns false and the filter restarts at the
// next sample, so NaN never reaches the law, the telemetry or the next update.
#ifndef FW_CORE_COMPLEMENTARY_FILTER_HPP
#define FW_CORE_COMPLEMENTARY_FILTER_HPP

namespace fw {

class ComplementaryFilter {
 public:
  void set_alpha(float alpha) noexcept { alpha_ = alpha; }
  float alpha() const noexcept { return alpha_; }

  void reset() noexcept { started_ = false; }

  /// gyro_rad_s: rate about the pivot; accel_angle_rad: tilt from gravity; returns the estimate.
  float update(float gyro_rad_s, float accel_angle_rad, float dt_s) noexcept {
    const float next =
        started_ ? alpha_ * (theta_ + gyro_rad_s * dt_s) + (1.0f - alpha_) * accel_angle_rad
                 : accel_angle_rad;
    valid_ = next - next == 0.0f;  // false for inf and NaN
    if (valid_) theta_ = next;
    started_ = valid_;
    return theta_;
  }
  /// False after an update that was refused as non-finite.
  bool valid() const noexcept { return valid_; }

  float angle_rad() const noexcept { return theta_; }
  bool started() const noexcept { return started_; }

 private:
  float alpha_ = 0.98f;
  float theta_ = 0.0f;
  bool started_ = false;
  bool valid_ = true;
};

}  // namespace fw

#endif  // FW_CORE_COMPLEMENTARY_FILTER_HPP
