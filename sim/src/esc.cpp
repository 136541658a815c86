#include "sim/esc.hpp"

#include <algorithm>

namespace sim {

double duty_to_pulse_us(double duty_pct, const CommandWindow& w) noexcept {
  const double d = std::isfinite(duty_pct) ? std::clamp(duty_pct, 0.0, 100.0) : 0.0;
  return w.low_us + d * 0.01 * (w.high_us - w.low_us);
}

void validate(const CommandWindow& w, Issues& issues, const std::string& prefix) {
  check_range(issues, prefix + ".low_us", w.low_us, 1000.0, 2000.0, "µs");
  check_range(issues, prefix + ".high_us", w.high_us, 1000.0, 2000.0, "µs");
  if (!(w.high_us > w.low_us)) {
    issues.push_back({prefix + ".high_us", "must be greater than " + prefix + ".low_us"});
  }
}

void validate(const EscParams& p, Issues& issues, const std::string& prefix) {
  check_range(issues, prefix + ".frame_rate_hz", p.frame_rate_hz, 20.0, 500.0, "Hz");
  check_range(issues, prefix + ".pulse_quantum_us", p.pulse_quantum_us, 0.01, 10.0, "µs");
}

}  // namespace sim
