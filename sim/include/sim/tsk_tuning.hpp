// sim/tsk_tuning.hpp — the tunable parameters of a TSK controller, applied to its model.
//
// A TSK controller's rules live in its model file, so a tuner that only sets scenario keys
// reaches them through these `controller.tsk.*` keys, each a change of the model's own design:
//   slopes    the control curve of each rotor keeps its value at e = 0 and has its slope scaled
//             by inner_slope_scale for |e| < inner_band_deg, quick_slope_scale for |e| up to
//             quick_band_deg (the paper's quicker-response band), outer_slope_scale beyond;
//   rate      every rule's ė coefficient a_d times rate_scale;
//   integral  every rule's ∫e coefficient a_i times integral_scale;
//   filter    rate_filter_s replaces the model's first-order filter on ė (NaN: the model's);
//   feedforward  feedforward_{stiffness,damping,inertia}_scale scale the three weights of the
//             reference feedforward drawn from the bench's design model (sim/tsk_feedforward.hpp);
//             they set the law, not the model, and 0 (the default) leaves it off.
// The defaults leave the model as it is. Slopes act on one-input rule bases ("if e is T then
// rotor1 is R1 and rotor2 is R2", Linear consequents, one rule per consequent term, a term
// peaking at e = 0): the curve's value at each term's peak is rebuilt outward from e = 0 from
// the model's own differences between neighbouring peaks, each scaled by the mean scale over
// its interval, and the term's own slope a_e by the scale at its peak. For a partition (the
// degrees sum to 1, as in the control-curve designs) the curve between peaks is the line
// between them, so the scaled curve is exactly the model's with its band slopes scaled.
//
// The two-input TSK (`controller.tsk2.*`) draws a surface over e and ė, so its keys are the
// scaling gains of a fuzzy PD controller: error_gain k_e and rate_gain k_d make the model fly
// u(k_e·e, k_d·ė, ∫e) (the premise terms and input ranges divided by the gain, each rule's
// coefficient of that input multiplied by it, which is exact), and integral_scale multiplies
// every rule's ∫e coefficient as above. Like the keys above they change the model, not the law.
#ifndef SIM_TSK_TUNING_HPP
#define SIM_TSK_TUNING_HPP

#include <limits>
#include <string>

#include "bicopter/interop/model.hpp"
#include "sim/issue.hpp"

namespace sim {

struct TskTuning {
  double inner_band_deg = 0.5;
  double quick_band_deg = 1.5;
  double inner_slope_scale = 1.0;
  double quick_slope_scale = 1.0;
  double outer_slope_scale = 1.0;
  double rate_scale = 1.0;
  double integral_scale = 1.0;
  double rate_filter_s = std::numeric_limits<double>::quiet_NaN();  ///< NaN: the model's
  double feedforward_stiffness_scale = 0.0;  ///< on k·r of the design model's inverse
  double feedforward_damping_scale = 0.0;    ///< on (b + τk)·ṙ
  double feedforward_inertia_scale = 0.0;    ///< on (J + τb)·r̈
};

void validate(const TskTuning& t, Issues& issues, const std::string& prefix = "controller.tsk");

struct Tsk2Tuning {
  double error_gain = 1.0;
  double rate_gain = 1.0;
  double integral_scale = 1.0;
};

void validate(const Tsk2Tuning& t, Issues& issues, const std::string& prefix = "controller.tsk2");

/// The model with `t` applied (a copy; the model itself when `t` changes nothing). Issues
/// (keyed by the `prefix` key that needs what the model lacks) when the model cannot take them.
bicopter::interop::Model apply_tuning(const bicopter::interop::Model& model, const TskTuning& t,
                                      Issues& issues, const std::string& prefix = "controller.tsk");
/// The two-input model with `t` applied; issues when a premise term has no points to scale.
bicopter::interop::Model apply_tuning(const bicopter::interop::Model& model, const Tsk2Tuning& t,
                                      Issues& issues,
                                      const std::string& prefix = "controller.tsk2");

}  // namespace sim

#endif  // SIM_TSK_TUNING_HPP
