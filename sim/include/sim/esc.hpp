// sim/esc.hpp — the controller-to-pulse edge: command window, quantisation, ESC frame hold.
//
// Controllers speak duty-% of a command window (the paper's unit); the window maps it to an ESC
// pulse linearly: pulse = window_low + duty/100·(window_high − window_low), duty clamped to
// [0, 100]. The pulse is quantised to the output timer's resolution and sampled by the ESC once
// per frame (50 Hz servo PWM by default) at a phase that is not synchronised with the controller.
#ifndef SIM_ESC_HPP
#define SIM_ESC_HPP

#include <cmath>
#include <string>

#include "sim/issue.hpp"

namespace sim {

struct CommandWindow {
  double low_us = 1280.0;   ///< pulse at 0 % duty [µs]
  double high_us = 1320.0;  ///< pulse at 100 % duty [µs]
};

struct EscParams {
  double frame_rate_hz = 50.0;     ///< ESC input frame rate, [20, 500]
  double pulse_quantum_us = 1.0;   ///< pulse resolution, [0.01, 10]
  bool random_frame_phase = true;  ///< frame phase uniform in [0, 1) frame per ESC and trial
};

double duty_to_pulse_us(double duty_pct, const CommandWindow& w) noexcept;
inline double quantise_pulse_us(double pulse_us, double quantum_us) noexcept {
  return std::round(pulse_us / quantum_us) * quantum_us;
}

void validate(const CommandWindow& w, Issues& issues, const std::string& prefix = "command_window");
void validate(const EscParams& p, Issues& issues, const std::string& prefix = "esc");

}  // namespace sim

#endif  // SIM_ESC_HPP
