// design/profile_model.hpp — the model a TSK scenario flies on a bench when its model has a design
// file: a one-input model `<name>.toml` with `<name>.design.toml` beside it is redesigned for the
// bench (bench_design.hpp), as the paper designed its controller on its own rig. `bicopter
// reproduce` flies these models, and `bicopter tune` tunes over them when a spec asks for it
// (`[tune] design_for_bench = true`), so a bench's tuning is made on the model reproduce flies.
#ifndef DESIGN_PROFILE_MODEL_HPP
#define DESIGN_PROFILE_MODEL_HPP

#include <optional>
#include <string>

#include "design/design.hpp"
#include "sim/scenario.hpp"

namespace design {

/// The design file of a model file `<name>.toml`: `<name>.design.toml` beside it, "" when there
/// is none.
std::string design_file_of(const std::string& model_file);

/// A design drawn for one bench.
struct BenchDesign {
  std::string design_file;
  Design design;  ///< the file's design as loaded (before it is drawn for the bench)
  DesignResult result;
  double thrust_ratio = 0.0;  ///< the bench's rotor 2 over rotor 1, which the design compensates
};

/// The design of `s`'s model drawn for the bench file `bench_file` ("" = the reference bench),
/// when `s` flies a TSK (or adaptive TSK) whose one-input model has its design file beside it;
/// nullopt otherwise. Throws bicopter::InputError for a bad design file or a designed model the
/// controller refuses (at the design file's lines).
std::optional<BenchDesign> design_for_bench(const sim::Scenario& s, const std::string& bench_file);

}  // namespace design

#endif  // DESIGN_PROFILE_MODEL_HPP
