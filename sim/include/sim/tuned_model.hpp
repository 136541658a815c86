// sim/tuned_model.hpp — the model a scenario's TSK controller flies, its tuning applied.
#ifndef SIM_TUNED_MODEL_HPP
#define SIM_TUNED_MODEL_HPP

#include "bicopter/interop/model.hpp"
#include "sim/scenario.hpp"

namespace sim {

/// The model the TSK-family controllers of `s` fly: s.model with the scenario's tuning applied
/// (controller.tsk, or controller.tsk2 for the two-input TSK; sim/tsk_tuning.hpp). Throws
/// InputError at the tuning keys when the model cannot take them. make_controller() builds them
/// from it, and `bicopter firmware` writes it as the firmware's model.
bicopter::interop::Model tuned_model(const Scenario& s);

}  // namespace sim

#endif  // SIM_TUNED_MODEL_HPP
