// sim/error_signals.hpp — e, a filtered ė and an anti-windup ∫e, shared by the controllers.
#ifndef SIM_ERROR_SIGNALS_HPP
#define SIM_ERROR_SIGNALS_HPP

namespace sim {

struct ErrorSignals {
  double error = 0.0;     ///< deg
  double rate = 0.0;      ///< deg/s, backward difference through a first-order filter
  double integral = 0.0;  ///< deg·s, clamped to ±integral_limit

  /// Advances with a new error sample; rate_filter_s = 0 gives the raw backward difference.
  void update(double e_deg, double dt_s, double rate_filter_s, double integral_limit,
              bool integrate) noexcept {
    if (has_previous_) {
      const double raw = (e_deg - error) / dt_s;
      const double a = dt_s / (rate_filter_s + dt_s);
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

}  // namespace sim

#endif  // SIM_ERROR_SIGNALS_HPP
