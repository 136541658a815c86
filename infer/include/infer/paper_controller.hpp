// infer/paper_controller.hpp — the paper's e-only controller, designed for a candidate bench by
// the control-curve method, as the paper designed its controller on its own rig.
//
// The paper's form: 15 terms on e, linear consequents, weighted average, no rate or integral
// term: a design file with its rate and integral coefficients set to 0. The design for a bench
// is design::design_for_bench (design/bench_design.hpp), the one `bicopter reproduce` flies:
// the curves stay in duty % as the paper drew them, so a candidate's authority is its loop
// gain, and rotor 2's curve compensates the candidate's rotor mismatch.
#ifndef INFER_PAPER_CONTROLLER_HPP
#define INFER_PAPER_CONTROLLER_HPP

#include <memory>

#include "design/design.hpp"
#include "sim/config.hpp"
#include "sim/tsk_controller.hpp"

namespace infer {

/// `d`, which must be in the paper's form: throws bicopter::InputError at the first non-zero
/// rate or integral coefficient (a design with them is another controller, not the paper's).
design::Design paper_form(design::Design d);

/// The controller designed for `bench`; throws std::runtime_error naming the first issue if the
/// model is refused.
std::unique_ptr<sim::TskController> controller_for(const design::Design& paper,
                                                   const sim::SimConfig& bench);

}  // namespace infer

#endif  // INFER_PAPER_CONTROLLER_HPP
