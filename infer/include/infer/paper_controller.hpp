// infer/paper_controller.hpp — the paper's e-only controller, designed for a candidate bench by
// the control-curve method (design/), as the paper designed its controller on its own rig.
//
// The paper's form: 15 terms on e, linear consequents, weighted average, no rate or integral
// term: a design file with its rate and integral coefficients set to 0. The control-curve
// method itself does not read the plant: the designer draws the curves in duty % and the
// consequents follow from them. What a bench changes is (1) how many µs, hence how much
// torque, one duty % is (command_mapping.authority_us), which the curves keep in duty % as the
// paper drew them, so a candidate's authority is its loop gain and sets where the rotors
// saturate; and (2) the asymmetry of the two rotors, which the paper's surfaces compensate
// ("asymmetric because the rotors differ"): the design file draws rotor 2's curve 5 % steeper
// because rotor 2 is 5 % weaker on the reference bench, so a candidate with rotor 2 at thrust
// ratio r gets rotor 2's curve (about 50 %) scaled by (2 − r)/(2 − r_design), r_design = 0.95.
// Rotor 1's curve, the membership layout and the fit are the design file's.
#ifndef INFER_PAPER_CONTROLLER_HPP
#define INFER_PAPER_CONTROLLER_HPP

#include <memory>

#include "design/design.hpp"
#include "sim/tsk_controller.hpp"

namespace infer {

/// Rotor 2's thrust over rotor 1's on the reference bench (the simulator's defaults), the
/// mismatch the design file's rotor-2 curve was drawn for.
double design_thrust_ratio();

/// `d`, which must be in the paper's form: throws bicopter::InputError at the first non-zero
/// rate or integral coefficient (a design with them is another controller, not the paper's).
design::Design paper_form(design::Design d);

/// The design for a bench whose rotor 2 has `thrust_ratio` of rotor 1's thrust.
design::Design design_for(const design::Design& paper, double thrust_ratio);

/// The designed controller; throws std::runtime_error naming the first issue if the model is
/// refused.
std::unique_ptr<sim::TskController> controller_for(const design::Design& paper,
                                                   double thrust_ratio);

}  // namespace infer

#endif  // INFER_PAPER_CONTROLLER_HPP
