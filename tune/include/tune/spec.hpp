// tune/spec.hpp — a tuning spec (TOML): what to tune, over which scenarios, against which cost.
//
// The spec names a start controller profile, the scenario keys to tune with their bounds, the
// scenarios with their weights, the cost terms (metrics.json keys, optionally above a
// threshold), the constraints (handled as exact ℓ1 penalties, see docs/tuning.md) and the NLopt
// algorithm. Paths are relative to the spec file. Every mistake is reported as an InputError at
// the file, line and column of the offending value, all of them at once.
#ifndef TUNE_SPEC_HPP
#define TUNE_SPEC_HPP

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "bicopter/diagnostic.hpp"
#include "bicopter/interop/model.hpp"

namespace tune {

struct Parameter {
  std::string
      key;  ///< a real-valued controller.* scenario key, e.g. "controller.pid.kp_us_per_deg"
  double lower = 0.0;
  double upper = 0.0;
  bool log = false;    ///< searched on a log scale (lower > 0)
  double start = 0.0;  ///< from the start profile (resolved over the first scenario)
  bicopter::SourcePlace place;
};

struct ScenarioRef {
  std::string path;     ///< as resolved against the spec file
  std::string name;     ///< the scenario's `name`
  double weight = 1.0;  ///< 0: used by constraints only
  bicopter::SourcePlace place;
};

enum class Signal { Truth, Estimate };

/// weight · m, or weight · max(0, m − above) when `above` is set; a NaN metric counts as if_nan.
struct CostTerm {
  std::string metric;
  double weight = 1.0;
  double above = std::numeric_limits<double>::quiet_NaN();  ///< NaN: no threshold
  double if_nan = 1000.0;
  bicopter::SourcePlace place;
};

/// metric ≤ max (or ≥ min) in the named scenarios (all when empty); a violation v adds
/// penalty · v to the cost, and a NaN metric counts as a violation of if_nan.
struct Constraint {
  std::string metric;
  std::vector<std::string> scenarios;
  double max = std::numeric_limits<double>::quiet_NaN();
  double min = std::numeric_limits<double>::quiet_NaN();
  double penalty = 100.0;
  double if_nan = 1000.0;
  bicopter::SourcePlace place;
};

/// Whether `c` is checked in the scenario named `scenario`.
bool applies(const Constraint& c, const std::string& scenario);

struct Spec {
  std::string file;           ///< the spec file as given
  std::string start_profile;  ///< resolved path of the start controller profile
  std::string start_profile_as_written;
  std::string output;  ///< default output profile ("" when the spec names none)
  std::string bench;   ///< the bench file the scenarios run on ("" = the reference bench)
  std::string algorithm = "LN_BOBYQA";
  std::string global_algorithm;  ///< "" = no global stage
  int max_evals = 200;           ///< local stage
  int global_evals = 0;          ///< global stage (when global_algorithm is set)
  double initial_step = 0.1;     ///< local stage's first step, in units of each parameter's range
  double xtol_rel = 1e-4;        ///< stop when a step changes the normalised point less than this
  std::uint64_t seed = 1;        ///< nlopt::srand (stochastic algorithms)
  Signal signal = Signal::Truth;
  /// The start profile's model is redesigned for the bench from its design file, as `bicopter
  /// reproduce` flies it (design/profile_model.hpp): every scenario flying that model file flies
  /// `designed_model` instead.
  bool design_for_bench = false;
  bicopter::SourcePlace design_for_bench_place;
  std::string design_file;          ///< the design file (design_for_bench)
  std::string designed_model_file;  ///< the model file it replaces, as the scenarios resolve it
  std::optional<bicopter::interop::Model> designed_model;
  std::vector<Parameter> parameters;
  std::vector<ScenarioRef> scenarios;
  std::vector<CostTerm> cost;
  std::vector<Constraint> constraints;
};

/// Loads and checks a spec; `start_override` (non-empty) replaces its start profile; the
/// scenarios run on the bench file `bench` ("" = the reference bench). Throws
/// bicopter::InputError.
Spec load_spec(const std::string& path, const std::string& start_override = "",
               const std::string& bench = "");

/// What the cost a spec's tuning reaches means, each part as text: the signal scored, the
/// scenario files with their weights, the cost terms and the constraints. Two tunings' costs
/// compare only where every part is equal; the search, its budget and the start do not enter.
struct CostDefinition {
  std::string signal, scenarios, terms, constraints;
  bool operator==(const CostDefinition& o) const {
    return signal == o.signal && scenarios == o.scenarios && terms == o.terms &&
           constraints == o.constraints;
  }
};
CostDefinition cost_definition(const Spec& spec);

/// Stops checking constraint `metric` in scenario `scenario` (a constraint with no scenario
/// list keeps every other scenario; one left with none is removed). For a bench on which a
/// constraint cannot be met by any controller (docs/tuning.md, "On paper_rig"). Throws
/// bicopter::InputError at `place` when no constraint on `metric` covers `scenario`.
void drop_constraint(Spec& spec, const std::string& metric, const std::string& scenario,
                     const bicopter::SourcePlace& place);

/// The local and global algorithms accepted in a spec (all derivative-free, bound-constrained).
const std::vector<std::string>& local_algorithms();
const std::vector<std::string>& global_algorithms();

/// Every metric a cost term or constraint may name: the metrics.json keys plus the tuner's own.
const std::vector<std::string>& metric_names();

}  // namespace tune

#endif  // TUNE_SPEC_HPP
