// sim/fuzzy_model.hpp — the simulator's TSK models as the one desktop model type.
//
// The simulator runs any bicopter::interop::Model its engine holds: inputs e [deg], then ė
// [deg/s] and ∫e [deg·s] when the model has them (in that order, at most three), and two outputs,
// the duty of rotor 1 and rotor 2 [%]. A TOML model (models/*.toml, sim::TskModel) maps onto it
// losslessly:
//   input  e:  Range = input_range_deg, one term per [[rule]] (the controller always clamps e
//          into the first input's Range, as the firmware does; no LockRange needed);
//   inputs de, ie: no terms (they appear in consequents only), Range informative, not locked;
//   outputs rotor1, rotor2: Range [0, 100], Default = fallback_duty_pct unless it is 50 (the
//          controller's fallback for outputs without one), one Linear term per rule named as
//          the rule, coefficients [a_e, a_d, a_i, offset];
//   rules: "if e is <rule> then rotor1 is <rule> and rotor2 is <rule>";
//   rate_filter_s, integral_limit_deg_s, integral_band_deg: Model::signals.
#ifndef SIM_FUZZY_MODEL_HPP
#define SIM_FUZZY_MODEL_HPP

#include <string>

#include "bicopter/interop/model.hpp"
#include "sim/key_places.hpp"
#include "sim/tsk_controller.hpp"

namespace sim {

/// A model term as the one model type's: open shoulders become trapezoids with an infinite end.
bicopter::interop::Term fuzzy_term(const std::string& name, const tsk::Term<double>& t);

/// The TOML model as the one model type (lossless; see the mapping above).
bicopter::interop::Model to_fuzzy_model(const TskModel& m);

/// Reads a model by its extension: .fll, .fis (interop readers) or TOML (anything else).
/// Throws InputError with file:line:col diagnostics. `places`, if given, receives where each key
/// of a TOML model was set (FLL and FIS models record none).
bicopter::interop::Model load_fuzzy_model(const std::string& path, KeyPlaces* places = nullptr);

}  // namespace sim

#endif  // SIM_FUZZY_MODEL_HPP
