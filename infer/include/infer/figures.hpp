// infer/figures.hpp — the paper's reported figures as the inference uses them: which experiment
// and metric, calibration or validation, and the same figure simulated on a candidate bench.
//
// Every figure is compared like with like: the paper's numbers are its MPU6050 readings, so the
// simulated figure is the metric on the estimate θ̂ (sim::TrialResult::estimate), never on the
// true angle. The split is fixed (docs/infer.md): calibration on tracking tests 1, 3 and 5 and
// the rotor-1-high forced run; validation on tests 2 and 4, the 10° step, the rotor-2-high and
// alternating runs and the 50 repeated steps. Every metric the paper gives for those
// experiments is used, except the tracking cases' "settling time 1.7 s", which is the move's
// duration t_f (docs/paper.md §7), not a settling time; the step's "stabilised within 1.5 s" is
// an upper bound on the 5 % settling time: the paper gives no band, and its own steady error of
// 0.25° on that 10° step (2.5 %) would keep a 2 % band from ever being entered. The forced runs are
// taken in one reading (override or additive); the other reading's runs are simulated and shown,
// not fitted.
//
// Residual of a figure: (got − target)/target, for a bound max(0, got − target)/target. A figure
// is within its tolerance when |residual| ≤ 10 % (calibration) or 20 % (validation), or within
// the paper's own spread where it gives one (the 50 steps' ±0.055°).
#ifndef INFER_FIGURES_HPP
#define INFER_FIGURES_HPP

#include <string>
#include <vector>

#include "bicopter/report/paper_results.hpp"

namespace infer {

enum class Role { Calibration, Validation, Shown };
const char* to_string(Role r) noexcept;

enum class ForcedReading { Override, Additive };
const char* to_string(ForcedReading r) noexcept;

struct Figure {
  std::string experiment;  ///< scenario id, e.g. "track_10", "robust_rotor1_high_additive"
  std::string metric;      ///< metrics.json key the paper's number is filed under
  std::string simulated;   ///< the metric compared with it (settling: the 5 % band)
  Role role = Role::Calibration;
  bool upper_bound = false;  ///< the paper gives "at most" (settling within 1.5 s)
  double target = 0.0;
  double target_spread = 0.0;  ///< the paper's std (0 when it gives none)
  std::string source;          ///< where the paper prints it
  double got = 0.0;            ///< on the estimate (a batch: the trials' mean)
  double got_spread = 0.0;     ///< a batch's std over its trials (0 for one trial)

  double residual() const noexcept;   ///< relative; 10 when `got` is not finite
  double tolerance() const noexcept;  ///< relative
  bool within() const noexcept;
};

/// The figures of the split, in report order, with the targets of `paper` (got = 0). A forced
/// run's id is the reading's (the additive twin, "<id>_additive", for the additive reading).
/// Throws std::invalid_argument if `paper` lacks a figure the split needs.
std::vector<Figure> paper_figures(const bicopter::PaperResults& paper, ForcedReading reading);

/// The experiments the figures come from, each once, in first-use order.
std::vector<std::string> experiments_of(const std::vector<Figure>& figures);

}  // namespace infer

#endif  // INFER_FIGURES_HPP
