// sim/tsk_feedforward.hpp — the TSK's reference feedforward weights, by inverting the bench's
// design model.
//
// The design model (sim/linear_design.hpp, at the mapping's base pulses) is
//   J θ'' + b θ' + k θ = G·u_f,   τ u_f' + u_f = u   (u [µs] the differential pulse),
// and a differential duty f [%] on the two rotors (rotor 1 +f, rotor 2 −f) is u = f/s µs with s
// the mapping's % per µs. Inverting it along the reference (model inversion, the feedforward of
// a two-degree-of-freedom design: Åström & Murray, "Feedback Systems", 2nd ed., 2021, §8.5) gives
//   f = (s/G)·(π/180)·[k·r + (b + τk)·ṙ + (J + τb)·r̈]      (r in degrees; τ's jerk term J·τ·r⃛
//                                                           is dropped: a parabolic move's r̈ is
//                                                           piecewise constant)
// with τ = 0 when the design leaves the rotor lag out. controller.tsk.feedforward_*_scale
// multiplies each of the three weights (0, the default, switches it off; 1 is the inverse).
#ifndef SIM_TSK_FEEDFORWARD_HPP
#define SIM_TSK_FEEDFORWARD_HPP

#include "sim/config.hpp"

namespace sim {

struct DesignPlant;

/// The inverse's weights in differential pulse (µs/deg, µs/(deg/s), µs/(deg/s²)), unscaled:
/// the observer-based laws' feedforward.
void inverse_feedforward_us(const DesignPlant& plant, double (&w)[3]) noexcept;
/// The same in differential duty (%/deg, %/(deg/s), %/(deg/s²)) under `mapping`: the TSK's.
void inverse_feedforward(const DesignPlant& plant, const CommandMapping& mapping,
                         double (&w)[3]) noexcept;

/// The weights a TSK controller of `c` flies: the inverse of its nominal design model (the
/// bench's, or controller.design.*) times controller.tsk's scales; all 0 when the scales are.
void tsk_feedforward(const SimConfig& c, double (&w)[3]);

}  // namespace sim

#endif  // SIM_TSK_FEEDFORWARD_HPP
