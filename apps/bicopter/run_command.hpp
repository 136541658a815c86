// run_command.hpp — `bicopter run`: one scenario or a Monte Carlo batch, written atomically.
#ifndef BICOPTER_RUN_COMMAND_HPP
#define BICOPTER_RUN_COMMAND_HPP

#include <string>
#include <vector>

#include "command.hpp"

struct RunOptions {
  std::string scenario;
  std::string bench;                  ///< bench file ("" = the reference bench)
  std::vector<std::string> profiles;  ///< controller profiles, applied before the overrides
  std::vector<std::string> overrides;
  std::string out_dir;  ///< "" → runs/<scenario name>
  int threads = -1;     ///< −1: the scenario's montecarlo.threads
  int trial = -1;       ///< ≥ 0: fly that trial's drawn rig alone, the controller built for it
  bool plots = true;
  bool quiet = false;
};

Command register_run(CLI::App& parent);

/// Returns the process exit code (0 ok, 2 bad input, 1 internal failure).
int run_command(const RunOptions& options);

#endif  // BICOPTER_RUN_COMMAND_HPP
