// design/design.hpp — the paper's control-curve method: from a membership layout and a desired
// control curve per rotor to a TSK model whose consequents are computed, not hand-typed.
//
// The realised curve of a one-input TSK with rules "IF e is A_i THEN u = a_i·e + b_i" is
//   u(e) = Σ μ_i(e)·(a_i·e + b_i) / Σ μ_i(e),
// which is linear in the consequents. Two ways to choose them:
//   local          (the paper's manual rule) each rule stands for its stretch of the curve: a
//                  triangle's line passes through the curve at its peak with the curve's mean
//                  slope over its support; a plateau's line joins the curve at its two ends;
//   least_squares  all consequents at once, minimising the RMS gap between the realised and the
//                  designed curve over a uniform grid of the input range (the fitting layer's
//                  linear least squares, fit/linear_least_squares.hpp, with a ridge of 1e-10
//                  towards the local solution so the problem is never singular); hence its gap
//                  is never larger than the local rule's on that grid.
// Rate and integral coefficients, when given, are the same in every rule: they factor out of
// the weighted average as one linear term and do not change the curve.
#ifndef DESIGN_DESIGN_HPP
#define DESIGN_DESIGN_HPP

#include <string>
#include <vector>

#include "design/control_curve.hpp"
#include "sim/key_places.hpp"
#include "sim/tsk_controller.hpp"

namespace design {

enum class FitMethod { Local, LeastSquares };
const char* to_string(FitMethod m) noexcept;

struct RotorDesign {
  ControlCurve curve;
  /// The two-input design's duty added at each ė (x: deg/s); empty in a one-input design.
  ControlCurve rate_curve;
  double rate_pct_per_deg_s = 0.0;      ///< common damping term (0 in the paper's form)
  double integral_pct_per_deg_s = 0.0;  ///< common integral term (0 in the paper's form)
};

struct Design {
  std::string file;
  sim::TskModel header;  ///< name, description, ranges, fallback; the terms carry no consequents
  RotorDesign rotor[2];
  FitMethod fit = FitMethod::LeastSquares;
  double grid_step_deg = 0.01;
  /// A two-input design (design/surface.hpp) has a partition of ė as well: its terms (in deg/s),
  /// the range ė is clamped into and the least-squares grid's step along ė.
  std::vector<sim::TskRule> rate_terms;
  double rate_min_deg_s = -100.0, rate_max_deg_s = 100.0;
  double grid_step_deg_s = 1.0;
  bool two_input() const noexcept { return !rate_terms.empty(); }
  /// Where the designed model's keys were set ("model.rate_filter_s", "rule.0.points_deg"), so a
  /// controller's refusal of the model points at the design file's line.
  sim::KeyPlaces places;
};

/// The gap between a realised and a designed curve on the design grid [duty-%].
struct CurveGap {
  double rms_pct = 0.0;
  double max_pct = 0.0;
  double max_at_deg = 0.0;
};

struct DesignResult {
  sim::TskModel model;  ///< with the chosen fit's consequents
  sim::TskModel local_model;
  sim::TskModel least_squares_model;
  CurveGap gap[2];  ///< of the chosen fit, per rotor
  CurveGap local_gap[2];
  CurveGap least_squares_gap[2];
};

/// Reads a design file (format in docs/design.md). Throws bicopter::InputError (file:line:col).
Design load_design(const std::string& path);
Design load_design_text(const std::string& text, const std::string& name);

/// Computes both fits and returns the chosen one. Throws bicopter::InputError when the layout
/// leaves part of the input range uncovered (no rule would fire there).
DesignResult run_design(const Design& d);

/// The figures of the design (the paper's Figures 8–10) as gnuplot data and script, rendered
/// to PNG and SVG: membership.*, curve_rotor1.*, curve_rotor2.*. Written into `dir` (which
/// must exist, an output under construction); false and a message when gnuplot is missing
/// (data files still there); bicopter::output::ToolError when it fails.
bool write_design_figures(const Design& d, const DesignResult& r, const std::string& dir,
                          std::string& message);

/// u_rotor(e) of a model's error-only part (rate and integral inputs at 0).
double realised(const sim::TskModel& m, int rotor, double error_deg) noexcept;
/// The design grid: input range in steps of grid_step_deg, both ends included.
std::vector<double> design_grid(const Design& d);
CurveGap curve_gap(const sim::TskModel& m, int rotor, const ControlCurve& c,
                   const std::vector<double>& grid);

}  // namespace design

#endif  // DESIGN_DESIGN_HPP
