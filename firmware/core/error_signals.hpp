// core/error_signals.hpp — e, a filtered ė and an anti-windup ∫e for the TSK consequents.
//
// The same definitions as the simulator's sim/error_signals.hpp (so SIL and simulation agree):
// ė is the backward difference of e through a first-order filter (rate_filter_s = 0: raw), ∫e
// is a rectangle sum clamped to ±limit, advanced only when the caller allows it (not while an
// output saturates, not outside the integral band).
#ifndef FW_CORE_ERROR_SIGNALS_HPP
#define FW_CORE_ERROR_SIGNALS_HPP

namespace fw {

struct ErrorSignals {
  float error = 0.0f;     // deg
  float rate = 0.0f;      // deg/s
  float integral = 0.0f;  // deg·s

  void update(float e_deg, float dt_s, float rate_filter_s, float integral_limit,
              bool integrate) noexcept {
    if (has_previous_) {
      const float raw = (e_deg - error) / dt_s;
      const float a = dt_s / (rate_filter_s + dt_s);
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

}  // namespace fw

#endif  // FW_CORE_ERROR_SIGNALS_HPP
