// bicopter/interop/evaluate.hpp — a Model as tsk engines, evaluated the way fuzzylite does.
//
// make_spec() maps the model onto the tsk builder calls (one list used by the evaluator and by
// the code generator, so both build the same engine). The Evaluator holds one single-output
// tsk::Engine per output on the heap, so that "no rule fired" is known per output, and adds
// fuzzylite's output semantics on top: default (nan allowed) when no rule fires, lock-previous
// (rows evaluated in order), lock-range clamping of inputs and outputs.
#ifndef BICOPTER_INTEROP_EVALUATE_HPP
#define BICOPTER_INTEROP_EVALUATE_HPP

#include <memory>
#include <string>
#include <vector>

#include <tsk.hpp>

#include "bicopter/interop/model.hpp"

namespace bicopter::interop {

/// Capacities of the engines the desktop builds.
inline constexpr std::size_t kMaxInputs = 16;
inline constexpr std::size_t kMaxTerms = 1024;
inline constexpr std::size_t kMaxRules = 1024;
/// fuzzylite fires a rule when its degree exceeds 1e-6.
inline constexpr double kFiringThreshold = 1e-6;

/// The tsk builder calls for a model.
struct EngineSpec {
  struct TermSpec {
    tsk::Index input;
    tsk::Term<double> term;
  };
  struct Consequent {
    tsk::Index output;
    std::vector<double> coefficients;  ///< one per input
    double constant;
  };
  struct RuleSpec {
    double weight;
    std::vector<tsk::Condition> conditions;
    std::vector<Consequent> consequents;
  };
  std::vector<tsk::InputOptions<double>> inputs;
  std::vector<TermSpec> terms;  ///< model terms, then one zero-height term per input using "any"
  std::vector<tsk::OutputOptions<double>> outputs;
  std::vector<RuleSpec> rules;
  tsk::Conjunction conjunction = tsk::Conjunction::Minimum;
  double firing_threshold = kFiringThreshold;
};

/// Fails (with a diagnostic naming the feature) only for limits the Model type does not rule
/// out: capacities, conjunction mixes across rule blocks, undefined conjunctions.
Expected<EngineSpec> make_spec(const Model& m);

/// Performs the builder calls on an empty engine; `only_output` >= 0 keeps that output alone
/// (as output 0) and the rules that conclude on it. Returns validate().
template <typename E>
tsk::Status build_engine(const EngineSpec& s, E& e, int only_output = -1) {
  using T = typename E::value_type;
  e.set_conjunction(s.conjunction);
  e.set_firing_threshold(static_cast<T>(s.firing_threshold));
  for (const auto& in : s.inputs) {
    e.add_input({static_cast<T>(in.min), static_cast<T>(in.max), in.clamp});
  }
  for (const auto& t : s.terms) {
    e.add_term(t.input, tsk::Term<T>{t.term.shape, static_cast<T>(t.term.a),
                                     static_cast<T>(t.term.b), static_cast<T>(t.term.c),
                                     static_cast<T>(t.term.d), static_cast<T>(t.term.height)});
  }
  for (std::size_t o = 0; o < s.outputs.size(); ++o) {
    if (only_output >= 0 && static_cast<int>(o) != only_output) continue;
    const auto& out = s.outputs[o];
    e.add_output({out.defuzzifier, static_cast<T>(out.fallback), out.clamp, static_cast<T>(out.min),
                  static_cast<T>(out.max)});
  }
  T coefficients[E::max_inputs] = {};
  for (const auto& r : s.rules) {
    bool concludes = only_output < 0;
    for (const auto& c : r.consequents) concludes = concludes || c.output == only_output;
    if (!concludes) continue;
    const tsk::Index ri = e.add_rule(static_cast<T>(r.weight));
    for (const auto& c : r.conditions) e.add_condition(ri, c.term, c.negated);
    for (const auto& c : r.consequents) {
      if (only_output >= 0 && c.output != only_output) continue;
      const std::size_t n =
          c.coefficients.size() < E::max_inputs ? c.coefficients.size() : E::max_inputs;
      for (std::size_t i = 0; i < n; ++i) coefficients[i] = static_cast<T>(c.coefficients[i]);
      e.set_linear(ri, only_output >= 0 ? tsk::Index{0} : c.output, coefficients, n,
                   static_cast<T>(c.constant));
    }
  }
  return e.validate();
}

class Evaluator {
 public:
  using OutputEngine = tsk::Engine<double, kMaxInputs, 1, kMaxTerms, kMaxRules>;

  /// `firing_threshold` is fuzzylite's 1e-6 by default; 0 fires every rule of positive degree
  /// (Octave's evalfis has no threshold).
  static Expected<Evaluator> create(const Model& m, double firing_threshold = kFiringThreshold);

  /// Evaluates one row (inputs in engine order) and returns one value per output. Stateful:
  /// lock-previous outputs remember the last finite value.
  std::vector<double> evaluate(const std::vector<double>& inputs);
  /// Forgets previous values (fuzzylite's Engine::restart).
  void restart();

  std::size_t num_inputs() const { return inputs_.size(); }
  std::size_t num_outputs() const { return outputs_.size(); }

 private:
  struct Out {
    std::unique_ptr<OutputEngine> engine;  ///< null when no rule concludes on the output
    double default_value, min, max;
    bool lock_range, lock_previous;
    double value, previous;
  };
  std::vector<tsk::InputOptions<double>> inputs_;
  std::vector<Out> outputs_;
};

}  // namespace bicopter::interop

#endif  // BICOPTER_INTEROP_EVALUATE_HPP
