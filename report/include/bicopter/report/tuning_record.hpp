// bicopter/report/tuning_record.hpp — what tuning a controller profile had, read from the header
// `bicopter tune` writes above a tuned profile (docs/tuning.md, "Outputs"), so a comparison can
// say which controllers were tuned, by which spec, on which bench and with what budget.
#ifndef BICOPTER_REPORT_TUNING_RECORD_HPP
#define BICOPTER_REPORT_TUNING_RECORD_HPP

#include <limits>
#include <string>
#include <vector>

namespace bicopter {

struct TuningRecord {
  bool tuned = false;     ///< the profile carries a `bicopter tune` header
  std::string command;    ///< "bicopter tune tuning/pid.toml --out controllers/pid.toml"
  std::string spec;       ///< "tuning/pid.toml, start profile tuning/pid_start.toml"
  std::string spec_file;  ///< "tuning/pid.toml", as the command named it
  std::vector<std::string>
      dropped;            ///< the command's --drop-constraint options ("metric@scenario")
  std::string bench;      ///< "the reference bench" or the bench file
  long bench_line = 1;    ///< the header's bench line (1 when it has none)
  std::string model;      ///< "models/paper_tsk.toml as designed for the bench from ..." when the
                          ///< spec tuned over the model designed for the bench (design_for_bench)
  std::string algorithm;  ///< "GN_CRS2_LM (max_evals 800), then LN_BOBYQA (max_evals 300), seed 1"
  std::string evals;      ///< "844 after the start point (...)"
  std::string cost;       ///< "76.37 → 42.18, all constraints met"
  double tuned_cost = std::numeric_limits<double>::quiet_NaN();  ///< NaN when not tuned
  std::string summary() const;                                   ///< one cell for a table
  /// Whether the tuning ran on `bench_file` ("" = the built-in reference bench). Benches are
  /// told apart by file name, as `reproduce` labels them; the built-in one is "reference".
  bool tuned_on(const std::string& bench_file) const;
};

/// The label of the bench file `bench_file`: its name without extension, "reference" for the
/// built-in bench ("").
std::string bench_label(const std::string& bench_file);

/// The label of the built-in reference bench, whose profiles are controllers/<name>.toml.
extern const char* const kReferenceBenchLabel;

/// The record of `profile` (not tuned when the file is missing or has no such header).
TuningRecord read_tuning_record(const std::string& profile);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_TUNING_RECORD_HPP
