#include "bicopter/report/reproduction.hpp"

#include <cmath>

#include "sim/metric_fields.hpp"

namespace bicopter {

namespace {

// The metrics the headline and the checks compare with the paper's: rows of kPaperMetrics.
const MetricRow& row_of(const char* key) {
  for (const MetricRow& m : kPaperMetrics) {
    if (std::string(m.key) == key) return m;
  }
  return kPaperMetrics[0];
}

bool has_paper_figure(const PaperResults& paper, const std::string& id) {
  const auto e = paper.experiments.find(id);
  return e != paper.experiments.end() && !e->second.metrics.empty();
}

std::string met_cell(const Verdict& v) {
  if (v.pass()) return "met";
  std::string s = "**not met**:";
  for (const Check& c : v.checks) {
    if (!c.pass) s += " " + c.criterion + ";";
  }
  s.pop_back();
  return s;
}

std::string values_cell(const Verdict& v) {
  std::string s;
  for (const Check& c : v.checks) {
    // The criterion's left-hand side ("RMSE" of "RMSE ≤ 0.2049°") names the value.
    const std::string name = c.criterion.substr(0, c.criterion.find(" ≤"));
    s += (s.empty() ? "" : ", ") + name + " " + format_number("%.4g", c.value);
  }
  return s;
}

std::string criteria_cell(const Verdict& v) {
  std::string s;
  for (const Check& c : v.checks) s += (s.empty() ? "" : ", ") + c.criterion;
  return s;
}

// The Monte Carlo batches of one suite, as one convergence verdict over all their trials.
struct BatchTotals {
  int trials = 0, contacts = 0, true_within = 0, estimate_within = 0, converged = 0;
  double window_s = 0.0;  ///< the batches' steady window (the last one's: the suite's share one)
};

BatchTotals batch_totals(const SuiteRun& run) {
  BatchTotals n;
  for (const ExperimentOutcome& o : run.outcomes) {
    if (!o.stability) continue;
    const StabilityCount& s = *o.stability;
    n.trials += s.trials;
    n.contacts += s.stop_contacts;
    n.true_within += s.trials - s.true_misses;
    n.estimate_within += s.trials - s.estimate_misses;
    n.converged += s.converged;
    n.window_s = s.window_s;
  }
  return n;
}

// "|e| < 1° over the last 1 s"
std::string window_criterion(const Targets& t, double window_s) {
  return "|e| < " + format_number("%g", t.mc_final_error_deg) + "° over the last " +
         format_number("%g", window_s) + " s";
}

Verdict convergence(const BatchTotals& n, const Targets& t) {
  Verdict v;
  if (n.trials == 0) return v;
  const std::string all = " = " + std::to_string(n.trials);
  const std::string within = window_criterion(t, n.window_s);
  v.checks.push_back(
      {"trials touching a stop = 0", static_cast<double>(n.contacts), n.contacts == 0});
  v.checks.push_back({"trials with estimate " + within + all,
                      static_cast<double>(n.estimate_within), n.estimate_within == n.trials});
  v.checks.push_back({"trials with true " + within + all, static_cast<double>(n.true_within),
                      n.true_within == n.trials});
  return v;
}

}  // namespace

Targets paper_limits(const PaperResults& paper, const std::string& id) {
  Targets t = paper.targets;
  auto take = [&](const char* key, double& limit) {
    const PaperValue* p = paper.find(id, key);
    if (p != nullptr && p->value) limit = *p->value;
  };
  take("rmse_deg", t.tracking_rmse_deg);
  take("overshoot_pct", t.tracking_overshoot_pct);
  take("steady_state_error_deg", t.tracking_steady_state_error_deg);
  take("max_abs_error_deg", t.tracking_max_abs_error_deg);
  return t;
}

std::vector<ReproductionCheck> reproduction_checks(const std::vector<BenchRun>& runs,
                                                   const PaperResults& paper) {
  std::vector<ReproductionCheck> out;
  for (const BenchRun& b : runs) {
    Verdict all_cases;
    for (const ExperimentOutcome& o : b.run.outcomes) {
      if (o.spec.kind != ExperimentKind::Tracking) continue;
      const Verdict v = check_tracking(o.result.estimate, paper_limits(paper, o.spec.id));
      out.push_back(
          {b.bench_label, b.run.label, o.spec.id + " on the estimate", v, values_cell(v)});
      all_cases.checks.push_back({o.spec.id, v.pass() ? 1.0 : 0.0, v.pass()});
    }
    if (!all_cases.checks.empty()) {
      int met = 0;
      for (const Check& c : all_cases.checks) met += c.pass ? 1 : 0;
      out.push_back(
          {b.bench_label, b.run.label,
           "every tracking case at least as good as the paper (estimate)", all_cases,
           std::to_string(met) + " of " + std::to_string(all_cases.checks.size()) + " cases met"});
    }
    const BatchTotals n = batch_totals(b.run);
    const Verdict mc = convergence(n, paper.targets);
    if (!mc.checks.empty()) {
      const std::string of = "/" + std::to_string(n.trials);
      out.push_back({b.bench_label, b.run.label,
                     "all " + std::to_string(n.trials) + " Monte Carlo trials converged", mc,
                     "converged " + std::to_string(n.converged) + of + ": stop contacts " +
                         std::to_string(n.contacts) + "; estimate within " +
                         std::to_string(n.estimate_within) + of + "; true within " +
                         std::to_string(n.true_within) + of});
    }
  }
  return out;
}

void add_headline_section(Document& doc, const std::vector<BenchRun>& runs,
                          const PaperResults& paper) {
  doc.heading(2, "The paper's figures against ours, on the estimate");
  doc.paragraph(
      "Like with like: the paper's figures were read from its rig's MPU6050, so ours are on the "
      "simulated estimate θ̂ (the firmware's complementary-filter angle, what the same IMU would "
      "report on the simulated bar); the paper's figure is in brackets (— where it reports "
      "none). After the slash, the same metric on the simulated true angle: what the IMU hides. "
      "Monte Carlo rows are mean ± std over the trials. Every experiment for which the paper "
      "reports a figure, on every bench, under every controller.");
  const char* keys[] = {"rmse_deg",          "overshoot_pct", "steady_state_error_deg",
                        "max_abs_error_deg", "iae_deg_s",     "settling_time_s"};
  std::vector<std::string> header = {"bench", "controller", "experiment"};
  for (const char* k : keys) {
    const MetricRow& m = row_of(k);
    header.push_back(std::string(m.label) + " [" + m.unit + "] estimate (paper) / true");
  }
  std::vector<std::vector<std::string>> rows;
  for (const BenchRun& b : runs) {
    for (const ExperimentOutcome& o : b.run.outcomes) {
      if (!has_paper_figure(paper, o.spec.id)) continue;
      std::vector<std::string> row = {
          b.bench_label, b.run.label,
          "[" + o.spec.id + "](#" + anchor_of(experiment_heading(b.place, o.spec.id)) + ")"};
      for (const char* k : keys) {
        const MetricRow& m = row_of(k);
        const PaperValue* p = paper.find(o.spec.id, k);
        row.push_back(value_cell(o.result, m, true) + " (" + (p ? p->display() : "—") + ") / " +
                      value_cell(o.result, m, false));
      }
      rows.push_back(row);
    }
  }
  doc.table(header, rows);
}

// What the checks compare, said above their table.
constexpr const char* kChecksIntro =
    "Computed from the numbers above. Tracking: each case on the estimate against the paper's "
    "figure for that case (RMSE, overshoot, steady error, max |e|; where the paper gives no "
    "figure for a case, the project's target from data/paper_results.toml). Monte Carlo: every "
    "trial of every batch converged — no contact with a stop, and |e| below the limit at every "
    "sample of the trial's steady window (its last metrics.steady_window_s), on the estimate and "
    "on the true angle, so a limit cycle that crosses zero at the last sample does not pass (the "
    "true angle carries the calibration's residuals, which no controller fed by the estimate can "
    "remove).";

void add_checks_section(Document& doc, const std::vector<ReproductionCheck>& checks) {
  if (checks.empty()) return;
  doc.heading(2, "Checks of the reproduction");
  doc.paragraph(kChecksIntro);
  std::vector<std::vector<std::string>> rows;
  for (const ReproductionCheck& c : checks) {
    rows.push_back(
        {c.bench, c.controller, c.what, criteria_cell(c.verdict), c.ours, met_cell(c.verdict)});
  }
  doc.table({"bench", "controller", "check", "criteria", "ours", "result"}, rows);
}

// Where the batches' parameters come from, said above their table.
constexpr const char* kMonteCarloIntro =
    "Each trial draws the bar's, the rotors' and the sensor's physical parameters around "
    "the bench: its own value times a factor (offsets and pulses: plus an offset) spanning "
    "docs/plant.md §10's range relative to the reference bench; the sensor's datasheet "
    "offsets are drawn from the same ranges on every bench. The rig's configuration (ESC frame "
    "rate and pulse resolution, DLPF, filter α, command mapping) is the bench's in every trial, "
    "as a rig flies its firmware's settings. The drawn physical offsets of the sensor are "
    "calibrated away before each trial, as the firmware does. Mean ± std over the trials.";

void add_monte_carlo_section(Document& doc, const std::vector<BenchRun>& runs,
                             const PaperResults& paper) {
  std::vector<std::vector<std::string>> rows;
  double window_s = 0.0;
  for (const BenchRun& b : runs) {
    for (const ExperimentOutcome& o : b.run.outcomes) {
      if (!o.stability) continue;
      const StabilityCount& s = *o.stability;
      window_s = s.window_s;
      const std::string n = "/" + std::to_string(s.trials);
      const PaperValue* se = paper.find(o.spec.id, "steady_state_error_deg");
      rows.push_back(
          {b.bench_label, b.run.label, o.spec.id, value_cell(o.result, row_of("rmse_deg"), true),
           value_cell(o.result, row_of("rmse_deg"), false),
           value_cell(o.result, row_of("steady_state_error_deg"), true) + " (" +
               (se ? se->display() : "—") + ")",
           std::to_string(s.stop_contacts), std::to_string(s.trials - s.estimate_misses) + n,
           std::to_string(s.trials - s.true_misses) + n, std::to_string(s.converged) + n});
    }
  }
  if (rows.empty()) return;
  const std::string within = window_criterion(paper.targets, window_s);
  doc.heading(2, "Monte Carlo statistics");
  doc.paragraph(kMonteCarloIntro);
  doc.table({"bench", "controller", "batch", "RMSE estimate [°]", "RMSE true [°]",
             "SE estimate [°] (paper)", "stop contacts", "estimate " + within, "true " + within,
             "converged"},
            rows);
}

nlohmann::json checks_json(const std::vector<ReproductionCheck>& checks) {
  nlohmann::json out = nlohmann::json::array();
  for (const ReproductionCheck& c : checks) {
    nlohmann::json items = nlohmann::json::array();
    for (const Check& k : c.verdict.checks) {
      items.push_back(
          {{"criterion", k.criterion},
           {"value", std::isfinite(k.value) ? nlohmann::json(k.value) : nlohmann::json()},
           {"pass", k.pass}});
    }
    out.push_back({{"bench", c.bench},
                   {"controller", c.controller},
                   {"check", c.what},
                   {"met", c.verdict.pass()},
                   {"ours", c.ours},
                   {"criteria", items}});
  }
  return out;
}

}  // namespace bicopter
