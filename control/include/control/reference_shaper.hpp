// control/reference_shaper.hpp — the command shaper of a two-degree-of-freedom loop: the law is
// given a reference it can follow within its authority, not a step it can only answer bang-bang.
//
// The discrete-time minimum-time second-order filter of Zanasi, Guarino Lo Bianco & Tonielli,
// "Nonlinear filters for the generation of smooth trajectories", Automatica 36(3), 2000, §4:
// q follows the raw reference r with |q̈| ≤ U and |q̇| ≤ V (V = 0: no rate bound). Per sample
// (T the period, ṙ_k = (r_k − r_{k−1})/T):
//   e = q − r, ė = q̇ − ṙ,  z = (e/T + ė/2)/(T·U),  ż = ė/(T·U)
//   m = ⌊(1 + √(1 + 8|z|))/2⌋  (the largest m with m(m−1)/2 ≤ |z|)
//   σ = ż + z/m + (m − 1)/2 · sgn z
//   u = −U · sat(σ) · [q̇·sgn σ + V − T·U ≥ 0]   (no push past the rate bound)
//   q̇ ← q̇ + T·u,  q ← q + T/2 · (q̇_old + q̇)
// so a step becomes the time-optimal move: full acceleration, full braking, no overshoot.
//
// A reference the filter can follow exactly passes unchanged: when r_k is reachable from q in one
// period within the limits, |(r_k − q)/T| ≤ V and |((r_k − q)/T − q̇)/T| ≤ U, and arrives at the
// reference's own rate (within one period's U·T, so that it can stay on it), the output is r_k
// itself, bit for bit: a trajectory within the limits, once on it, is not touched (on it,
// q = r_{k−1} and the two rates are the same expression). The laws read ṙ and r̈ as
// backward differences of the reference they are given, so they see the shaped rate and
// acceleration. U = 0 turns the shaper off (the output is the input). A non-finite reference or
// period passes through and leaves the state where it was (the law holds on it).
#ifndef CONTROL_REFERENCE_SHAPER_HPP
#define CONTROL_REFERENCE_SHAPER_HPP

#include <cmath>

#include "control/units.hpp"
#include "tsk/wide.hpp"  // TSK_NOINLINE

namespace control {

template <typename T>
class ReferenceShaper {
 public:
  /// U [unit/s²] (0: off) and V [unit/s] (0: no rate bound), in the reference's unit.
  void set_limits(T max_rate, T max_accel) noexcept {
    max_rate_ = max_rate > T(0) ? max_rate : T(0);
    max_accel_ = max_accel > T(0) ? max_accel : T(0);
  }
  bool enabled() const noexcept { return max_accel_ > T(0); }
  /// The next sample starts the shaper on the reference, at rest.
  void reset() noexcept { started_ = false; }

  /// The shaped reference this period.
  T next(T r, T dt_s) noexcept { return enabled() ? shape(r, dt_s) : r; }

  T rate() const noexcept { return rate_; }    ///< q̇ after the last sample
  T accel() const noexcept { return accel_; }  ///< q̈ over the last sample

 private:
  // Out of line, so that a cycle with the shaper off pays only the test above.
  TSK_NOINLINE T shape(T r, T dt_s) noexcept {
    if (!finite(r) || !(dt_s > T(0))) return r;
    if (!started_) {
      q_ = previous_r_ = r;
      rate_ = accel_ = T(0);
      started_ = true;
      return r;
    }
    const T reference_rate = (r - previous_r_) / dt_s;
    previous_r_ = r;
    const T direct_rate = (r - q_) / dt_s;
    const T direct_accel = (direct_rate - rate_) / dt_s;
    if (finite(direct_accel) && magnitude(direct_accel) <= max_accel_ &&
        (max_rate_ == T(0) || magnitude(direct_rate) <= max_rate_) &&
        magnitude(direct_rate - reference_rate) <= dt_s * max_accel_) {
      q_ = r;  // on the reference: pass it exactly
      rate_ = direct_rate;
      accel_ = direct_accel;
      return r;
    }
    const T tu = dt_s * max_accel_;
    const T e = q_ - r;
    const T de = rate_ - reference_rate;
    const T z = (e / dt_s + de / T(2)) / tu;
    const T dz = de / tu;
    const T m = triangular_root(magnitude(z));
    const T sign_z = z < T(0) ? T(-1) : T(1);
    const T sigma = dz + z / m + (m - T(1)) / T(2) * sign_z;
    const T sign_sigma = sigma < T(0) ? T(-1) : T(1);
    T u = -max_accel_ * clamp(sigma, T(-1), T(1));
    if (max_rate_ > T(0) && rate_ * sign_sigma + max_rate_ - tu < T(0)) u = T(0);
    if (!finite(u)) return q_;  // an overflowing reference: hold where the shaper is
    const T old_rate = rate_;
    rate_ += dt_s * u;
    q_ += dt_s / T(2) * (old_rate + rate_);
    accel_ = u;
    return q_;
  }

  static constexpr T magnitude(T x) noexcept { return x < T(0) ? -x : x; }
  /// The largest integer m ≥ 1 with m(m − 1)/2 ≤ x: ⌊(1 + √(1 + 8x))/2⌋, corrected by one
  /// either way for the root's rounding; x is capped at 10¹² (m ≈ 1.4·10⁶), far past any |z| of
  /// a bounded move, so the conversion is always defined.
  static T triangular_root(T x) noexcept {
    const T capped = x < T(1e12) ? x : T(1e12);
    const T root = std::sqrt(T(1) + T(8) * capped);
    T m = static_cast<T>(static_cast<long>((T(1) + root) / T(2)));
    if (m > T(1) && m * (m - T(1)) / T(2) > capped) m -= T(1);
    if ((m + T(1)) * m / T(2) <= capped) m += T(1);
    return m;
  }

  T max_rate_ = T(0), max_accel_ = T(0);
  T q_ = T(0), rate_ = T(0), accel_ = T(0), previous_r_ = T(0);
  bool started_ = false;
};

}  // namespace control

#endif  // CONTROL_REFERENCE_SHAPER_HPP
