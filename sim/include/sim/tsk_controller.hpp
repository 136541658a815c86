// sim/tsk_controller.hpp — the first controller: a TSK rule base on the tsk library.
//
// Premises on the error e = r − θ̂ [deg] only (the paper's one-input structure: one term per
// rule, an ordered partition). Each rule's consequent for rotor j is first order,
//   u_j = offset + a_e·e + a_d·ė + a_i·∫e        [duty-%]
// where the paper's design uses a_d = a_i = 0; the extra inputs let an initial hand design add
// damping and remove the gravity offset. Inference: tsk::Engine, weighted average; the law
// (signals, anti-windup, clamping, fallback) is control/tsk_law.hpp's, the firmware's too.
//
// The controller runs the one desktop model type, bicopter::interop::Model (sim/fuzzy_model.hpp
// maps a TskModel onto it): any FLL, FIS or TOML model of at most three inputs (e, ė, ∫e in
// that order) and two outputs (rotor 1, rotor 2 duty-%) that the engine holds.
#ifndef SIM_TSK_CONTROLLER_HPP
#define SIM_TSK_CONTROLLER_HPP

#include <memory>
#include <string>
#include <vector>

#include "bicopter/interop/model.hpp"
#include "control/tsk_law.hpp"
#include "sim/controller.hpp"
#include "sim/issue.hpp"
#include "tsk.hpp"

namespace sim {

struct TskRule {
  std::string name;
  tsk::Term<double> term;  ///< membership of e, in degrees
  /// [rotor][0] offset %, [1] % per deg, [2] % per deg/s, [3] % per deg·s
  double consequent[2][4] = {};
};

struct TskModel {
  std::string name;
  std::string description;
  double input_min_deg = -30.0;  ///< e is clamped into [min, max] before inference
  double input_max_deg = 30.0;
  double rate_filter_s = 0.0;
  double integral_limit_deg_s = 20.0;
  double integral_band_deg = 1e9;  ///< ∫e accumulates only while |e| < band (bench practice)
  double fallback_duty_pct[2] = {50.0, 50.0};
  std::vector<TskRule> rules;
};

constexpr std::size_t kMaxTskRules = 31;
using TskEngine = tsk::Engine<double, 3, 2, kMaxTskRules, kMaxTskRules>;

/// The engine the controller runs for `model`: inputs e [deg] (clamped into the first input's
/// Range), ė, ∫e; outputs rotor 1, rotor 2 duty-%. False and issues when the model is unusable.
bool build_tsk_engine(const bicopter::interop::Model& model, TskEngine& engine, Issues& issues);

class TskController final
    : public LawController<TskController, control::TskLaw<double, TskEngine>> {
 public:
  /// Builds and validates the engine; nullptr and issues when the model is unusable.
  static std::unique_ptr<TskController> create(const bicopter::interop::Model& model,
                                               Issues& issues);
  /// The TOML model through the same path (to_fuzzy_model).
  static std::unique_ptr<TskController> create(const TskModel& model, Issues& issues);
  const char* name() const noexcept override { return "tsk"; }
  std::unique_ptr<Controller> clone() const override;
  /// The built engine and the law's settings (what a firmware cycle flying this model needs).
  const TskEngine& engine() const noexcept { return law_.engine(); }
  const control::TskSettings<double>& settings() const noexcept { return law_.settings(); }
  /// The reference feedforward's weights (sim/tsk_feedforward.hpp); 0, the default, is off.
  void set_feedforward(const double (&w)[3]) noexcept { law_.set_feedforward(w); }

 private:
  TskController() = default;
};

}  // namespace sim

#endif  // SIM_TSK_CONTROLLER_HPP
