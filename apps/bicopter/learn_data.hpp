// learn_data.hpp — the (input, command) samples `bicopter learn` fits, from a recorded flight.
//
// Two recordings are read, told apart by their header:
//   trace.csv of `bicopter run` (any controller): e = error_est_deg (what the controller saw),
//     ė and ∫e the controller's own (ctrl_error_rate_deg_s, ctrl_error_integral_deg_s), the
//     commands duty1_pct, duty2_pct; rows where the forced-rotor disturbance overrode the
//     controller are left out;
//   the telemetry CSV of `bicopter rig --csv` or the station: the armed flight of
//     flight_log_csv.hpp, e = ref_deg − theta_est_deg, the commands u1_pct, u2_pct less an
//     identification manoeuvre's excitation (the law's own command).
// A telemetry log holds no ė and ∫e: they are formed from e as the TSK controller forms them
// with the model defaults (the learned model flies with them): ė the backward difference over
// the control period, ∫e the rectangle sum clamped to ±20 deg·s, held while a command saturates.
#ifndef BICOPTER_LEARN_DATA_HPP
#define BICOPTER_LEARN_DATA_HPP

#include <string>
#include <vector>

namespace bicopter {

struct CommandRecording {
  std::string source, kind;  ///< the file; "trace" or "telemetry"
  double period_s = 0.02;
  std::vector<long> line;  ///< of each sample in the file
  std::vector<double> e_deg, de_deg_s, ie_deg_s;
  std::vector<double> duty_pct[2];
  std::size_t size() const noexcept { return line.size(); }
};

/// Throws bicopter::InputError (file:line:col) for an unreadable file, a header of neither
/// kind, a missing column or a malformed number.
CommandRecording read_command_recording(const std::string& path);

}  // namespace bicopter

#endif  // BICOPTER_LEARN_DATA_HPP
