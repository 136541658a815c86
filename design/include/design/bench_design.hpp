// design/bench_design.hpp — a control-curve design drawn for one bench, as the paper designed its
// controller on its own rig. `bicopter infer` designs the paper's controller this way for every
// candidate bench and `bicopter reproduce` flies, on each bench, the models designed this way.
//
// The control-curve method does not read the plant: the designer draws duty % against error and
// the consequents follow. What a bench enters into the drawing is the asymmetry of its rotors,
// which the paper's surfaces compensate ("asymmetric because the rotors differ"). The shipped
// design files draw rotor 2 5 % steeper because rotor 2 is 5 % weaker on the reference bench, so
// for a bench whose rotor 2 has thrust ratio r, everything rotor 2 adds to the 50 % base (its
// curve about 50 %, its rate curve, its rate and integral coefficients) is scaled by
// (2 − r)/(2 − r_reference). The curves stay in duty %, as the paper drew them, so the bench's
// command authority is the loop gain. Rotor 1, the membership layout and the fit are the file's.
#ifndef DESIGN_BENCH_DESIGN_HPP
#define DESIGN_BENCH_DESIGN_HPP

#include "design/design.hpp"
#include "sim/config.hpp"

namespace design {

/// Rotor 2's thrust over rotor 1's on the reference bench (the simulator's defaults), the
/// mismatch the shipped design files' rotor-2 curves were drawn for.
double reference_thrust_ratio();

/// Rotor 2's maximum thrust over rotor 1's on `bench`.
double thrust_ratio(const sim::SimConfig& bench);

/// `d` drawn for a bench whose rotor 2 has `thrust_ratio` of rotor 1's thrust.
Design for_thrust_ratio(const Design& d, double thrust_ratio);

/// `d` drawn for `bench` and designed (run_design, or the fit the file names).
DesignResult design_for_bench(const Design& d, const sim::SimConfig& bench);

}  // namespace design

#endif  // DESIGN_BENCH_DESIGN_HPP
