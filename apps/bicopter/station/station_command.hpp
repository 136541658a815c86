// station/station_command.hpp — `bicopter station`: the ground station in the browser.
//
// A local web server (cpp-httplib) serving one page: live plots of the rig's telemetry
// (a serial port, or the SIL rig on a pseudo-terminal), arming state and failsafes, the
// parameter panel, trajectory launch, recording to CSV, and replay and overlay of trace.csv
// files. It listens on 127.0.0.1 unless told otherwise; commands need the session token it
// prints, and come only from its own page (request_guard.hpp).
#ifndef BICOPTER_STATION_STATION_COMMAND_HPP
#define BICOPTER_STATION_STATION_COMMAND_HPP

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "command.hpp"

namespace bicopter {

struct StationOptions {
  std::vector<std::string> runs;  ///< run directories (holding trace.csv) or CSV files
  std::string port;               ///< serial device; "" → no rig unless --sil
  int baud = 115200;
  bool sil = false;
  std::string sil_program;  ///< "" → station::default_sil_program()
  double sil_speed = 1.0;
  unsigned sil_corrupt = 0;
  std::string listen = "127.0.0.1";
  int http_port = 8470;  ///< 0 → any free port
  std::string record_dir = ".";
};

/// Adds `station` to the program (command.hpp).
Command register_station(CLI::App& parent);

/// Runs until SIGINT/SIGTERM/SIGHUP. Exit code: 0 done; 2 bad input (a run without trace.csv,
/// a recording directory that is not one); 1 the port, the SIL program or the listening socket
/// fails.
int station_command(const StationOptions& options);

}  // namespace bicopter

#endif  // BICOPTER_STATION_STATION_COMMAND_HPP
