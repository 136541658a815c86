// control/complementary_filter.hpp — the bar-angle estimator of the simulator's default and of
// the firmware.
//
//   θ̂_k = α·(θ̂_{k−1} + ω_gyro·Ts) + (1 − α)·θ_acc
//
// The gyro carries the fast motion, the accelerometer's gravity direction removes the drift
// (time constant α·Ts/(1 − α): 0.98 s at α = 0.98 and 50 Hz). The first sample after reset()
// starts the estimate at the accelerometer angle instead of at zero. An update that would make
// the estimate non-finite (finite but extreme inputs can overflow) is refused: the estimate
// keeps its last finite value, valid() turns false and the filter restarts at the next sample,
// so NaN never reaches the law, the telemetry or the next update.
#ifndef CONTROL_COMPLEMENTARY_FILTER_HPP
#define CONTROL_COMPLEMENTARY_FILTER_HPP

#include "control/units.hpp"

namespace control {

template <typename T>
class ComplementaryFilter {
 public:
  void set_alpha(T alpha) noexcept { alpha_ = alpha; }
  T alpha() const noexcept { return alpha_; }

  void reset() noexcept { started_ = false; }

  /// gyro_rad_s: rate about the pivot; accel_angle_rad: tilt from gravity; returns the estimate.
  T update(T gyro_rad_s, T accel_angle_rad, T dt_s) noexcept {
    const T next = started_
                       ? alpha_ * (theta_ + gyro_rad_s * dt_s) + (T(1) - alpha_) * accel_angle_rad
                       : accel_angle_rad;
    valid_ = finite(next);
    if (valid_) theta_ = next;
    started_ = valid_;
    return theta_;
  }
  /// False after an update that was refused as non-finite.
  bool valid() const noexcept { return valid_; }

  T angle_rad() const noexcept { return theta_; }
  bool started() const noexcept { return started_; }

 private:
  T alpha_ = T(0.98);
  T theta_ = T(0);
  bool started_ = false;
  bool valid_ = true;
};

}  // namespace control

#endif  // CONTROL_COMPLEMENTARY_FILTER_HPP
