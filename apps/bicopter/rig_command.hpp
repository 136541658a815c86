// rig_command.hpp — `bicopter rig`: the ground station of the rig firmware over a serial port.
//
// Decodes the firmware's telemetry frames with the firmware's own link codec (bicopter::link),
// logs them to CSV (written to a temporary file, renamed when the session ends), shows a live
// status line, sends command lines framed with the link's CRC-8 (from --send and from stdin),
// keeps the link alive with a `ping` heartbeat (the firmware's link-timeout failsafe cuts the
// motors during a trajectory without one), and counts every malformed or corrupted frame.
#ifndef BICOPTER_RIG_COMMAND_HPP
#define BICOPTER_RIG_COMMAND_HPP

#include <string>
#include <vector>
#include "command.hpp"

namespace bicopter {

struct RigOptions {
  std::string port;
  int baud = 115200;
  std::string csv;                ///< "" → no log
  std::vector<std::string> send;  ///< command bodies, in order
  double interval_s = 1.0;        ///< between --send commands (the first: at the first frame)
  double heartbeat_s = 0.2;       ///< `ping` period once telemetry flows; 0 → none
  double duration_s = 0.0;        ///< 0 → until Ctrl-C/SIGTERM or the port closes
  bool quiet = false;
};

Command register_rig(CLI::App& parent);

/// Runs the session. Exit code: 0 done, 1 the port cannot be opened or fails, 2 bad input.
int rig_command(const RigOptions& options);

}  // namespace bicopter

#endif  // BICOPTER_RIG_COMMAND_HPP
