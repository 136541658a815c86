// sim/tsk2_controller.hpp — the two-input TSK (control/tsk2_law.hpp) as a simulator controller.
//
// The model is any bicopter::interop::Model (FLL, FIS; `bicopter design` writes one from a
// control surface) with inputs e [deg], de [deg/s] and optionally ie [deg·s], two outputs
// (rotor 1, rotor 2 duty-%) and rules "if e is A and de is B then ..." only: a grid over the two
// premise inputs. Both premise inputs are clamped into their Range. The signal settings, which
// FLL and FIS cannot hold, come from the profile ([controller.tsk2]), key for key the
// firmware's t2_* parameters.
#ifndef SIM_TSK2_CONTROLLER_HPP
#define SIM_TSK2_CONTROLLER_HPP

#include <memory>
#include <string>

#include "bicopter/interop/model.hpp"
#include "control/tsk2_law.hpp"
#include "sim/controller.hpp"
#include "sim/issue.hpp"

namespace sim {

using Tsk2Engine = control::Tsk2Engine<double>;

/// The signals of the two-input TSK (the law's control::TskSettings without the fallback,
/// which is the model's).
struct Tsk2Params {
  double rate_filter_s = 0.0;
  double integral_limit_deg_s = 20.0;
  double integral_band_deg = 1e9;
};

/// The engine for `model` (built as a general engine, compiled into the grid fast path); false
/// and issues when it is not a grid over two ordered partitions of e and de or does not fit.
bool build_tsk2_engine(const bicopter::interop::Model& model, Tsk2Engine& engine, Issues& issues);

void validate(const Tsk2Params& p, Issues& issues, const std::string& prefix = "controller.tsk2");

class Tsk2Controller final : public LawController<Tsk2Controller, control::Tsk2Law<double>> {
 public:
  /// Builds and validates the engine; nullptr and issues when the model or a setting is unusable.
  static std::unique_ptr<Tsk2Controller> create(const bicopter::interop::Model& model,
                                                const Tsk2Params& params, Issues& issues);
  const char* name() const noexcept override { return "tsk2"; }
  std::unique_ptr<Controller> clone() const override;
  /// The built engine and the law's settings (what a firmware cycle flying this model needs).
  const Tsk2Engine& engine() const noexcept { return law_.engine(); }
  const control::TskSettings<double>& settings() const noexcept { return law_.settings(); }

 private:
  Tsk2Controller() = default;
};

}  // namespace sim

#endif  // SIM_TSK2_CONTROLLER_HPP
