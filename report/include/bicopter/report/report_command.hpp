// bicopter/report/report_command.hpp — `bicopter reproduce` (the paper's experiments, one report)
// and `bicopter compare` (every controller on the same experiments), both written atomically.
#ifndef BICOPTER_REPORT_REPORT_COMMAND_HPP
#define BICOPTER_REPORT_REPORT_COMMAND_HPP

#include <string>
#include <vector>

namespace bicopter {

/// The controllers `reproduce` runs when --controller is not given (relative to --root): the
/// paper's controller as the paper describes it, and the project's improved TSK.
extern const char* const kReproduceControllers[2];
/// The TSK controller compare's sentences are about (relative to --root): the project's
/// improved TSK.
extern const char* const kDefaultReportController;

struct ReportOptions {
  std::string out_dir;                   ///< "" → the command's default
  std::vector<std::string> controllers;  ///< profiles; empty = the command's default
  std::vector<std::string> experiments;  ///< suite ids; empty = all
  std::string root = ".";                ///< where scenarios/, controllers/, benches/, data/ are
  std::string bench;                     ///< compare: bench file ("" = the reference bench)
  std::vector<std::string> benches;      ///< reproduce: bench files; empty = ROOT/benches/*.toml
  std::string paper_data;                ///< "" → <root>/data/paper_results.toml
  int threads = 0;                       ///< Monte Carlo threads (0 = all cores)
  bool plots = true;                     ///< gnuplot figures in each run directory
  bool quiet = false;
};

/// Exit codes: 0 ok, 2 bad input (nothing written), 1 internal failure (nothing written).
int reproduce_command(const ReportOptions& options);
int compare_command(const ReportOptions& options);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_REPORT_COMMAND_HPP
