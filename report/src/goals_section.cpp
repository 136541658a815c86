#include "bicopter/report/goals_section.hpp"

#include <cmath>
#include <limits>

#include "bicopter/report/tuning_ranking.hpp"

namespace bicopter {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The runs a goal is judged against: ranked, and not TSKs.
struct Field {
  const std::vector<SuiteRun>& runs;
  const std::vector<TuningRank>& tunings;
  std::size_t best;
  std::vector<std::size_t> baselines;
};

double truth(const ExperimentOutcome& o, const char* key) {
  return sim::metric_value(o.result.truth, key);
}
double estimate(const ExperimentOutcome& o, const char* key) {
  return sim::metric_value(o.result.estimate, key);
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i == 0 ? "" : ", ") + v[i];
  return s;
}

// Per experiment of `kind`: the best TSK's value of `get` against the lowest of `against`;
// met when no case is above it.
GoalCheck per_case(const Field& f, const std::vector<std::size_t>& against, ExperimentKind kind,
                   double (*get)(const ExperimentOutcome&, const char*), const char* key,
                   const char* format, const char* unit) {
  GoalCheck g;
  std::vector<std::string> above, within;
  for (const ExperimentOutcome& mine : f.runs[f.best].outcomes) {
    if (mine.spec.kind != kind) continue;
    double lowest = kInf;
    std::string who;
    for (std::size_t i : against) {
      const ExperimentOutcome* o = f.runs[i].find(mine.spec.id);
      const double v = o == nullptr ? kInf : get(*o, key);
      if (std::isfinite(v) && v < lowest) {
        lowest = v;
        who = f.runs[i].label;
      }
    }
    if (who.empty()) continue;
    const double v = get(mine, key);
    const std::string text = mine.spec.id + " " + format_number(format, v) + " vs " +
                             format_number(format, lowest) + " " + unit + " (" + who + ")";
    (std::isfinite(v) && v <= lowest ? within : above).push_back(text);
  }
  if (above.empty() && within.empty()) return {"", "not judged", "no baseline ran these cases"};
  g.verdict = above.empty() ? "met" : "missed";
  g.figures = above.empty() ? join(within) : "above in " + join(above);
  if (!above.empty() && !within.empty()) g.figures += "; at or below in " + join(within);
  return g;
}

GoalCheck shared_cost(const Field& f) {
  const double mine = f.tunings[f.best].record.tuned_cost;
  double lowest = kInf;
  std::string who;
  for (std::size_t i : f.baselines) {
    const double c = f.tunings[i].record.tuned_cost;
    if (std::isfinite(c) && c < lowest) {
      lowest = c;
      who = f.runs[i].label;
    }
  }
  if (who.empty()) return {"", "not judged", "no tuned baseline ranked on this bench"};
  const bool met = std::isfinite(mine) && mine <= lowest;
  return {"", met ? "met" : "missed",
          format_number("%.4g", mine) + " vs " + format_number("%.4g", lowest) + " (" + who +
              ", the lowest baseline; " + format_number("%+.2f", 100.0 * (mine / lowest - 1.0)) +
              " %)"};
}

GoalCheck estimate_rmse(const Field& f) {
  return per_case(f, f.baselines, ExperimentKind::Tracking, estimate, "rmse_deg", "%.4f", "°");
}

GoalCheck effort(const Field& f) {
  std::vector<std::size_t> pid;
  for (std::size_t i : f.baselines) {
    if (f.runs[i].kind == "pid") pid.push_back(i);
  }
  if (pid.empty()) return {"", "not judged", "no tuned PID ranked on this bench"};
  GoalCheck step =
      per_case(f, pid, ExperimentKind::Step, truth, "effort_variation_pct", "%.0f", "%");
  GoalCheck track =
      per_case(f, pid, ExperimentKind::Tracking, truth, "effort_variation_pct", "%.0f", "%");
  const bool met = step.verdict != "missed" && track.verdict != "missed";
  return {"", met ? "met" : "missed", step.figures + "; " + track.figures};
}

GoalCheck step_overshoot(const Field& f) {
  GoalCheck g;
  std::vector<std::string> cases;
  bool met = true;
  for (const ExperimentOutcome& mine : f.runs[f.best].outcomes) {
    if (mine.spec.kind != ExperimentKind::Step) continue;
    const double v = truth(mine, "overshoot_pct");
    met = met && std::isfinite(v) && v <= kStepOvershootBoundPct;
    double lowest = kInf;
    std::string who;
    for (std::size_t i : f.baselines) {
      const ExperimentOutcome* o = f.runs[i].find(mine.spec.id);
      const double b = o == nullptr ? kInf : truth(*o, "overshoot_pct");
      if (std::isfinite(b) && b < lowest) {
        lowest = b;
        who = f.runs[i].label;
      }
    }
    cases.push_back(
        mine.spec.id + " " + format_number("%.1f", v) + " % vs the bound " +
        format_number("%g", kStepOvershootBoundPct) + " %" +
        (who.empty() ? std::string()
                     : " (lowest baseline: " + format_number("%.1f", lowest) + " %, " + who + ")"));
  }
  if (cases.empty()) return {"", "not judged", "the step did not run"};
  return {"", met ? "met" : "missed", join(cases)};
}

}  // namespace

bool is_tsk_kind(const std::string& kind) { return kind.find("tsk") != std::string::npos; }

std::size_t best_tsk(const std::vector<SuiteRun>& runs, const std::vector<TuningRank>& tunings) {
  std::size_t best = runs.size();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (tunings[i].rank != 0 && is_tsk_kind(runs[i].kind) &&
        (best == runs.size() || tunings[i].rank < tunings[best].rank))
      best = i;
  }
  return best;
}

std::vector<GoalCheck> check_goals(const std::vector<SuiteRun>& runs,
                                   const std::vector<TuningRank>& tunings, std::size_t best) {
  Field f{runs, tunings, best, {}};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (tunings[i].rank != 0 && !is_tsk_kind(runs[i].kind)) f.baselines.push_back(i);
  }
  const struct {
    const char* goal;
    GoalCheck (*check)(const Field&);
  } goals[] = {
      {"shared cost at most every tuned baseline's", shared_cost},
      {"estimate RMSE at most every tuned baseline's, in every tracking case", estimate_rmse},
      {"control effort (Σ|Δu|) at most PID's, on the step and in every tracking case", effort},
      {"overshoot on the saturating step within the bound", step_overshoot},
  };
  std::vector<GoalCheck> out;
  for (const auto& g : goals) {
    GoalCheck c = g.check(f);
    c.goal = g.goal;
    out.push_back(std::move(c));
  }
  return out;
}

void add_goals_section(Document& doc, const std::vector<SuiteRun>& runs,
                       const std::vector<TuningRank>& tunings) {
  const std::size_t best = best_tsk(runs, tunings);
  if (best == runs.size()) return;
  doc.heading(3, "Goals of the best TSK: " + runs[best].label);
  doc.paragraph(
      "The TSK with the lowest tuning cost against the tuned baselines (the ranked controllers "
      "that are not TSKs), on this bench, from this run (true angle unless the goal says "
      "estimate). Cost is the tuning's own; lower is better everywhere.");
  std::vector<std::vector<std::string>> rows;
  for (const GoalCheck& g : check_goals(runs, tunings, best))
    rows.push_back({g.goal, "**" + g.verdict + "**", g.figures});
  doc.table({"goal", "verdict", runs[best].label + " vs the baseline"}, rows);
}

}  // namespace bicopter
