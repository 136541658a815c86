// evaluate.cpp — Model -> EngineSpec -> tsk engines, with fuzzylite's output semantics.
#include "bicopter/interop/evaluate.hpp"

#include <cmath>

#include "convert.hpp"

namespace bicopter::interop {

Expected<EngineSpec> make_spec(const Model& m) {
  auto fail = [](const std::string& msg) { return Expected<EngineSpec>::fail({{"", 0, 0}, msg}); };
  EngineSpec s;
  if (m.inputs.size() > kMaxInputs) {
    return fail("the model has " + std::to_string(m.inputs.size()) +
                " inputs; the desktop tsk engine holds at most " + std::to_string(kMaxInputs));
  }
  for (const auto& in : m.inputs) s.inputs.push_back({in.min, in.max, in.lock_range});
  std::vector<std::size_t> first_term(m.inputs.size());
  for (std::size_t i = 0; i < m.inputs.size(); ++i) {
    first_term[i] = s.terms.size();
    for (const auto& t : m.inputs[i].terms) {
      const std::string why = detail::check_term(t);
      if (!why.empty()) return fail("term '" + t.name + "' of '" + m.inputs[i].name + "': " + why);
      s.terms.push_back({static_cast<tsk::Index>(i), detail::to_tsk(t)});
    }
  }
  // "x is any" is "x is not Z" for a zero-height term Z, one per input that needs it.
  std::vector<std::size_t> any_term(m.inputs.size(), SIZE_MAX);
  for (const auto& b : m.blocks) {
    for (const auto& r : b.rules) {
      for (const auto& p : r.antecedent) {
        if (p.any && p.input < m.inputs.size() && any_term[p.input] == SIZE_MAX) {
          any_term[p.input] = s.terms.size();
          s.terms.push_back({static_cast<tsk::Index>(p.input), tsk::rectangle(0.0, 0.0, 0.0)});
        }
      }
    }
  }
  if (s.terms.size() > kMaxTerms) {
    return fail("the model has " + std::to_string(s.terms.size()) +
                " terms; the desktop tsk engine holds at most " + std::to_string(kMaxTerms));
  }
  for (const auto& out : m.outputs) {
    tsk::OutputOptions<double> o;
    o.defuzzifier = out.defuzzifier == Defuzzifier::WeightedSum ? tsk::Defuzzifier::WeightedSum
                                                                : tsk::Defuzzifier::WeightedAverage;
    o.fallback = std::isfinite(out.default_value) ? out.default_value : 0.0;
    o.clamp = out.lock_range;
    o.min = out.min;
    o.max = out.max;
    s.outputs.push_back(o);
  }
  // One conjunction for the engine: every block whose rules combine conditions must agree.
  std::string conjunction;
  for (const auto& b : m.blocks) {
    bool combines = false;
    for (const auto& r : b.rules) combines = combines || r.antecedent.size() > 1;
    if (!combines || b.conjunction == "none") continue;
    if (!conjunction.empty() && conjunction != b.conjunction) {
      return fail("unsupported feature: rule blocks with different conjunctions (" + conjunction +
                  ", " + b.conjunction + "); the tsk engine has one");
    }
    conjunction = b.conjunction;
  }
  s.conjunction =
      conjunction == "AlgebraicProduct" ? tsk::Conjunction::Product : tsk::Conjunction::Minimum;
  for (const auto& b : m.blocks) {
    for (const auto& r : b.rules) {
      if (r.antecedent.size() > 1 && b.conjunction == "none") {
        return fail("a rule combines conditions but its block has no conjunction");
      }
      if (r.antecedent.empty() || r.consequent.empty()) return fail("a rule is empty");
      if (r.antecedent.size() > kMaxInputs) {
        return fail("a rule has more than " + std::to_string(kMaxInputs) + " conditions");
      }
      EngineSpec::RuleSpec base;
      base.weight = r.effective_weight();
      if (!(base.weight >= 0 && base.weight <= 1)) return fail("rule weight outside [0, 1]");
      for (const auto& p : r.antecedent) {
        if (p.input >= m.inputs.size()) return fail("a rule names a missing input");
        if (p.any) {
          base.conditions.push_back({static_cast<tsk::Index>(any_term[p.input]), true});
        } else {
          if (p.term >= m.inputs[p.input].terms.size()) return fail("a rule names a missing term");
          base.conditions.push_back(
              {static_cast<tsk::Index>(first_term[p.input] + p.term), p.negated});
        }
      }
      // A rule concluding twice on one output becomes consecutive rules (fuzzylite sums both).
      std::vector<std::vector<Conclusion>> groups;
      for (const auto& c : r.consequent) {
        std::size_t g = 0;
        while (g < groups.size()) {
          bool has = false;
          for (const auto& x : groups[g]) has = has || x.output == c.output;
          if (!has) break;
          ++g;
        }
        if (g == groups.size()) groups.emplace_back();
        groups[g].push_back(c);
      }
      for (const auto& g : groups) {
        EngineSpec::RuleSpec rs = base;
        for (const auto& c : g) {
          if (c.output >= m.outputs.size() || c.term >= m.outputs[c.output].terms.size()) {
            return fail("a rule names a missing output term");
          }
          const Term& t = m.outputs[c.output].terms[c.term];
          const std::string why = detail::check_term(t);
          if (!why.empty()) return fail("term '" + t.name + "': " + why);
          EngineSpec::Consequent k;
          k.output = static_cast<tsk::Index>(c.output);
          k.coefficients.assign(m.inputs.size(), 0.0);
          k.constant = 0;
          if (t.kind == TermKind::Constant) {
            if (t.params.size() != 1) return fail("Constant term '" + t.name + "' needs 1 value");
            k.constant = t.params[0];
          } else if (t.kind == TermKind::Linear) {
            const std::size_t n = m.inputs.size();
            if (t.params.size() != n && t.params.size() != n + 1) {
              return fail("Linear term '" + t.name + "' has a wrong number of coefficients");
            }
            for (std::size_t i = 0; i < n; ++i) k.coefficients[i] = t.params[i];
            if (t.params.size() == n + 1) k.constant = t.params[n];
          } else {
            return fail("output term '" + t.name + "' is not Constant or Linear");
          }
          rs.consequents.push_back(std::move(k));
        }
        s.rules.push_back(std::move(rs));
      }
    }
  }
  if (s.rules.size() > kMaxRules) {
    return fail("the model has " + std::to_string(s.rules.size()) +
                " rules; the desktop tsk engine holds at most " + std::to_string(kMaxRules));
  }
  Expected<EngineSpec> out;
  out.value = std::move(s);
  return out;
}

Expected<Evaluator> Evaluator::create(const Model& m, double firing_threshold) {
  auto spec = make_spec(m);
  if (!spec) return Expected<Evaluator>::fail(spec.error);
  spec.value->firing_threshold = firing_threshold;
  Evaluator ev;
  ev.inputs_ = spec.value->inputs;
  for (std::size_t o = 0; o < m.outputs.size(); ++o) {
    const auto& ov = m.outputs[o];
    Out out{nullptr,       ov.default_value, ov.min,       ov.max,
            ov.lock_range, ov.lock_previous, std::nan(""), std::nan("")};
    bool has_rules = false;
    for (const auto& r : spec.value->rules) {
      for (const auto& c : r.consequents) has_rules = has_rules || c.output == o;
    }
    if (has_rules) {
      out.engine = std::make_unique<OutputEngine>();
      const tsk::Status st = build_engine(*spec.value, *out.engine, static_cast<int>(o));
      if (st != tsk::Status::Ok) {
        return Expected<Evaluator>::fail(
            {{"", 0, 0},
             "the tsk engine rejected output '" + ov.name + "': " + tsk::to_string(st)});
      }
    }
    ev.outputs_.push_back(std::move(out));
  }
  Expected<Evaluator> r;
  r.value = std::move(ev);
  return r;
}

void Evaluator::restart() {
  for (auto& o : outputs_) o.value = o.previous = std::nan("");
}

std::vector<double> Evaluator::evaluate(const std::vector<double>& inputs) {
  double x[kMaxInputs] = {};
  for (std::size_t i = 0; i < inputs_.size() && i < inputs.size(); ++i) {
    const auto& in = inputs_[i];
    // fuzzylite clamps a locked input when it is set, so +-inf become the range's ends.
    x[i] = in.clamp && !std::isnan(inputs[i])
               ? (inputs[i] < in.min ? in.min : (inputs[i] > in.max ? in.max : inputs[i]))
               : inputs[i];
  }
  std::vector<double> y(outputs_.size());
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    Out& out = outputs_[o];
    if (std::isfinite(out.value)) out.previous = out.value;
    bool fired = false;
    double v = std::nan("");
    if (out.engine) {
      const tsk::Status s = out.engine->evaluate(x, &v);
      if (s == tsk::Status::Ok) {
        fired = true;
      } else if (s == tsk::Status::NonFiniteOutput) {
        fired = true;  // fuzzylite would report the overflowed value itself
        v = std::nan("");
      }
    }
    if (!fired) {
      v = out.lock_previous && !std::isnan(out.previous) ? out.previous : out.default_value;
      if (out.lock_range && !std::isnan(v)) v = v < out.min ? out.min : (v > out.max ? out.max : v);
    }
    out.value = v;
    y[o] = v;
  }
  return y;
}

}  // namespace bicopter::interop
