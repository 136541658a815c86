// The two-input fits of surface.hpp.
#include "design/surface.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

#include "control/tsk2_law.hpp"

#include "bicopter/diagnostic.hpp"
#include "bicopter/interop/evaluate.hpp"
#include "fit_detail.hpp"
#include "sim/fuzzy_model.hpp"

namespace design {

namespace interop = bicopter::interop;

namespace {

// Grid points lo, lo + step, ..., hi (both ends included), as design_grid().
std::vector<double> axis(double lo, double hi, double step) {
  const auto steps = static_cast<std::size_t>(std::ceil((hi - lo) / step - 1e-9));
  std::vector<double> g;
  g.reserve(steps + 1);
  for (std::size_t k = 0; k < steps; ++k) g.push_back(lo + static_cast<double>(k) * step);
  g.push_back(hi);
  return g;
}

// The memberships of x in every term (unnormalised).
std::vector<double> degrees(const std::vector<sim::TskRule>& terms, double x) {
  std::vector<double> mu(terms.size());
  for (std::size_t i = 0; i < terms.size(); ++i) mu[i] = tsk::membership(terms[i].term, x);
  return mu;
}

void set_plane(SurfaceRule& r, int rotor, double offset, double slope_e, double slope_d,
               const RotorDesign& rd) {
  r.consequent[rotor][0] = offset;
  r.consequent[rotor][1] = slope_e;
  r.consequent[rotor][2] = slope_d;
  r.consequent[rotor][3] = rd.integral_pct_per_deg_s;
}

SurfaceModel local_fit(const Design& d) {
  SurfaceModel m;
  m.header = d.header;
  m.rate_terms = d.rate_terms;
  m.rate_min_deg_s = d.rate_min_deg_s;
  m.rate_max_deg_s = d.rate_max_deg_s;
  for (std::size_t i = 0; i < d.header.rules.size(); ++i) {
    const detail::TermSpan se =
        detail::span_of(d.header.rules[i].term, d.header.input_min_deg, d.header.input_max_deg);
    for (std::size_t k = 0; k < d.rate_terms.size(); ++k) {
      const detail::TermSpan sd =
          detail::span_of(d.rate_terms[k].term, d.rate_min_deg_s, d.rate_max_deg_s);
      SurfaceRule r;
      r.error_term = i;
      r.rate_term = k;
      for (int j = 0; j < 2; ++j) {
        const RotorDesign& rd = d.rotor[j];
        const double ae = rd.curve.secant_slope(se.lo, se.hi);
        const double ad = rd.rate_curve.secant_slope(sd.lo, sd.hi);
        const double at_core = designed_surface(d, j, se.core, sd.core);
        set_plane(r, j, at_core - ae * se.core - ad * sd.core, ae, ad, rd);
      }
      m.rules.push_back(r);
    }
  }
  return m;
}

// The fit's rows: one per point of the e × ė grid, with each rule's normalised degree w times
// (e, ė, 1); the unknowns are [a_e of every rule, a_d of every rule, offset of every rule].
struct Problem {
  Eigen::MatrixXd a, b;
  std::vector<double> e, rate;  ///< each row's point
};

Problem problem(const Design& d, std::size_t rules) {
  const std::vector<double> ge = design_grid(d);
  const std::vector<double> gd = axis(d.rate_min_deg_s, d.rate_max_deg_s, d.grid_step_deg_s);
  const auto n = static_cast<Eigen::Index>(rules);
  const auto rows = static_cast<Eigen::Index>(ge.size() * gd.size());
  Problem p{Eigen::MatrixXd::Zero(rows, 3 * n), Eigen::MatrixXd(rows, 2), {}, {}};
  p.e.reserve(static_cast<std::size_t>(rows));
  p.rate.reserve(static_cast<std::size_t>(rows));
  const std::size_t nd = d.rate_terms.size();
  std::vector<std::vector<double>> mu_d;
  for (double x : gd) mu_d.push_back(degrees(d.rate_terms, x));
  for (std::size_t k = 0; k < gd.size(); ++k) {
    double sum = 0.0;
    for (double m : mu_d[k]) sum += m;
    if (!(sum > 0.0)) {
      throw bicopter::InputError(
          {{{d.file, 1, 1},
            "no rate term covers de = " + std::to_string(gd[k]) +
                " deg/s: the layout must cover the whole input_range_deg_s"}});
    }
  }
  Eigen::Index row = 0;
  for (double e : ge) {
    const std::vector<double> mu_e = degrees(d.header.rules, e);
    for (std::size_t kd = 0; kd < gd.size(); ++kd, ++row) {
      const double rate = gd[kd];
      double sum = 0.0;
      for (std::size_t i = 0; i < mu_e.size(); ++i)
        for (std::size_t k = 0; k < nd; ++k) sum += mu_e[i] * mu_d[kd][k];
      if (!(sum > 0.0)) {
        throw bicopter::InputError({{{d.file, 1, 1},
                                     "no term covers e = " + std::to_string(e) +
                                         " deg: the layout must cover the whole input_range_deg"}});
      }
      for (std::size_t i = 0; i < mu_e.size(); ++i) {
        for (std::size_t k = 0; k < nd; ++k) {
          const auto r = static_cast<Eigen::Index>(i * nd + k);
          const double w = mu_e[i] * mu_d[kd][k] / sum;
          p.a(row, r) = w * e;
          p.a(row, n + r) = w * rate;
          p.a(row, 2 * n + r) = w;
        }
      }
      for (int j = 0; j < 2; ++j) p.b(row, j) = designed_surface(d, j, e, rate);
      p.e.push_back(e);
      p.rate.push_back(rate);
    }
  }
  return p;
}

Eigen::MatrixXd unknowns(const SurfaceModel& m) {
  const auto n = static_cast<Eigen::Index>(m.rules.size());
  Eigen::MatrixXd x(3 * n, 2);
  for (Eigen::Index r = 0; r < n; ++r) {
    for (int j = 0; j < 2; ++j) {
      const double* c = m.rules[static_cast<std::size_t>(r)].consequent[j];
      x(r, j) = c[1];
      x(n + r, j) = c[2];
      x(2 * n + r, j) = c[0];
    }
  }
  return x;
}

SurfaceGap gap_of(const Problem& p, const Eigen::MatrixXd& x, int rotor) {
  const Eigen::VectorXd diff = (p.a * x.col(rotor) - p.b.col(rotor)).cwiseAbs();
  SurfaceGap g;
  Eigen::Index at = 0;
  g.max_pct = diff.size() > 0 ? diff.maxCoeff(&at) : 0.0;
  g.rms_pct =
      diff.size() > 0 ? std::sqrt(diff.squaredNorm() / static_cast<double>(diff.size())) : 0.0;
  if (diff.size() > 0) {
    g.max_at_deg = p.e[static_cast<std::size_t>(at)];
    g.max_at_deg_s = p.rate[static_cast<std::size_t>(at)];
  }
  return g;
}

}  // namespace

double designed_surface(const Design& d, int rotor, double e, double rate) noexcept {
  return d.rotor[rotor].curve.value(e) + d.rotor[rotor].rate_curve.value(rate);
}

double realised(const SurfaceModel& m, int rotor, double e, double rate) noexcept {
  double num = 0.0, den = 0.0;
  for (const SurfaceRule& r : m.rules) {
    const double w = tsk::membership(m.header.rules[r.error_term].term, e) *
                     tsk::membership(m.rate_terms[r.rate_term].term, rate);
    const double* c = r.consequent[rotor];
    num += w * (c[0] + c[1] * e + c[2] * rate);
    den += w;
  }
  return den > 0.0 ? num / den : 0.0;
}

SurfaceResult run_surface_design(const Design& d) {
  SurfaceResult r;
  r.local_model = local_fit(d);
  const Problem p = problem(d, r.local_model.rules.size());
  const Eigen::MatrixXd local = unknowns(r.local_model);
  const Eigen::MatrixXd x = detail::regularised_solve(p.a, p.b, local);
  r.least_squares_model = r.local_model;
  const auto n = static_cast<Eigen::Index>(r.local_model.rules.size());
  for (Eigen::Index i = 0; i < n; ++i) {
    SurfaceRule& rule = r.least_squares_model.rules[static_cast<std::size_t>(i)];
    for (int j = 0; j < 2; ++j)
      set_plane(rule, j, x(2 * n + i, j), x(i, j), x(n + i, j), d.rotor[j]);
  }
  const bool local_fit_chosen = d.fit == FitMethod::Local;
  r.model = local_fit_chosen ? r.local_model : r.least_squares_model;
  for (int j = 0; j < 2; ++j) {
    r.local_gap[j] = gap_of(p, local, j);
    r.least_squares_gap[j] = gap_of(p, x, j);
    r.gap[j] = local_fit_chosen ? r.local_gap[j] : r.least_squares_gap[j];
  }
  return r;
}

interop::Model to_fuzzy_model(const SurfaceModel& m) {
  const sim::TskModel& h = m.header;
  interop::Model f;
  f.name = h.name;
  f.description = h.description;
  f.signals = {h.rate_filter_s, h.integral_limit_deg_s, h.integral_band_deg};
  interop::InputVariable e{"e", "", h.input_min_deg, h.input_max_deg, true, {}};
  for (const sim::TskRule& t : h.rules) e.terms.push_back(sim::fuzzy_term(t.name, t.term));
  interop::InputVariable de{"de", "", m.rate_min_deg_s, m.rate_max_deg_s, true, {}};
  for (const sim::TskRule& t : m.rate_terms) de.terms.push_back(sim::fuzzy_term(t.name, t.term));
  interop::InputVariable ie{"ie", "", -h.integral_limit_deg_s, h.integral_limit_deg_s, false, {}};
  interop::OutputVariable rotor[2];
  interop::RuleBlock block;
  block.conjunction = "AlgebraicProduct";
  for (int j = 0; j < 2; ++j) {
    rotor[j].name = j == 0 ? "rotor1" : "rotor2";
    rotor[j].min = 0.0;
    rotor[j].max = 100.0;
    rotor[j].default_value = h.fallback_duty_pct[j];
  }
  for (std::size_t r = 0; r < m.rules.size(); ++r) {
    const SurfaceRule& s = m.rules[r];
    const std::string name = h.rules[s.error_term].name + "_" + m.rate_terms[s.rate_term].name;
    interop::Rule rule;
    rule.antecedent.push_back({0, s.error_term, false, false});
    rule.antecedent.push_back({1, s.rate_term, false, false});
    for (std::size_t j = 0; j < 2; ++j) {
      const double* k = s.consequent[j];
      rotor[j].terms.push_back({name, interop::TermKind::Linear, {k[1], k[2], k[3], k[0]}, {}});
      rule.consequent.push_back({j, r});
    }
    block.rules.push_back(std::move(rule));
  }
  f.inputs = {std::move(e), std::move(de), std::move(ie)};
  f.outputs = {std::move(rotor[0]), std::move(rotor[1])};
  f.blocks.push_back(std::move(block));
  return f;
}

SurfaceModel surface_model(const interop::Model& m, const std::string& file) {
  auto fail = [&file](const std::string& why) {
    throw bicopter::InputError({{{file, 1, 1}, "not a two-input TSK in its layout: " + why}});
  };
  if (m.inputs.size() < 2 || m.outputs.size() != 2) fail("needs inputs e, de [, ie], 2 outputs");
  auto spec = interop::make_spec(m);
  if (!spec) fail(spec.error.message);
  SurfaceModel s;
  sim::TskModel& h = s.header;
  h.name = m.name;
  h.description = m.description;
  h.input_min_deg = m.inputs[0].min;
  h.input_max_deg = m.inputs[0].max;
  h.rate_filter_s = m.signals.rate_filter_s;
  h.integral_limit_deg_s = m.inputs.size() > 2 ? m.inputs[2].max : m.signals.integral_limit_deg_s;
  h.integral_band_deg = m.signals.integral_band_deg;
  for (int j = 0; j < 2; ++j) {
    const double d = m.outputs[static_cast<std::size_t>(j)].default_value;
    h.fallback_duty_pct[j] = std::isfinite(d) ? d : sim::TskModel{}.fallback_duty_pct[j];
  }
  s.rate_min_deg_s = m.inputs[1].min;
  s.rate_max_deg_s = m.inputs[1].max;
  // The spec's terms are the model's, input by input, in order: term t of input i.
  std::vector<std::size_t> index_of(spec.value->terms.size());
  for (std::size_t t = 0; t < spec.value->terms.size(); ++t) {
    const auto& term = spec.value->terms[t];
    const std::size_t input = static_cast<std::size_t>(term.input);
    if (input > 1 || t >= m.inputs[0].terms.size() + m.inputs[1].terms.size()) continue;
    const bool error = input == 0;
    std::vector<sim::TskRule>& list = error ? h.rules : s.rate_terms;
    index_of[t] = list.size();
    list.push_back({m.inputs[input].terms[list.size()].name, term.term, {}});
  }
  for (const auto& r : spec.value->rules) {
    if (r.conditions.size() != 2 || r.consequents.size() != 2) fail("one e and one de per rule");
    SurfaceRule rule;
    rule.error_term = index_of[r.conditions[0].term];
    rule.rate_term = index_of[r.conditions[1].term];
    for (const auto& c : r.consequents) {
      double* k = rule.consequent[c.output];
      k[0] = c.constant;
      for (std::size_t i = 0; i < 3; ++i)
        k[i + 1] = i < c.coefficients.size() ? c.coefficients[i] : 0.0;
    }
    s.rules.push_back(rule);
  }
  std::sort(s.rules.begin(), s.rules.end(), [](const SurfaceRule& a, const SurfaceRule& b) {
    return a.error_term != b.error_term ? a.error_term < b.error_term : a.rate_term < b.rate_term;
  });
  if (s.rules.size() != h.rules.size() * s.rate_terms.size())
    fail("one rule per pair of an e term and a de term");
  return s;
}

namespace {

// The shortest float literal that reads back as float(x); ±infinity as tsk::infinity.
std::string float_literal(double x) {
  if (std::isinf(x)) return std::string(x > 0 ? "" : "-") + "tsk::infinity<float>()";
  char buf[48];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(x));
  std::string s(buf, r.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s + "f";
}

std::string term_literal(const tsk::Term<double>& t) {
  return std::string("{tsk::Shape::") + tsk::to_string(t.shape) + ", " + float_literal(t.a) + ", " +
         float_literal(t.b) + ", " + float_literal(t.c) + ", " + float_literal(t.d) + ", " +
         float_literal(t.height) + "}";
}

}  // namespace

std::string firmware_header(const SurfaceModel& m, const std::string& symbol,
                            const std::string& guard, const std::string& provenance,
                            const std::string& file) {
  const sim::TskModel& h = m.header;
  if (h.rules.size() > control::kTsk2MaxErrorTerms ||
      m.rate_terms.size() > control::kTsk2MaxRateTerms) {
    throw bicopter::InputError(
        {{{file, 1, 1},
          "--firmware-header: the firmware holds at most " +
              std::to_string(control::kTsk2MaxErrorTerms) + " terms on e and " +
              std::to_string(control::kTsk2MaxRateTerms) + " on de"}});
  }
  std::ostringstream o;
  o << "// " << provenance << "\n// The two-input TSK " << h.name
    << " as firmware data (control::Tsk2Model). Do not edit.\n#ifndef " << guard << "\n#define "
    << guard << "\n\n#include \"control/tsk2_law.hpp\"\n\nnamespace fw {\n\n"
    << "inline constexpr control::Tsk2Model<float> " << symbol << " = {\n    " << h.rules.size()
    << ",\n    " << m.rate_terms.size() << ",\n    {\n";
  for (const sim::TskRule& t : h.rules) o << "        " << term_literal(t.term) << ",\n";
  o << "    },\n    {\n";
  for (const sim::TskRule& t : m.rate_terms) o << "        " << term_literal(t.term) << ",\n";
  o << "    },\n    {" << float_literal(h.input_min_deg) << ", " << float_literal(h.input_max_deg)
    << "},\n    {" << float_literal(m.rate_min_deg_s) << ", " << float_literal(m.rate_max_deg_s)
    << "},\n    " << float_literal(h.integral_limit_deg_s) << ",\n    {\n";
  for (const SurfaceRule& r : m.rules) {
    o << "        {";
    for (int j = 0; j < 2; ++j) {
      const double* c = r.consequent[j];
      o << (j == 0 ? "{" : ", {") << float_literal(c[0]) << ", " << float_literal(c[1]) << ", "
        << float_literal(c[2]) << ", " << float_literal(c[3]) << "}";
    }
    o << "},\n";
  }
  o << "    },\n    {" << float_literal(h.fallback_duty_pct[0]) << ", "
    << float_literal(h.fallback_duty_pct[1]) << "},\n};\n\n}  // namespace fw\n\n#endif  // "
    << guard << "\n";
  return o.str();
}

}  // namespace design
