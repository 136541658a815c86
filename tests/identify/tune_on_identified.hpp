// tune_on_identified.hpp — does a controller tuned on an identified bench do on the true one
// what a controller tuned on the true bench does?
//
// A rig no identification test has seen (its own seed) is flown through the SIL firmware and
// identified as the round trip does (round_trip.hpp). One tuning spec is then run twice with
// the same search and seed: on the identified bench and on the true bench (the rig with the
// firmware's settings). Both tuned parameter sets are scored on the true bench with the spec's
// own cost: the ratio says what the identification errors cost the user.
#ifndef TESTS_IDENTIFY_TUNE_ON_IDENTIFIED_HPP
#define TESTS_IDENTIFY_TUNE_ON_IDENTIFIED_HPP

#include <cstdint>
#include <string>
#include <vector>

#include "identify/identify.hpp"
#include "tune/optimise.hpp"

namespace tune_on_identified {

struct Check {
  std::string spec;  ///< the tuning spec (tuning/*.toml); its own search tunes on both benches
  std::uint64_t rig_seed = 0;
  int rig_index = 0;
  double log_s = 60.0;  ///< the identification log's length
  identify::Options identification;
  /// Constraints not checked, as "METRIC@SCENARIO" (tune::drop_constraint, `bicopter tune
  /// --drop-constraint`): dropped alike on the true and the identified bench.
  std::vector<std::string> dropped;
};

/// One identified quantity put into the true bench: what it does to each tuned controller.
struct Attribution {
  std::string quantity;  ///< "inertia", "stiffness", ..., "all" (the identified bench itself)
  tune::Evaluation true_tuned, identified_tuned;  ///< on that bench
};

struct Outcome {
  identify::Identification identified;
  tune::TuneResult on_true, on_identified;  ///< each tuned on its own bench
  tune::Evaluation true_tuned;              ///< on the true bench
  tune::Evaluation identified_tuned;        ///< the identified bench's tuning, on the true bench
  double ratio() const { return identified_tuned.cost / true_tuned.cost; }
  std::vector<Attribution> attribution;  ///< one quantity at a time, then all of them
};

/// The worst trial's value of METRIC in SCENARIO ("METRIC@SCENARIO"); NaN when `e` has none.
double worst(const tune::Evaluation& e, const std::string& metric_at_scenario);

/// Records, identifies, tunes twice and scores both; the benches and logs go to `dir`. Then
/// scores both tuned controllers on the true bench with one identified quantity at a time put
/// in (which identification error moves the cost). Prints every figure.
Outcome run(const Check& check, const std::string& dir);

}  // namespace tune_on_identified

#endif  // TESTS_IDENTIFY_TUNE_ON_IDENTIFIED_HPP
