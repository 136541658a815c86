#include "bicopter/report/targets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace bicopter {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string format(const char* fmt, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// value ≤ limit, with NaN (missing) failing.
Check at_most(const std::string& criterion, double value, double limit) {
  return {criterion, value, std::isfinite(value) && value <= limit};
}

}  // namespace

bool Verdict::pass() const noexcept {
  return !checks.empty() &&
         std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.pass; });
}

std::string Verdict::summary() const {
  if (pass()) return "pass";
  std::string s = "miss:";
  for (const Check& c : checks) {
    if (!c.pass) s += " " + c.criterion + ";";
  }
  if (s.back() == ';') s.pop_back();
  return s;
}

Verdict check_tracking(const sim::Metrics& m, const Targets& t) {
  Verdict v;
  v.checks.push_back(
      at_most(format("RMSE ≤ %g°", t.tracking_rmse_deg), m.rmse_deg, t.tracking_rmse_deg));
  v.checks.push_back(at_most(format("OS ≤ %g %%", t.tracking_overshoot_pct), m.overshoot_pct,
                             t.tracking_overshoot_pct));
  v.checks.push_back(at_most(format("SE ≤ %g°", t.tracking_steady_state_error_deg),
                             m.steady_state_error_deg, t.tracking_steady_state_error_deg));
  v.checks.push_back(at_most(format("max|e| ≤ %g°", t.tracking_max_abs_error_deg),
                             m.max_abs_error_deg, t.tracking_max_abs_error_deg));
  return v;
}

std::vector<Event> disturbance_events(const sim::DisturbanceSpec& d, double end_s) {
  std::vector<Event> events;
  for (const sim::ForcedRotors& f : d.forced_rotors) {
    for (int n = 0; f.count == 0 || n < f.count; ++n) {
      const double start = f.start_s + n * f.period_s;
      if (start >= end_s) break;
      events.push_back({start, start + f.duration_s});
    }
  }
  for (const sim::TorqueImpulse& i : d.torque_impulses) {
    if (i.start_s < end_s) events.push_back({i.start_s, i.start_s + i.duration_s});
  }
  std::sort(events.begin(), events.end(),
            [](const Event& a, const Event& b) { return a.start_s < b.start_s; });
  return events;
}

Verdict check_robustness(const sim::Trace& tr, const std::vector<Event>& events, const Targets& t) {
  Verdict v;
  if (events.empty() || tr.size() == 0) {
    v.checks.push_back({"a disturbance to recover from", kNaN, false});
    return v;
  }
  double max_dev = 0.0;
  for (std::size_t k = 0; k < tr.size(); ++k) {
    if (tr.t_s[k] + 1e-9 >= events.front().start_s)
      max_dev = std::fmax(max_dev, std::fabs(tr.reference_deg[k] - tr.theta_deg[k]));
  }
  v.checks.push_back(at_most(format("max deviation ≤ %g°", t.robust_max_deviation_deg), max_dev,
                             t.robust_max_deviation_deg));
  // Back at the target: every sample of the last return_hold_s before the next event (or the
  // end) within the band, and that stretch must start after the disturbance ended.
  int returned = 0;
  const double t_end = tr.t_s.back();
  for (std::size_t i = 0; i < events.size(); ++i) {
    const double next = i + 1 < events.size() ? events[i + 1].start_s : t_end + 1e-9;
    const double from = std::max(events[i].end_s, next - t.return_hold_s);
    bool ok = next - events[i].end_s >= t.return_hold_s;
    bool any = false;
    for (std::size_t k = 0; k < tr.size() && ok; ++k) {
      if (tr.t_s[k] + 1e-9 < from || tr.t_s[k] + 1e-9 >= next) continue;
      any = true;
      ok = std::fabs(tr.reference_deg[k] - tr.theta_deg[k]) <= t.return_band_deg;
    }
    returned += ok && any ? 1 : 0;
  }
  const auto n = static_cast<int>(events.size());
  v.checks.push_back({"back at the target after each of the " + std::to_string(n) +
                          " disturbances (|e| ≤ " + format("%g", t.return_band_deg) +
                          "° over the last " + format("%g", t.return_hold_s) +
                          " s before the next)",
                      static_cast<double>(returned), returned == n});
  return v;
}

StabilityCount count_converged(const std::vector<sim::Metrics>& truth,
                               const std::vector<sim::Metrics>& estimate,
                               const std::vector<double>& stop_angle_deg, double window_s,
                               const Targets& t) {
  StabilityCount c;
  c.trials = static_cast<int>(truth.size());
  c.window_s = window_s;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const bool contact = !(truth[i].max_abs_angle_deg < stop_angle_deg[i]);
    const bool true_far = !(truth[i].final_max_abs_error_deg < t.mc_final_error_deg);
    const bool estimate_far = !(estimate[i].final_max_abs_error_deg < t.mc_final_error_deg);
    c.stop_contacts += contact ? 1 : 0;
    c.true_misses += true_far ? 1 : 0;
    c.estimate_misses += estimate_far ? 1 : 0;
    c.converged += !contact && !true_far && !estimate_far ? 1 : 0;
  }
  return c;
}

Verdict check_monte_carlo(const StabilityCount& c) {
  Verdict v;
  const double pct = c.trials > 0 ? 100.0 * c.converged / c.trials : kNaN;
  v.checks.push_back({"100 % of trials converged", pct, c.trials > 0 && c.converged == c.trials});
  return v;
}

}  // namespace bicopter
