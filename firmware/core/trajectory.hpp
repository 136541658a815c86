// core/trajectory.hpp — the reference: a hold value or the paper's parabolic move.
//
// Bang-bang acceleration from theta0 to thetaf in tf seconds (docs/plant.md §9):
//   theta0 + 2Δτ²            for 0 <= τ <= 1/2      (τ = t/tf, Δ = thetaf - theta0)
//   thetaf - 2Δ(1 - τ)²      for 1/2 < τ <= 1
//   thetaf                   afterwards.
// tf = 0 is a step. Time is the loop's time in seconds since the move started.
#ifndef FW_CORE_TRAJECTORY_HPP
#define FW_CORE_TRAJECTORY_HPP

namespace fw {

class Trajectory {
 public:
  /// Holds `theta_rad` from now on (no move running).
  void hold(float theta_rad) noexcept {
    theta0_ = thetaf_ = theta_rad;
    running_ = false;
  }

  /// Starts a move; `elapsed_s` of update() counts from here.
  void start(float theta0_rad, float thetaf_rad, float tf_s) noexcept {
    theta0_ = theta0_rad;
    thetaf_ = thetaf_rad;
    tf_ = tf_s > 0.0f ? tf_s : 0.0f;
    inv_tf_ = tf_ > 0.0f ? 1.0f / tf_ : 0.0f;
    running_ = true;
  }

  /// Reference at `elapsed_s` into the move; ends the move (holding thetaf) once t >= tf.
  float at(float elapsed_s) noexcept {
    if (!running_) return thetaf_;
    if (elapsed_s >= tf_) {
      running_ = false;
      return thetaf_;
    }
    if (elapsed_s <= 0.0f) return theta0_;
    const float tau = elapsed_s * inv_tf_;
    const float delta = thetaf_ - theta0_;
    if (tau <= 0.5f) return theta0_ + 2.0f * delta * tau * tau;
    const float rest = 1.0f - tau;
    return thetaf_ - 2.0f * delta * rest * rest;
  }

  bool running() const noexcept { return running_; }
  float target_rad() const noexcept { return thetaf_; }

 private:
  float theta0_ = 0.0f, thetaf_ = 0.0f, tf_ = 0.0f, inv_tf_ = 0.0f;
  bool running_ = false;
};

}  // namespace fw

#endif  // FW_CORE_TRAJECTORY_HPP
