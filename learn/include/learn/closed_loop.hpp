// learn/closed_loop.hpp — refines a learned TSK in closed loop, on a tuning spec's cost.
//
// Learning from data fits the recorded commands; the closed loop judges the model by how it
// flies. This refinement keeps the learned premises and searches the consequents with the
// tuner's machinery unchanged: the spec's scenarios, cost terms, constraints, bench, NLopt
// stages and budget (tune/spec.hpp, docs/tuning.md), evaluated by tune::Evaluator on the
// learned profile. Only the spec's [[parameter]] list is not used: the parameters are every
// consequent, each within a box around its learned value (a coefficient ± max(½|c|, 0.1), a
// constant ± 10 duty-%). Each evaluation writes the candidate model and its profile into a
// scratch directory of its own, which is removed afterwards.
#ifndef LEARN_CLOSED_LOOP_HPP
#define LEARN_CLOSED_LOOP_HPP

#include <functional>
#include <string>
#include <vector>

#include "fit/minimise.hpp"
#include "learn/model.hpp"
#include "tune/evaluate.hpp"

namespace learn {

struct ClosedLoopOptions {
  std::string spec;   ///< the tuning spec file
  std::string bench;  ///< "" = the reference bench
  int max_evals = 0;  ///< the budget, local stage only (0: the spec's stages)
  int threads = 0;    ///< workers per evaluation (0: all cores)
};

struct ClosedLoop {
  Learned model;  ///< the learned model with the refined consequents
  tune::Evaluation initial, final;
  int evals = 0;
  std::vector<std::string> stop_reasons;
};

/// Throws bicopter::InputError for a bad spec, fit::FitError for a problem that cannot be posed.
ClosedLoop refine_closed_loop(const Learned& learned, const std::vector<Variable>& inputs,
                              const std::vector<Variable>& outputs,
                              const ClosedLoopOptions& options, const fit::Observer& observer = {});

/// A controller profile that flies `model_path` (written relative to the profile's directory).
std::string profile_text(const std::string& profile_path, const std::string& model_path,
                         const std::vector<std::string>& header);

}  // namespace learn

#endif  // LEARN_CLOSED_LOOP_HPP
