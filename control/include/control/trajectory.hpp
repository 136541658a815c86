// control/trajectory.hpp — the reference's move shapes, and one move at a time (docs/plant.md §9).
//
// With Δ = θf − θ0 and τ = t/tf from the move's start:
//   parabolic (the paper's): θ0 + 2Δτ² for τ ≤ ½, θf − 2Δ(1 − τ)² for τ > ½
//                            (peak velocity 2Δ/tf at tf/2, |θ''| = 4Δ/tf²)
//   cubic (smooth start and stop): θ0 + Δ(3τ² − 2τ³)  (peak velocity 1.5Δ/tf at tf/2)
//   step: θf from the start on (duration ignored)
// shape_position/shape_velocity give one normalised move (Δ = 1, tf = 1); the simulator's
// Trajectory strings moves together, the firmware runs one Move at a time.
#ifndef CONTROL_TRAJECTORY_HPP
#define CONTROL_TRAJECTORY_HPP

namespace control {

enum class MoveShape { Parabolic, Cubic, Step };

template <typename T>
constexpr T shape_position(MoveShape s, T tau) noexcept {
  if (tau <= T(0)) return s == MoveShape::Step && tau == T(0) ? T(1) : T(0);
  if (tau >= T(1) || s == MoveShape::Step) return T(1);
  if (s == MoveShape::Cubic) return tau * tau * (T(3) - T(2) * tau);
  if (tau <= T(0.5)) return T(2) * tau * tau;
  const T r = T(1) - tau;
  return T(1) - T(2) * r * r;
}

template <typename T>
constexpr T shape_velocity(MoveShape s, T tau) noexcept {
  if (tau <= T(0) || tau >= T(1) || s == MoveShape::Step) return T(0);
  if (s == MoveShape::Cubic) return T(6) * tau * (T(1) - tau);
  return tau <= T(0.5) ? T(4) * tau : T(4) * (T(1) - tau);
}

/// Where a move from `from` to `to` of `duration_s` stands `elapsed_s` after its start.
template <typename T>
constexpr T move_position(MoveShape s, T from, T to, T duration_s, T elapsed_s) noexcept {
  const T tau = s == MoveShape::Step ? T(1) : elapsed_s / duration_s;
  return from + (to - from) * shape_position(s, tau);
}

/// One parabolic move at a time, or a hold: the firmware's reference. Time counts in loop
/// cycles, so a long move does not accumulate rounding in its clock.
template <typename T>
class Move {
 public:
  /// Holds `theta_rad` from now on (no move running).
  void hold(T theta_rad) noexcept {
    from_ = to_ = theta_rad;
    running_ = false;
  }
  /// Starts a move; tf = 0 is a step. The next at() is its first sample (elapsed 0).
  void start(T from_rad, T to_rad, T tf_s) noexcept {
    from_ = from_rad;
    to_ = to_rad;
    tf_ = tf_s > T(0) ? tf_s : T(0);
    cycles_ = 0;
    running_ = true;
  }
  /// The reference this cycle, then one period on. Once t ≥ tf the move ends and the reference
  /// holds where the shape ends, θ0 + Δ·1 (the simulator's value, which may differ from θf in
  /// the last bit).
  T next(T dt_s) noexcept {
    if (!running_) return to_;
    const T elapsed = static_cast<T>(cycles_) * dt_s;
    const MoveShape shape = tf_ > T(0) ? MoveShape::Parabolic : MoveShape::Step;  // tf = 0: step
    const T r = move_position(shape, from_, to_, tf_, elapsed);
    if (!(elapsed < tf_)) {
      running_ = false;
      to_ = r;
      return r;
    }
    ++cycles_;
    return r;
  }
  bool running() const noexcept { return running_; }
  T target_rad() const noexcept { return to_; }

 private:
  T from_ = T(0), to_ = T(0), tf_ = T(0);
  unsigned long cycles_ = 0;
  bool running_ = false;
};

}  // namespace control

#endif  // CONTROL_TRAJECTORY_HPP
