// control/error_signals.hpp — e, a filtered ė and a bounded ∫e, the inputs of the laws.
//
// ė is the backward difference of e through a first-order filter (rate_filter_s = 0: raw); ∫e
// is a rectangle sum clamped to ±limit, advanced only when the caller allows it (not while an
// output saturates, not outside an integral band).
#ifndef CONTROL_ERROR_SIGNALS_HPP
#define CONTROL_ERROR_SIGNALS_HPP

namespace control {

template <typename T>
struct ErrorSignals {
  T error = T(0);     ///< deg
  T rate = T(0);      ///< deg/s
  T integral = T(0);  ///< deg·s, within ±integral_limit

  /// Advances with a new error sample.
  void update(T e_deg, T dt_s, T rate_filter_s, T integral_limit, bool integrate) noexcept {
    if (has_previous_) {
      const T raw = (e_deg - error) / dt_s;
      const T a = dt_s / (rate_filter_s + dt_s);
      rate += a * (raw - rate);
    }
    has_previous_ = true;
    error = e_deg;
    if (integrate) {
      integral += e_deg * dt_s;
      if (integral > integral_limit) integral = integral_limit;
      if (integral < -integral_limit) integral = -integral_limit;
    }
  }
  void reset() noexcept { *this = ErrorSignals{}; }

 private:
  bool has_previous_ = false;
};

}  // namespace control

#endif  // CONTROL_ERROR_SIGNALS_HPP
