// sim/adaptive_tsk_controller.hpp — the TSK model's law with its consequents adapted on line.
//
// The fixed TSK controller (sim/tsk_controller.hpp) built from the same model, plus one
// differential consequent per rule that the direct adaptive fuzzy law moves inside a box
// (control/adaptive_tsk_law.hpp, docs/adaptive.md). Every trial starts from θ = 0: reset() and
// clone() forget what a trial learned, so Monte Carlo trials stay independent.
#ifndef SIM_ADAPTIVE_TSK_CONTROLLER_HPP
#define SIM_ADAPTIVE_TSK_CONTROLLER_HPP

#include <memory>
#include <string>

#include "bicopter/interop/model.hpp"
#include "control/adaptive_tsk_law.hpp"
#include "sim/controller.hpp"
#include "sim/issue.hpp"
#include "sim/tsk_controller.hpp"

namespace sim {

using AdaptiveParams = control::AdaptiveSettings<double>;
using AdaptiveTskLaw = control::AdaptiveTskLaw<double, TskEngine>;

class AdaptiveTskController final : public LawController<AdaptiveTskController, AdaptiveTskLaw> {
 public:
  /// Builds the model's engine and checks the adaptation; nullptr and issues when either is
  /// unusable.
  static std::unique_ptr<AdaptiveTskController> create(const bicopter::interop::Model& model,
                                                       const AdaptiveParams& adaptation,
                                                       Issues& issues);
  const char* name() const noexcept override { return "adaptive_tsk"; }
  std::unique_ptr<Controller> clone() const override;
  /// The fixed law's engine and settings, and the adaptation (what a firmware cycle needs).
  const TskEngine& engine() const noexcept { return law_.engine(); }
  const control::TskSettings<double>& settings() const noexcept {
    return law_.fixed_law().settings();
  }
  const AdaptiveTskLaw::Adaptation& adaptation() const noexcept { return law_.adaptation(); }

 private:
  AdaptiveTskController() = default;
};

void validate(const AdaptiveParams& p, Issues& issues,
              const std::string& prefix = "controller.adaptive");

}  // namespace sim

#endif  // SIM_ADAPTIVE_TSK_CONTROLLER_HPP
