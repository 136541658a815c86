// bicopter/report/bench_model.hpp — the model a TSK controller flies on a bench in `reproduce`
// and `compare` alike: designed for that bench from its design file by the path `infer` designs
// its candidates with (design/bench_design.hpp), as the paper designed its controller on its own
// rig, unless the profile was tuned on that bench over its model as written.
#ifndef BICOPTER_REPORT_BENCH_MODEL_HPP
#define BICOPTER_REPORT_BENCH_MODEL_HPP

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "bicopter/report/suite_run.hpp"

namespace bicopter {

/// A model designed for one bench.
struct BenchModel {
  std::string design_file;  ///< the design file beside the profile's model
  std::string bench;        ///< the bench's label
  std::string
      file;  ///< where it is written, relative to the output (models/<bench>_<controller>.toml)
  std::string text;                ///< the model file, written by the design tool's writer
  bicopter::interop::Model model;  ///< the same model, as the controller flies it
  double thrust_ratio = 0.0;  ///< the bench's rotor 2 over rotor 1, which the design compensates
};

/// The model file of `c` (a TSK profile whose one-input model has its design file beside it,
/// design_file_of) designed for the bench file `bench_file` ("" = the reference bench), labelled
/// `bench_label`, by `command` ("bicopter reproduce"); nullopt for any other controller and for
/// a profile `bicopter tune` tuned on that bench over its model as written (a spec without
/// design_for_bench: its header records no designed model), which flies the model it was tuned
/// on. Throws bicopter::InputError for a bad design file or a designed model the controller
/// refuses (at the design file's lines).
std::optional<BenchModel> design_for_bench(const LoadedController& c, const std::string& bench_file,
                                           const std::string& bench_label,
                                           const std::string& command);

/// The same for the scenario `s` of the profile `profile`, the controller labelled `label`
/// (`bicopter firmware`, which flies one scenario and no suite).
std::optional<BenchModel> design_for_bench(const sim::Scenario& s, const std::string& profile,
                                           const std::string& label, const std::string& bench_file,
                                           const std::string& bench_label,
                                           const std::string& command);

/// The bench file `profile` was tuned on, as its `bicopter tune` header records it: "" for the
/// reference bench and for a profile without such a header. The header names the file as the
/// tune command did, relative to where it ran, so it is looked up from the working directory
/// and then from each directory above the profile (a repository's controllers/<bench>/).
/// Throws bicopter::InputError at the header's bench line when it is in none of them.
std::string tuned_bench_file(const std::string& profile);

/// Makes every scenario and controller of `c` fly `m`; the scenarios' model_file becomes the
/// model's path under the output `out_dir`.
void fly(LoadedController& c, const BenchModel& m, const std::string& out_dir);

/// {"file" (relative to the output), "designed_for_bench": true, "design_file", "bench",
/// "thrust_ratio"}, or {"file": <the profile's model>, "designed_for_bench": false} when the
/// controller flies its profile's model as it is.
nlohmann::json bench_model_json(const LoadedController& c, const std::optional<BenchModel>& m);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_BENCH_MODEL_HPP
