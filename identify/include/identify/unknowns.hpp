// identify/unknowns.hpp — the bench quantities the identification can fit, with their priors.
//
// Each unknown names the bench key it sets, its prior range (built around the start bench),
// the range's source, and whether it is fitted by default. What a log of flight around a trim
// cannot separate is fixed by default, with the reason:
//   * one thrust scale: J·θ'' = L·(F1 − F2) − … is unchanged when J, k, the damping and both
//     thrust curves are scaled together, so rotor 1's thrust curve (a thrust-stand measurement
//     in the start bench) fixes the scale; rotor 2's mismatch at the trim is fitted against it;
//   * each dead zone: with the pulses moving in opposite directions the bar feels the sum of the
//     rotors' thrust slopes over J, so rotor 2's slope (its dead zone, given the mismatch) trades
//     against the inertia; the single-motor test measures where each motor starts;
//   * the accelerometer offset: in the estimate it is a constant, as is rotor 2's thrust offset
//     in the steady angle, so the level calibration fixes it;
//   * bearing and heave damping act alike at one rotor speed: one scale multiplies both, keeping
//     the start bench's ratio.
#ifndef IDENTIFY_UNKNOWNS_HPP
#define IDENTIFY_UNKNOWNS_HPP

#include <functional>
#include <string>
#include <vector>

#include "fit/parameter.hpp"
#include "identify/bench_model.hpp"

namespace identify {

struct Unknown {
  fit::Parameter prior;  ///< name = the key; start = the start bench's value
  std::string unit;
  bool free = true;           ///< fitted unless the user fixes it (or frees a fixed one)
  std::string fixed_because;  ///< for those fixed by default
  /// Sets the value in a bench that starts as a copy of the start bench (in table order: an
  /// unknown may use those before it).
  std::function<void(ModelBench& bench, double value)> apply;
};

/// The unknowns around `start` (its values are the starts; ranges clamped to the simulator's).
/// Rotor 2's thrust is fitted as its mismatch to rotor 1 at `trim_pulse_us` (the log's mean
/// pulse), the one thing about it a flight near the trim measures directly; its gain follows
/// from the mismatch and its dead zone.
std::vector<Unknown> unknowns(const ModelBench& start, double trim_pulse_us);

/// Whether the unknown is the flight's start (FlightStart) rather than the bench's.
bool is_flight_start(const Unknown& unknown);

/// `start` with the values set (one per unknown, in order).
ModelBench apply(const std::vector<Unknown>& unknowns, const ModelBench& start,
                 const std::vector<double>& values);

/// The total viscous damping at the rotor speeds of `pulse_us` [N·m·s/rad]: bearing plus heave.
double viscous_damping_at(const sim::SimConfig& config, const double pulse_us[2]);
/// Rotor 2's static thrust over rotor 1's at one pulse, less one (the mismatch at the trim).
double thrust_mismatch_at(const sim::SimConfig& config, double pulse_us);

}  // namespace identify

#endif  // IDENTIFY_UNKNOWNS_HPP
