#include "infer/report.hpp"

#include <cmath>
#include <cstdio>

#include "bicopter/report/document.hpp"

namespace infer {

namespace {

using bicopter::format_number;

std::string percent(double relative) { return format_number("%+.1f %%", 100.0 * relative); }

std::string figure_value(double v, double spread) {
  if (!std::isfinite(v)) return "none";
  return spread > 0.0 ? format_number("%.4g", v) + " ± " + format_number("%.3g", spread)
                      : format_number("%.4g", v);
}

struct Count {
  int within = 0, total = 0;
};

Count count(const Inference& r, Role role) {
  Count c;
  for (const Figure& f : r.figures) {
    if (f.role != role) continue;
    ++c.total;
    c.within += f.within() ? 1 : 0;
  }
  return c;
}

void figure_table(std::string& s, const std::vector<Figure>& start,
                  const std::vector<Figure>& best) {
  s += "| experiment | metric | role | paper | start bench | inferred bench | residual | "
       "tolerance | within |\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < best.size(); ++i) {
    const Figure& f = best[i];
    const std::string metric =
        f.simulated == f.metric ? f.metric : f.metric + " (as " + f.simulated + ")";
    s += "| " + f.experiment + " | " + metric + (f.upper_bound ? ", at most" : "") + " | " +
         to_string(f.role) + " | " + figure_value(f.target, f.target_spread) + " | " +
         figure_value(start[i].got, start[i].got_spread) + " (" + percent(start[i].residual()) +
         ") | " + figure_value(f.got, f.got_spread) + " | " + percent(f.residual()) + " | " +
         format_number("±%.0f %%", 100.0 * f.tolerance()) + " | " +
         (f.within() ? "yes" : "**no**") + " |\n";
  }
}

const fit::Estimate& estimate_of(const Inference& r, std::size_t j) {
  return r.fit.uncertainty.estimates[j];
}

}  // namespace

std::string summary_line(const Inference& r) {
  const Count c = count(r, Role::Calibration), v = count(r, Role::Validation);
  return std::to_string(c.within) + " of " + std::to_string(c.total) +
         " calibration figures within 10 %, " + std::to_string(v.within) + " of " +
         std::to_string(v.total) + " validation figures within 20 % (or the paper's spread)";
}

std::string report_markdown(const Problem& p, const Options& o, const Inference& r,
                            const std::string& command_line) {
  std::string s = "# Bench inference from the paper's figures\n\n`" + command_line + "`\n\n";
  s += "**Simulation, not measurement.** Every figure below that is not the paper's was "
       "simulated on a candidate bench; the inferred bench is the candidate whose simulated "
       "figures come closest to the paper's calibration figures, within physical priors. It is "
       "a bench consistent with the paper's reports, not the paper's rig measured.\n\n";
  s += "Method (docs/infer.md): for every candidate the paper's e-only controller (the design "
       "file's 15 terms on e, rate and integral coefficients 0) is designed by the control-curve "
       "method, rotor 2's curve compensating the candidate's rotor mismatch; the calibration "
       "experiments run on the candidate and their metrics are taken on the estimate, as the "
       "paper's come from its IMU. The forced-rotor runs are fitted in the **" +
       std::string(to_string(o.reading)) +
       "** reading; the other reading's runs are shown, not fitted. Optimisation: "
       "fit::least_squares over the " +
       std::to_string(r.fit.residuals.size()) + " calibration residuals (";
  for (std::size_t i = 0; i < r.fit.minimum.stop_reasons.size(); ++i)
    s += (i ? "; " : "") + r.fit.minimum.stop_reasons[i];
  s += ", " + std::to_string(r.fit.minimum.evals) + " evaluations, seed " + std::to_string(o.seed) +
       "). Calibration cost Σ r² " + format_number("%.5g", r.fit.minimum.start_cost) +
       " at the start bench, " + format_number("%.5g", r.best_cost) + " inferred. Run time " +
       format_number("%.0f", r.seconds) + " s.\n\n";
  s += "**Result: " + summary_line(r) + ".**\n\n";

  s += "## Parameters\n\n| parameter | start | inferred | σ | σ/\\|x\\| | prior | source |\n"
       "|---|---|---|---|---|---|---|\n";
  for (std::size_t j = 0; j < p.unknowns.size(); ++j) {
    const Unknown& u = p.unknowns[j];
    const fit::Estimate& e = estimate_of(r, j);
    s += "| `" + u.prior.name + "` | " + format_number("%.4g", u.prior.start) + " | " +
         format_number("%.4g", e.value) + " | " + format_number("%.3g", e.sigma) + " | " +
         format_number("%.1f %%", 100.0 * e.relative_sigma) + (e.at_bound ? " (at bound)" : "") +
         (e.identified ? "" : " (not identified)") + " | [" + format_number("%.4g", u.prior.lower) +
         ", " + format_number("%.4g", u.prior.upper) + "] " + u.unit + " | " + u.prior.source +
         " |\n";
  }

  s += "\n## Figures\n\nResidual = (simulated − paper)/paper on the estimate; for a bound "
       "(\"at most\") only an excess counts. The start bench's value and residual are in the "
       "fifth column. A batch shows its trials' mean ± std.\n\n";
  figure_table(s, r.start_figures, r.figures);

  s += "\n## What the figures pin down\n\n### Jacobian at the optimum\n\nσ from the "
       "calibration residuals' Jacobian, cov = σ²(JᵀJ)⁻¹ with σ² = Σr²/(m − p): the residuals "
       "are model misfit, not measurement noise, so σ says how far a parameter can move before "
       "the misfit grows by its own size, not a confidence interval. A singular direction far "
       "below the first is a combination the figures leave free.\n\n```\n" +
       fit::table(r.fit.uncertainty) + "```\n\n";
  s += "### One at a time\n\nEach parameter moved by 10 % of its search range (logarithmic) "
       "from the inferred value, the others kept: the calibration cost there (inferred: " +
       format_number("%.5g", r.best_cost) +
       "). A parameter whose moves leave the cost nearly unchanged is free.\n\n"
       "| parameter | −10 % value | cost | +10 % value | cost | largest rise |\n"
       "|---|---|---|---|---|---|\n";
  for (const ProfilePoint& pp : r.profile) {
    const double rise = std::fmax(pp.lower_cost, pp.upper_cost) - r.best_cost;
    s += "| `" + pp.name + "` | " + format_number("%.4g", pp.lower_value) + " | " +
         format_number("%.4g", pp.lower_cost) + " | " + format_number("%.4g", pp.upper_value) +
         " | " + format_number("%.4g", pp.upper_cost) + " | " + format_number("%+.3g", rise) +
         " |\n";
  }
  return s;
}

std::map<std::string, std::string> bench_sources(const Problem& p, const Inference& r) {
  std::map<std::string, std::string> m;
  for (std::size_t j = 0; j < p.unknowns.size(); ++j) {
    const Unknown& u = p.unknowns[j];
    const fit::Estimate& e = r.fit.uncertainty.estimates[j];
    const std::string text =
        "inferred: " + u.prior.name + " = " + format_number("%.4g", e.value) +
        (e.identified ? " ± " + format_number("%.2g", e.sigma) : " (not pinned)") + "; prior [" +
        format_number("%.4g", u.prior.lower) + ", " + format_number("%.4g", u.prior.upper) + "] " +
        u.unit + ": " + u.prior.source;
    for (const std::string& key : u.keys) m[key] = text;
  }
  return m;
}

}  // namespace infer
