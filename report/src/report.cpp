#include "bicopter/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <utility>

#include "bicopter/report/goals_section.hpp"
#include "bicopter/report/svg_chart.hpp"
#include "bicopter/report/tuning_ranking.hpp"
#include "sim/metric_fields.hpp"

namespace bicopter {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double metric(const ExperimentOutcome& o, const char* key) {
  return sim::metric_value(o.result.truth, key);
}

std::string verdict_cell(const ExperimentOutcome& o) {
  if (o.verdict.checks.empty()) return "no target";
  return o.verdict.pass() ? "**pass**" : "**" + o.verdict.summary() + "**";
}

Series series(std::string label, const std::vector<double>& x, const std::vector<double>& y,
              bool dashed = false) {
  return {std::move(label), x, y, dashed};
}

std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) d[k] = a[k] - b[k];
  return d;
}

void add_figure(Document& doc, const std::string& caption, const Chart& chart,
                const std::string& file) {
  doc.figure(caption, render_svg(chart), "figures/" + file);
}

std::string links(const ExperimentOutcome& o, const std::string& dir) {
  std::string s = "Files: ";
  const char* files[] = {"trace.csv", "metrics.json", "manifest.json", "angle.svg",   "angle.png",
                         "error.svg", "error.png",    "commands.svg",  "commands.png"};
  bool first = true;
  for (const char* f : files) {
    s += (first ? "" : ", ") + std::string("[") + f + "](" + dir + "/" + f + ")";
    first = false;
  }
  if (o.result.trials > 0) s += ", [trials.csv](" + dir + "/trials.csv)";
  return s + ".";
}

}  // namespace

std::string value_cell(const ExperimentResult& r, const MetricRow& m, bool estimate) {
  const std::string v =
      format_number(m.format, sim::metric_value(estimate ? r.estimate : r.truth, m.key));
  if (r.trials == 0) return v;
  const sim::Metrics& sd = (estimate ? r.estimate_spread : r.truth_spread).std;
  return v + " ± " + format_number(m.format, sim::metric_value(sd, m.key));
}

std::string run_dir(const SuiteRun& run, const std::string& id) {
  return "compare/" + run.label + "/" + id;
}

std::string host_cpu() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown host";
}

std::string experiment_heading(const RunPlace& place, const std::string& id) {
  return id + " — " + place.title;
}

void add_reproduce_sections(Document& doc, const SuiteRun& run, const PaperResults& paper,
                            const RunPlace& place) {
  doc.heading(2, place.title);
  // Summary table first.
  doc.heading(3, "Summary — " + place.title);
  doc.paragraph(
      "Ours: true bar angle of the simulation (the estimate-based figures, what an IMU-based rig "
      "would report, are in each experiment's table). Paper: its reported experimental "
      "figures, in brackets; — where it reports nothing. Monte Carlo rows are mean ± std over "
      "the trials. The last column is computed against the project's targets (" +
      paper.targets_source + ").");
  std::vector<std::string> header = {"experiment"};
  for (const MetricRow& m : kPaperMetrics)
    header.push_back(std::string(m.label) + " [" + m.unit + "]");
  header.push_back("vs targets");
  std::vector<std::vector<std::string>> rows;
  for (const ExperimentOutcome& o : run.outcomes) {
    std::vector<std::string> row = {"[" + o.spec.id + "](#" +
                                    anchor_of(experiment_heading(place, o.spec.id)) + ")"};
    for (const MetricRow& m : kPaperMetrics) {
      const PaperValue* p = paper.find(o.spec.id, m.key);
      row.push_back(value_cell(o.result, m, false) + " (" + (p ? p->display() : "—") + ")");
    }
    row.push_back(verdict_cell(o));
    rows.push_back(row);
  }
  doc.table(header, rows);

  for (const ExperimentOutcome& o : run.outcomes) {
    const std::string& id = o.spec.id;
    const std::string dir = place.dir + "/" + id;
    const std::string figure = place.tag + "_" + id;
    doc.heading(3, experiment_heading(place, id));
    doc.paragraph("**" + o.spec.title + "** — scenario [scenarios/" + id + ".toml](" + dir +
                  "/manifest.json) under " + run.label +
                  (o.result.trials > 0 ? "; " + std::to_string(o.result.trials) +
                                             " trials, mean ± std (figures: trial 0)"
                                       : "") +
                  ".");
    std::vector<std::vector<std::string>> t;
    for (const MetricRow& m : kPaperMetrics) {
      const PaperValue* p = paper.find(id, m.key);
      t.push_back({std::string(m.label) + " [" + m.unit + "]", p ? p->display() : "not reported",
                   value_cell(o.result, m, false), value_cell(o.result, m, true),
                   p ? p->source : ""});
    }
    doc.table({"metric", "paper (its IMU, hardware)", "ours: true angle", "ours: estimate",
               "paper source"},
              t);
    if (!o.verdict.checks.empty()) {
      std::vector<std::vector<std::string>> c;
      for (const Check& k : o.verdict.checks)
        c.push_back({k.criterion, format_number("%.4g", k.value), k.pass ? "pass" : "**miss**"});
      doc.table({"target", "ours", "result"}, c);
    }
    if (o.stability) {
      const StabilityCount& s = *o.stability;
      const std::string limit = format_number("%g", paper.targets.mc_final_error_deg) + "°";
      doc.paragraph(
          "Converged trials: " + std::to_string(s.converged) + "/" + std::to_string(s.trials) +
          " — no hard-stop contact, and |e| < " + limit + " at every sample of the trial's last " +
          format_number("%g", s.window_s) +
          " s (the steady window) on the true angle and on "
          "the estimate. Hard-stop contact in " +
          std::to_string(s.stop_contacts) + ", |e| ≥ " + limit +
          " in that window on the true angle in " + std::to_string(s.true_misses) +
          " and on the estimate (what the rig's IMU would show) in " +
          std::to_string(s.estimate_misses) +
          "; the true angle also carries the estimate's own error (calibration residuals, "
          "vibration), which no controller fed by the estimate can remove.");
    }
    const auto e = paper.experiments.find(id);
    if (e != paper.experiments.end() && !e->second.notes.empty()) {
      std::vector<std::string> notes;
      for (const std::string& n : e->second.notes) notes.push_back("Paper: " + n);
      doc.bullets(notes);
    }

    const sim::Trace& tr = o.result.trace;
    Chart angle{id + ": angle", "time [s]", "angle [deg]", {}};
    angle.series = {series("reference", tr.t_s, tr.reference_deg, true),
                    series("true angle", tr.t_s, tr.theta_deg),
                    series("estimate", tr.t_s, tr.theta_est_deg)};
    add_figure(doc, id + ": reference, true angle and estimate", angle, figure + "_angle.svg");
    Chart error{id + ": tracking error", "time [s]", "error [deg]", {}};
    error.series = {series("true", tr.t_s, difference(tr.reference_deg, tr.theta_deg)),
                    series("estimate", tr.t_s, difference(tr.reference_deg, tr.theta_est_deg))};
    add_figure(doc, id + ": tracking error θd − θ", error, figure + "_error.svg");
    if (o.spec.kind == ExperimentKind::Tracking) {
      Chart v{id + ": Lyapunov function V = ½Jθ'² + ½kθ²", "time [s]", "V [J]", {}};
      v.series = {series("V", tr.t_s, tr.energy_j)};
      add_figure(doc, id + ": V on the true state (paper §2.2, Eq. 6)", v,
                 figure + "_lyapunov_v.svg");
      Chart vd{id + ": V' = −bθ'² + uθ'", "time [s]", "V' [W]", {}};
      vd.series = {series("V'", tr.t_s, tr.energy_rate_w)};
      add_figure(doc, id + ": V' on the true state (paper Eq. 9; u = L(F1 − F2))", vd,
                 figure + "_lyapunov_vdot.svg");
    }
    doc.paragraph(links(o, dir));
  }
}

std::size_t pick_reference(const std::vector<SuiteRun>& runs, const std::string& preferred) {
  std::error_code ec;
  const std::filesystem::path want = std::filesystem::weakly_canonical(preferred, ec);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (std::filesystem::weakly_canonical(runs[i].profile, ec) == want) return i;
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].kind == "tsk") return i;
  }
  return 0;
}

namespace {

struct Scored {
  const char* name;
  const char* unit;
  const char* format;
  double (*get)(const ExperimentOutcome&, const char* key);
  const char* key;
};

double from_metrics(const ExperimentOutcome& o, const char* key) { return metric(o, key); }
double converged_pct(const ExperimentOutcome& o, const char*) {
  return o.stability && o.stability->trials > 0
             ? 100.0 * o.stability->converged / o.stability->trials
             : kNaN;
}

// The paper's metrics (kPaperMetrics) and the control effort.
const std::vector<Scored>& scored() {
  static const std::vector<Scored> all = [] {
    std::vector<Scored> v;
    for (const MetricRow& m : kPaperMetrics)
      v.push_back({m.short_label, m.unit, m.format, from_metrics, m.key});
    v.push_back({"effort (Σ|Δu|)", "%", "%.1f", from_metrics, "effort_variation_pct"});
    v.push_back({"chatter (Δu RMS)", "%", "%.2f", from_metrics, "effort_delta_rms_pct"});
    v.push_back({"effort > 5 Hz", "%", "%.1f", from_metrics, "effort_hf_pct"});
    return v;
  }();
  return all;
}

double worst_if_missing(double v) { return std::isfinite(v) ? v : kInf; }

}  // namespace

std::string wins_and_losses(const std::vector<SuiteRun>& runs, std::size_t ref,
                            const std::string& id) {
  const ExperimentOutcome* mine = runs[ref].find(id);
  if (mine == nullptr || runs.size() < 2) return "";
  const std::string& me = runs[ref].label;
  std::vector<std::string> wins, losses, ties;
  auto judge = [&](const char* name, const char* unit, const char* format, double my_value,
                   auto other_value, bool higher_is_better) {
    double best = higher_is_better ? -kInf : kInf;
    std::string best_label;
    bool any = std::isfinite(my_value);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (i == ref) continue;
      const ExperimentOutcome* o = runs[i].find(id);
      if (o == nullptr) continue;
      const double v = other_value(*o);
      any = any || std::isfinite(v);
      const double score = higher_is_better ? (std::isfinite(v) ? v : -kInf) : worst_if_missing(v);
      if (higher_is_better ? score > best : score < best) {
        best = score;
        best_label = runs[i].label;
      }
    }
    if (!any || best_label.empty()) return;
    const double mine_score = higher_is_better ? (std::isfinite(my_value) ? my_value : -kInf)
                                               : worst_if_missing(my_value);
    const std::string detail = std::string(name) + " (" + format_number(format, my_value) + " vs " +
                               format_number(format, best) + " " + unit + ", " + best_label + ")";
    if (mine_score == best) {
      ties.push_back(detail);
    } else if (higher_is_better ? mine_score > best : mine_score < best) {
      wins.push_back(detail);
    } else {
      losses.push_back(detail);
    }
  };
  if (mine->spec.kind == ExperimentKind::MonteCarlo) {
    judge(
        "converged trials", "%", "%.0f", converged_pct(*mine, ""),
        [](const ExperimentOutcome& o) { return converged_pct(o, ""); }, true);
    judge(
        "mean RMSE", "°", "%.4f", metric(*mine, "rmse_deg"),
        [](const ExperimentOutcome& o) { return metric(o, "rmse_deg"); }, false);
  } else {
    for (const Scored& s : scored()) {
      judge(
          s.name, s.unit, s.format, s.get(*mine, s.key),
          [&s](const ExperimentOutcome& o) { return s.get(o, s.key); }, false);
    }
  }
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i == 0 ? "" : "; ") + v[i];
    return s;
  };
  std::string s = "**" + id + "**: " + me;
  s += wins.empty() ? " wins on nothing" : " wins on " + join(wins);
  s += losses.empty() ? "; loses on nothing" : "; loses on " + join(losses);
  if (!ties.empty()) s += "; ties on " + join(ties);
  return s + " (each against the best of the other controllers).";
}

void add_comparison_sections(Document& doc, const std::vector<SuiteRun>& runs,
                             std::size_t reference, const PaperResults& paper,
                             const std::vector<TuningRank>& tunings) {
  doc.heading(2, "Comparison of controllers (simulation)");
  std::vector<std::string> names;
  for (const SuiteRun& r : runs) names.push_back(r.label + " (" + r.kind + ", " + r.profile + ")");
  doc.paragraph(
      "Every controller on the same simulated plant, trajectories, disturbances, seeds "
      "and metrics (true bar angle). Controllers: " +
      [&] {
        std::string s;
        for (std::size_t i = 0; i < names.size(); ++i) s += (i ? "; " : "") + names[i];
        return s;
      }() +
      ". The sentences below are about " + runs[reference].label + ".");
  // The ranked first, by rank, then the others in the order given.
  std::vector<std::size_t> order(runs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto place = [&](std::size_t i) { return tunings[i].rank == 0 ? runs.size() : tunings[i].rank; };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return place(a) < place(b); });
  std::vector<std::vector<std::string>> tuning;
  for (std::size_t i : order) {
    const TuningRank& t = tunings[i];
    tuning.push_back(
        {t.rank == 0 ? "—" : std::to_string(t.rank), runs[i].label,
         t.record.summary() + (t.not_ranked.empty() ? "" : " (not ranked: " + t.not_ranked + ")")});
  }
  doc.paragraph(
      "How each controller's settings were chosen, from its profile's header. The ranking is by "
      "the cost the tuning reached, among the controllers tuned on this bench with the same cost "
      "(signal, scenarios and weights, cost terms and constraints: the cost most of them share, "
      "as the baselines' specs in tuning/ do); a cost reached on another bench or by another "
      "cost does not compare with theirs, so those controllers follow, unranked, with the "
      "reason:");
  doc.table({"rank", "controller", "tuning"}, tuning);
  add_goals_section(doc, runs, tunings);
  doc.bullets(
      {"**Control effort** = Σ_k |u1_k − u1_{k−1}| + |u2_k − u2_{k−1}| over the trial, in % of "
       "the command mapping (samples under a forced-rotor disturbance left out); **chatter** = "
       "RMS of the change of the differential duty u1 − u2 per control period; **effort > 5 Hz** "
       "= the share of u1 − u2's power above 5 Hz, beyond what the bar follows (docs/simulator.md, "
       "\"Metrics\"). The RMS of u1 − u2 is in compare.json/summary.json.",
       "**Cost per step** = wall-clock time of one controller update() measured in-process on "
       "this host (" +
           host_cpu() +
           "), replaying the controller's own (reference, estimate) sequence of the first "
           "tracking case; median of 21 passes. It is host time, not the ESP32's (the paper "
           "measured 387.8 µs per cycle on its ESP32)."});

  if (runs.size() > 1) {
    // The cost sentence: the reference against the cheapest other controller.
    std::size_t cheapest = reference == 0 ? 1 : 0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      if (i != reference &&
          worst_if_missing(runs[i].update_ns) < worst_if_missing(runs[cheapest].update_ns))
        cheapest = i;
    }
    const double mine = runs[reference].update_ns, best = runs[cheapest].update_ns;
    const char* verdict = worst_if_missing(mine) < worst_if_missing(best)   ? "wins"
                          : worst_if_missing(mine) > worst_if_missing(best) ? "loses"
                                                                            : "ties";
    doc.paragraph("**Cost per step**: " + runs[reference].label + " " + verdict + " (" +
                  format_number("%.0f", mine) + " ns vs " + format_number("%.0f", best) +
                  " ns per update, " + runs[cheapest].label + ").");
  }
  std::vector<std::string> header = {"controller"};
  for (const Scored& s : scored()) header.push_back(std::string(s.name) + " [" + s.unit + "]");
  header.push_back("cost [ns/update]");
  header.push_back("run");
  for (const ExperimentOutcome& ro : runs[reference].outcomes) {
    const std::string& id = ro.spec.id;
    if (ro.spec.kind == ExperimentKind::MonteCarlo) continue;
    doc.heading(3, "Comparison: " + id + (id == "track_10" ? " (Table 9-style)" : ""));
    std::vector<std::vector<std::string>> rows;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const ExperimentOutcome* o = runs[i].find(id);
      if (o == nullptr) continue;
      std::vector<std::string> row = {runs[i].label};
      for (const Scored& s : scored()) row.push_back(format_number(s.format, s.get(*o, s.key)));
      row.push_back(format_number("%.0f", runs[i].update_ns));
      const std::string dir = run_dir(runs[i], id);
      row.push_back("[" + dir + "](" + dir + "/metrics.json)");
      rows.push_back(row);
    }
    doc.table(header, rows);
    const std::string sentence = wins_and_losses(runs, reference, id);
    if (!sentence.empty()) doc.paragraph(sentence);
  }

  // Monte Carlo convergence.
  doc.heading(3, "Comparison: Monte Carlo convergence");
  std::vector<std::vector<std::string>> mc;
  std::vector<std::string> mc_sentences;
  double window_s = kNaN;
  for (const ExperimentOutcome& ro : runs[reference].outcomes) {
    if (ro.spec.kind != ExperimentKind::MonteCarlo) continue;
    for (const SuiteRun& r : runs) {
      const ExperimentOutcome* o = r.find(ro.spec.id);
      if (o == nullptr || !o->stability) continue;
      const StabilityCount& s = *o->stability;
      window_s = s.window_s;
      mc.push_back({ro.spec.id, r.label,
                    std::to_string(s.converged) + "/" + std::to_string(s.trials) + " (" +
                        format_number("%.0f", converged_pct(*o, "")) + " %)",
                    std::to_string(s.stop_contacts), std::to_string(s.true_misses),
                    std::to_string(s.estimate_misses),
                    value_cell(o->result, kPaperMetrics[0], false),
                    value_cell(o->result, kPaperMetrics[1], false)});
    }
    const std::string sentence = wins_and_losses(runs, reference, ro.spec.id);
    if (!sentence.empty()) mc_sentences.push_back(sentence);
  }
  if (mc.empty()) {
    doc.paragraph("No Monte Carlo batch was run.");
  } else {
    const std::string limit = format_number("%g", paper.targets.mc_final_error_deg) + "°";
    const std::string window = format_number("%g", window_s) + " s";
    doc.paragraph("A trial converged when it touched no hard stop and |e| stayed below " + limit +
                  " over its whole last " + window +
                  " (the steady window), on the true angle and on the estimate: a limit cycle "
                  "that crosses zero at the last sample is not converged.");
    doc.table({"batch", "controller", "converged", "hard-stop contacts",
               "true |e| ≥ " + limit + " (last " + window + ")",
               "estimate |e| ≥ " + limit + " (last " + window + ")", "RMSE [°]", "IAE [°·s]"},
              mc);
    for (const std::string& s : mc_sentences) doc.paragraph(s);
  }

  // Overlays.
  for (const char* id :
       {"track_10", "track_20", "robust_rotor1_high", "robust_rotor2_high", "robust_alternating"}) {
    const ExperimentOutcome* ro = runs[reference].find(id);
    if (ro == nullptr) continue;
    Chart angle{std::string(id) + ": angle, all controllers", "time [s]", "angle [deg]", {}};
    Chart error{std::string(id) + ": error, all controllers", "time [s]", "error [deg]", {}};
    angle.series.push_back(
        series("reference", ro->result.trace.t_s, ro->result.trace.reference_deg, true));
    for (const SuiteRun& r : runs) {
      const ExperimentOutcome* o = r.find(id);
      if (o == nullptr) continue;
      const sim::Trace& tr = o->result.trace;
      angle.series.push_back(series(r.label, tr.t_s, tr.theta_deg));
      error.series.push_back(series(r.label, tr.t_s, difference(tr.reference_deg, tr.theta_deg)));
    }
    add_figure(doc, std::string(id) + ": true angle of every controller", angle,
               std::string("compare_") + id + "_angle.svg");
    add_figure(doc, std::string(id) + ": tracking error of every controller", error,
               std::string("compare_") + id + "_error.svg");
  }

  doc.heading(3, "The paper's Table 9 (literature values — not our results)");
  doc.paragraph(
      "Numbers as the paper reports them for other works, each on its own plant, "
      "trajectory and metric conventions, mostly in simulation. They are not comparable "
      "with each other or with the simulated tables above, and are kept apart from "
      "them.");
  std::vector<std::vector<std::string>> lit;
  for (const LiteratureRow& l : paper.literature)
    lit.push_back({l.ref, l.method, l.validation, l.rmse, l.iae, l.se, l.os, l.st, l.source});
  doc.table({"work", "method", "validation", "RMSE", "IAE", "SE", "OS", "ST", "source"}, lit);
}

namespace {

nlohmann::json effort_json(const ExperimentOutcome& o) {
  nlohmann::json e;
  for (const char* key :
       {"effort_variation_pct", "effort_rms_pct", "effort_delta_rms_pct", "effort_hf_pct"}) {
    const double v = metric(o, key);
    e[key] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  }
  return e;
}

}  // namespace

nlohmann::json experiments_json(const SuiteRun& run, const PaperResults& paper) {
  nlohmann::json out = nlohmann::json::object();
  for (const ExperimentOutcome& o : run.outcomes) {
    nlohmann::json e;
    e["kind"] = to_string(o.spec.kind);
    e["title"] = o.spec.title;
    e["trials"] = o.result.trials;
    e["metrics"] = metrics_json(o.result);
    e["effort"] = effort_json(o);
    if (o.verdict.checks.empty()) {
      e["pass"] = nullptr;
    } else {
      e["pass"] = o.verdict.pass();
      for (const Check& c : o.verdict.checks) {
        e["checks"].push_back(
            {{"criterion", c.criterion},
             {"value", std::isfinite(c.value) ? nlohmann::json(c.value) : nlohmann::json()},
             {"pass", c.pass}});
      }
    }
    if (o.stability) {
      e["stability"] = {{"converged", o.stability->converged},
                        {"trials", o.stability->trials},
                        {"stop_contacts", o.stability->stop_contacts},
                        {"true_final_misses", o.stability->true_misses},
                        {"estimate_final_misses", o.stability->estimate_misses},
                        {"window_s", o.stability->window_s}};
    }
    nlohmann::json p = nlohmann::json::object();
    const auto pe = paper.experiments.find(o.spec.id);
    if (pe != paper.experiments.end()) {
      for (const auto& [key, v] : pe->second.metrics) {
        nlohmann::json x = {{"source", v.source}, {"display", v.display()}};
        if (v.value) x["value"] = *v.value;
        if (v.std) x["std"] = *v.std;
        p[key] = x;
      }
      e["paper_notes"] = pe->second.notes;
    }
    e["paper"] = p;
    out[o.spec.id] = e;
  }
  return out;
}

nlohmann::json comparison_json(const std::vector<SuiteRun>& runs, std::size_t reference,
                               const std::vector<TuningRank>& tunings) {
  nlohmann::json j;
  j["reference"] = runs.empty() ? "" : runs[reference].label;
  j["effort_definition"] =
      "the effort_* metrics of metrics.json (docs/simulator.md, Metrics), forced-rotor samples "
      "left out";
  j["cost_definition"] =
      "median over 21 passes of the host wall-clock ns per controller update(), in-process";
  j["host"] = host_cpu();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const SuiteRun& r = runs[i];
    const TuningRank& t = tunings[i];
    const TuningRecord& record = t.record;
    nlohmann::json c = {
        {"label", r.label},
        {"profile", r.profile},
        {"kind", r.kind},
        {"update_ns_median",
         std::isfinite(r.update_ns) ? nlohmann::json(r.update_ns) : nlohmann::json()},
        {"timed_on", r.timed_on},
        {"tuning", record.summary()}};
    c["tuned_cost"] =
        std::isfinite(record.tuned_cost) ? nlohmann::json(record.tuned_cost) : nlohmann::json();
    c["tuned_on_this_bench"] = t.on_bench;
    c["tuning_rank"] = t.rank == 0 ? nlohmann::json() : nlohmann::json(t.rank);
    c["not_ranked"] = t.not_ranked.empty() ? nlohmann::json() : nlohmann::json(t.not_ranked);
    for (const ExperimentOutcome& o : r.outcomes) {
      nlohmann::json e;
      for (const MetricRow& m : kPaperMetrics) {
        const double v = metric(o, m.key);
        e[m.key] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
      }
      e["effort"] = effort_json(o);
      if (o.stability) {
        e["converged"] = o.stability->converged;
        e["trials"] = o.stability->trials;
      }
      c["experiments"][o.spec.id] = e;
    }
    j["controllers"].push_back(c);
  }
  const std::size_t best = best_tsk(runs, tunings);
  j["best_tsk"] = best == runs.size() ? nlohmann::json() : nlohmann::json(runs[best].label);
  j["best_tsk_goals"] = nlohmann::json::array();
  if (best != runs.size()) {
    for (const GoalCheck& g : check_goals(runs, tunings, best))
      j["best_tsk_goals"].push_back(
          {{"goal", g.goal}, {"verdict", g.verdict}, {"figures", g.figures}});
  }
  return j;
}

}  // namespace bicopter
