// tsk_tuning.cpp — see tsk_tuning.hpp.
#include "sim/tsk_tuning.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sim {

namespace interop = bicopter::interop;

namespace {

bool changes_slopes(const TskTuning& t) {
  return t.inner_slope_scale != 1.0 || t.quick_slope_scale != 1.0 || t.outer_slope_scale != 1.0;
}

// The scale at |e| = x and its mean over [lo, hi] (0 ≤ lo ≤ hi).
double scale_at(const TskTuning& t, double x) {
  return x < t.inner_band_deg ? t.inner_slope_scale
                              : (x < t.quick_band_deg ? t.quick_slope_scale : t.outer_slope_scale);
}
double mean_scale(const TskTuning& t, double lo, double hi) {
  if (!(hi > lo)) return scale_at(t, lo);
  const double edges[] = {0.0, t.inner_band_deg, t.quick_band_deg, HUGE_VAL};
  const double scales[] = {t.inner_slope_scale, t.quick_slope_scale, t.outer_slope_scale};
  double sum = 0.0;
  for (int b = 0; b < 3; ++b) {
    const double overlap = std::min(hi, edges[b + 1]) - std::max(lo, edges[b]);
    if (overlap > 0.0) sum += overlap * scales[b];
  }
  return sum / (hi - lo);
}

// Where a term's degree is 1 (a triangle's peak, a shoulder's inner edge, a plateau's middle);
// NaN for shapes without one point of full membership.
double peak_of(const interop::Term& term) {
  const std::vector<double>& p = term.params;
  if (term.kind == interop::TermKind::Triangle && p.size() == 3) return p[1];
  if (term.kind != interop::TermKind::Trapezoid || p.size() != 4) return std::nan("");
  if (std::isinf(p[1])) return p[2];
  if (std::isinf(p[2])) return p[1];
  return 0.5 * (p[1] + p[2]);
}

// One rule's consequent term of one output, at its premise's peak.
struct Point {
  double peak = 0.0;
  interop::Term* term = nullptr;
};

// The points of output o, sorted by peak; empty (and an issue) when the rules do not fit.
std::vector<Point> curve_points(interop::Model& m, std::size_t o, Issues& issues,
                                const std::string& key) {
  std::vector<Point> points;
  std::vector<int> uses(m.outputs[o].terms.size(), 0);
  for (const interop::RuleBlock& block : m.blocks) {
    for (const interop::Rule& rule : block.rules) {
      const bool one_premise = rule.antecedent.size() == 1 && !rule.antecedent[0].any &&
                               !rule.antecedent[0].negated && rule.antecedent[0].input == 0;
      const double peak =
          one_premise ? peak_of(m.inputs[0].terms[rule.antecedent[0].term]) : std::nan("");
      for (const interop::Conclusion& c : rule.consequent) {
        if (c.output != o) continue;
        interop::Term& t = m.outputs[o].terms[c.term];
        if (!std::isfinite(peak) || t.kind != interop::TermKind::Linear || ++uses[c.term] > 1) {
          issues.push_back({key,
                            "scales the control curve's slopes, which needs rules 'if e is "
                            "T then ...' on triangles or shoulders with Linear consequents, "
                            "one rule per consequent term"});
          return {};
        }
        points.push_back({peak, &t});
      }
    }
  }
  std::sort(points.begin(), points.end(),
            [](const Point& a, const Point& b) { return a.peak < b.peak; });
  const bool has_zero =
      std::any_of(points.begin(), points.end(), [](const Point& p) { return p.peak == 0.0; });
  if (!has_zero) {
    issues.push_back({key,
                      "scales the control curve's slopes around e = 0, which needs a term "
                      "peaking at e = 0"});
    return {};
  }
  return points;
}

// Linear params: one coefficient per input, then the constant (absent means 0).
double& constant_of(interop::Term& t, std::size_t inputs) {
  if (t.params.size() <= inputs) t.params.resize(inputs + 1, 0.0);
  return t.params[inputs];
}

void scale_slopes(interop::Model& m, const TskTuning& t, Issues& issues, const std::string& key) {
  const std::size_t n = m.inputs.size();
  for (std::size_t o = 0; o < m.outputs.size(); ++o) {
    std::vector<Point> p = curve_points(m, o, issues, key);
    if (p.empty()) return;
    std::vector<double> value(p.size()), scaled(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      value[i] = p[i].term->params[0] * p[i].peak + constant_of(*p[i].term, n);
    const std::size_t z = static_cast<std::size_t>(
        std::find_if(p.begin(), p.end(), [](const Point& q) { return q.peak == 0.0; }) - p.begin());
    scaled[z] = value[z];
    for (std::size_t i = z + 1; i < p.size(); ++i)
      scaled[i] =
          scaled[i - 1] + (value[i] - value[i - 1]) * mean_scale(t, p[i - 1].peak, p[i].peak);
    for (std::size_t i = z; i-- > 0;)
      scaled[i] =
          scaled[i + 1] + (value[i] - value[i + 1]) * mean_scale(t, -p[i + 1].peak, -p[i].peak);
    for (std::size_t i = 0; i < p.size(); ++i) {
      double& slope = p[i].term->params[0];
      slope *= scale_at(t, std::fabs(p[i].peak));
      constant_of(*p[i].term, n) = scaled[i] - slope * p[i].peak;
    }
  }
}

// False (and an issue) when the model has no input `input`.
bool has_input(const interop::Model& m, std::size_t input, Issues& issues, const std::string& key) {
  if (m.inputs.size() > input) return true;
  issues.push_back({key, "needs a model with input " + std::to_string(input + 1) +
                             " (e, de, ie); this one has " + std::to_string(m.inputs.size())});
  return false;
}

void scale_coefficient(interop::Model& m, std::size_t input, double factor, Issues& issues,
                       const std::string& key) {
  if (factor == 1.0 || !has_input(m, input, issues, key)) return;
  for (interop::OutputVariable& out : m.outputs) {
    for (interop::Term& term : out.terms) {
      if (term.kind == interop::TermKind::Linear && term.params.size() > input)
        term.params[input] *= factor;
    }
  }
}

// Input `input` read through the gain g: u'(x) = u(g·x). Shapes given by points on the input
// (triangles, trapezoids, rectangles) scale exactly; the others would need their own rule.
void scale_input(interop::Model& m, std::size_t input, double gain, Issues& issues,
                 const std::string& key) {
  if (gain == 1.0 || !has_input(m, input, issues, key)) return;
  interop::InputVariable& in = m.inputs[input];
  for (interop::Term& term : in.terms) {
    const bool points = term.kind == interop::TermKind::Triangle ||
                        term.kind == interop::TermKind::Trapezoid ||
                        term.kind == interop::TermKind::Rectangle;
    if (!points) {
      issues.push_back({key, "scales the terms of input '" + in.name +
                                 "', which needs triangles, trapezoids or rectangles; term '" +
                                 term.name + "' is not one"});
      return;
    }
    for (double& p : term.params) p /= gain;
  }
  in.min /= gain;
  in.max /= gain;
  scale_coefficient(m, input, gain, issues, key);
}

}  // namespace

void validate(const TskTuning& t, Issues& issues, const std::string& prefix) {
  check_range(issues, prefix + ".inner_band_deg", t.inner_band_deg, 1e-6, 1e3, "deg");
  check_range(issues, prefix + ".quick_band_deg", t.quick_band_deg, 1e-6, 1e3, "deg");
  if (t.quick_band_deg <= t.inner_band_deg)
    issues.push_back({prefix + ".quick_band_deg", "must exceed inner_band_deg"});
  check_range(issues, prefix + ".inner_slope_scale", t.inner_slope_scale, 0.0, 100.0, "");
  check_range(issues, prefix + ".quick_slope_scale", t.quick_slope_scale, 0.0, 100.0, "");
  check_range(issues, prefix + ".outer_slope_scale", t.outer_slope_scale, 0.0, 100.0, "");
  check_range(issues, prefix + ".rate_scale", t.rate_scale, 0.0, 100.0, "");
  check_range(issues, prefix + ".integral_scale", t.integral_scale, 0.0, 100.0, "");
  if (!std::isnan(t.rate_filter_s))
    check_range(issues, prefix + ".rate_filter_s", t.rate_filter_s, 0.0, 1.0, "s");
  check_range(issues, prefix + ".feedforward_stiffness_scale", t.feedforward_stiffness_scale, 0.0,
              10.0, "");
  check_range(issues, prefix + ".feedforward_damping_scale", t.feedforward_damping_scale, 0.0, 10.0,
              "");
  check_range(issues, prefix + ".feedforward_inertia_scale", t.feedforward_inertia_scale, 0.0, 10.0,
              "");
}

void validate(const Tsk2Tuning& t, Issues& issues, const std::string& prefix) {
  check_range(issues, prefix + ".error_gain", t.error_gain, 1e-3, 1e3, "");
  check_range(issues, prefix + ".rate_gain", t.rate_gain, 1e-3, 1e3, "");
  check_range(issues, prefix + ".integral_scale", t.integral_scale, 0.0, 100.0, "");
}

interop::Model apply_tuning(const interop::Model& model, const Tsk2Tuning& t, Issues& issues,
                            const std::string& prefix) {
  interop::Model m = model;
  scale_input(m, 0, t.error_gain, issues, prefix + ".error_gain");
  scale_input(m, 1, t.rate_gain, issues, prefix + ".rate_gain");
  scale_coefficient(m, 2, t.integral_scale, issues, prefix + ".integral_scale");
  return m;
}

interop::Model apply_tuning(const interop::Model& model, const TskTuning& t, Issues& issues,
                            const std::string& prefix) {
  interop::Model m = model;
  if (!std::isnan(t.rate_filter_s)) m.signals.rate_filter_s = t.rate_filter_s;
  if (changes_slopes(t)) scale_slopes(m, t, issues, prefix + ".inner_slope_scale");
  scale_coefficient(m, 1, t.rate_scale, issues, prefix + ".rate_scale");
  scale_coefficient(m, 2, t.integral_scale, issues, prefix + ".integral_scale");
  return m;
}

}  // namespace sim
