// sim/output.hpp — what a run leaves on disk: trace.csv, metrics.json, manifest.json, plots.
//
// Everything is written into a fresh temporary directory next to the destination and renamed
// into place only when complete, so an interrupted or failed run never leaves half a result.
#ifndef SIM_OUTPUT_HPP
#define SIM_OUTPUT_HPP

#include <string>

#include <nlohmann/json.hpp>

#include "sim/loop.hpp"
#include "sim/metrics.hpp"
#include "sim/montecarlo.hpp"
#include "sim/trace.hpp"

namespace sim {

/// The CSV text of a trace (header names carry the units).
std::string trace_csv(const Trace& t);
/// One metrics object; NaN becomes null.
nlohmann::json metrics_json(const Metrics& m);
/// metrics.json of a single trial: true-angle keys at the top level, the same under "estimate".
nlohmann::json trial_metrics_json(const TrialResult& r, const MetricsWindow& w);
/// metrics.json of a batch: means at the top level, "std", "estimate", "estimate_std", counts.
nlohmann::json batch_metrics_json(const BatchResult& b, const MetricsWindow& w);
/// trials.csv of a batch: trial index, seed, the randomised parameters and every metric.
std::string trials_csv(const BatchResult& b);
/// The gnuplot script that draws angle.*, error.* and commands.* (PNG and SVG) from trace.csv.
std::string gnuplot_script(const std::string& title);

/// Writes files into a temporary directory and moves it to `destination` on commit().
class AtomicDirectory {
 public:
  explicit AtomicDirectory(std::string destination);
  ~AtomicDirectory();  ///< removes the temporary directory unless committed
  AtomicDirectory(const AtomicDirectory&) = delete;
  AtomicDirectory& operator=(const AtomicDirectory&) = delete;

  const std::string& path() const noexcept { return temp_; }
  void write(const std::string& name, const std::string& content) const;  ///< throws on failure
  void commit();  ///< replaces `destination` (if any) with the finished directory

 private:
  std::string destination_, temp_;
  bool committed_ = false;
};

/// Runs gnuplot on plot.gp inside `dir`; false (and a message) when gnuplot is missing or fails.
bool render_plots(const std::string& dir, std::string& message);

}  // namespace sim

#endif  // SIM_OUTPUT_HPP
