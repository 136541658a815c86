#include "learn/model.hpp"

namespace learn {

namespace interop = bicopter::interop;

namespace {

interop::Term term_of(const std::string& name, const tsk::Term<double>& t) {
  interop::Term out;
  out.name = name;
  out.kind = static_cast<interop::TermKind>(t.shape);  // the kinds carry the engine's shapes
  const double all[] = {t.a, t.b, t.c, t.d};
  out.params.assign(all, all + tsk::parameter_count(t.shape));
  return out;
}

}  // namespace

interop::Model to_model(const Learned& l, const std::vector<Variable>& inputs,
                        const std::vector<Variable>& outputs, const std::string& name,
                        const std::string& description) {
  const Partition& p = l.partition;
  const std::size_t n = l.inputs;
  interop::Model m;
  m.name = name;
  m.description = description;
  for (std::size_t i = 0; i < n; ++i) {
    interop::InputVariable v;
    const bool premise = i < p.inputs.size();
    v.name = premise ? p.inputs[i].name : inputs[i].name;
    v.min = premise ? p.inputs[i].min : inputs[i].min;
    v.max = premise ? p.inputs[i].max : inputs[i].max;
    if (premise) {
      const std::vector<tsk::Term<double>> terms = terms_of(p, l.premises, i);
      for (std::size_t t = 0; t < terms.size(); ++t)
        v.terms.push_back(term_of(v.name + std::to_string(t), terms[t]));
    }
    m.inputs.push_back(std::move(v));
  }
  interop::RuleBlock block;
  block.conjunction = p.inputs.size() > 1 ? "AlgebraicProduct" : "none";
  for (std::size_t r = 0; r < p.rules(); ++r) {
    interop::Rule rule;
    std::string cell = "r";
    std::size_t stride = p.rules();
    for (std::size_t i = 0; i < p.inputs.size(); ++i) {
      const auto count = static_cast<std::size_t>(p.inputs[i].terms);
      stride /= count;
      const std::size_t t = (r / stride) % count;
      rule.antecedent.push_back({i, t, false, false});
      cell += (i ? "_" : "") + std::to_string(t);
    }
    for (std::size_t o = 0; o < outputs.size(); ++o) rule.consequent.push_back({o, r});
    block.rules.push_back(std::move(rule));
    for (std::size_t o = 0; o < outputs.size(); ++o) {
      if (m.outputs.size() <= o) {
        interop::OutputVariable v;
        v.name = outputs[o].name;
        v.min = outputs[o].min;
        v.max = outputs[o].max;
        m.outputs.push_back(std::move(v));
      }
      const double* c = l.consequents[o].data() + r * (n + 1);
      m.outputs[o].terms.push_back({cell, interop::TermKind::Linear, {c, c + n + 1}, {}});
    }
  }
  m.blocks.push_back(std::move(block));
  return m;
}

}  // namespace learn
