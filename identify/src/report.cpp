#include "identify/report.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

namespace identify {

namespace {

std::string format(const char* fmt, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, a);
  return buf;
}

// The bench keys an unknown sets (the damping scale sets two).
std::vector<std::string> keys_of(const Unknown& u) {
  const std::string& name = u.prior.name;
  if (is_flight_start(u)) return {};  // the flight's state, not the bench's
  if (name == "damping.viscous_scale")
    return {"plant.bearing_damping_n_m_s_per_rad", "plant.aero_damping_scale"};
  if (name == "rotor2.trim_mismatch") return {"rotor2.max_thrust_n"};
  if (name == "rotor.lag_plus_delay_s")
    return {"rotor1.tau_up_s", "rotor1.tau_down_s", "rotor2.tau_up_s", "rotor2.tau_down_s"};
  if (name.rfind("esc", 0) == 0) return {};  // not a bench key: the ESC's frame phase
  return {name};
}

const fit::Estimate* estimate_of(const Identification& r, std::size_t unknown) {
  for (std::size_t j = 0; j < r.free.size(); ++j)
    if (r.free[j] == unknown) return &r.fit.uncertainty.estimates[j];
  return nullptr;
}

}  // namespace

std::string report_markdown(const Identification& r, const FlightLog& log,
                            const std::string& command_line) {
  std::string s = "# Bench identification\n\n";
  s += "`" + command_line + "`\n\n";
  s += "Log: `" + log.source + "`, " + std::to_string(log.size()) + " armed samples at " +
       format("%.4g", log.period_s * 1e3) + " ms (" +
       format("%.1f", static_cast<double>(log.size()) * log.period_s) +
       " s). Estimation: samples " + std::to_string(r.burn_in) + "–" + std::to_string(r.split) +
       " (the first " + std::to_string(r.burn_in) +
       " are the model's burn-in; the first fit, which keeps the flight's start at the first "
       "row, begins at " +
       std::to_string(r.first_burn_in) + "); held out for validation: " + std::to_string(r.split) +
       "–" + std::to_string(log.size()) + ".\n\n";
  s += "The model is the simulator's bench (plant, rotors, ESC latch, IMU delay, complementary "
       "filter) driven by the logged pulses; the fit minimises the squared differences of the "
       "logged estimate and gyro rate, each over its spread in the first fit and over its "
       "residuals' RMS at the previous optimum in each refit (final scales " +
       format("%.3g", r.channel_scale[0]) + "° and " + format("%.3g", r.channel_scale[1]) +
       " °/s), with NLopt (";
  for (std::size_t i = 0; i < r.fit.minimum.stop_reasons.size(); ++i)
    s += (i ? "; " : "") + r.fit.minimum.stop_reasons[i];
  s += ", " + std::to_string(r.fit.minimum.evals) + " evaluations). Cost " +
       format("%.6g", r.fit.minimum.start_cost) + " at the start bench, " +
       format("%.6g", r.fit.minimum.best_cost) + " fitted.\n\n";

  s += "## Parameters\n\n| unknown | start | fitted | σ | σ/\\|x\\| | prior | source |\n"
       "|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.unknowns.size(); ++i) {
    const Unknown& u = r.unknowns[i];
    const fit::Estimate* e = estimate_of(r, i);
    s += "| `" + u.prior.name + "` | " + format("%.6g", u.prior.start) + " | ";
    if (e != nullptr) {
      s += format("%.6g", e->value) + " | " + format("%.3g", e->sigma) + " | " +
           format("%.2f %%", 100.0 * e->relative_sigma) + (e->at_bound ? " (at bound)" : "") +
           (e->identified ? "" : " (not identified)");
    } else {
      s += "fixed | | " + u.fixed_because;
    }
    s += " | [" + format("%.4g", u.prior.lower) + ", " + format("%.4g", u.prior.upper) + "] " +
         u.unit + " | " + u.prior.source + " |\n";
  }
  s += "\nDerived at the trim pulse " + format("%.1f", r.trim_pulse_us) +
       " µs: viscous damping (bearing + heave) " + format("%.5g", r.viscous_damping) +
       " N·m·s/rad, rotor 2's thrust mismatch " + format("%+.2f %%", 100.0 * r.thrust_mismatch) +
       ", rotor 2's gain (max thrust) " + format("%.4g", r.fitted.config.rotor[1].max_thrust_n) +
       " N.\n\n";
  s += "## Identifiability\n\nσ from the Jacobian at the optimum, cov = σ²(JᵀJ)⁻¹ with the "
       "residuals taken as independent; where the held-out residuals are not white (below) the "
       "σ are too small by roughly the square root of their correlation length. A singular "
       "direction far below the first is a combination of unknowns the log does not pin "
       "down.\n\n```\n" +
       fit::table(r.fit.uncertainty) + "```\n\n";
  s += "## Validation (held-out part)\n\n| channel | fit % | whiteness: lags outside ±" +
       format("%.3f", r.theta.whiteness.band) + " | white |\n|---|---|---|---|\n";
  const auto row = [&](const char* name, const ChannelCheck& c) {
    s += std::string("| ") + name + " | " + format("%.1f", c.fit_percent) + " | " +
         std::to_string(c.whiteness.outside) + " of " +
         std::to_string(c.whiteness.autocorrelation.size()) + " | " +
         (c.whiteness.white ? "yes" : "no") + " |\n";
  };
  row("estimate θ̂", r.theta);
  row("gyro rate", r.rate);
  s += "\nOn the estimation part the estimate's fit is " +
       format("%.1f", r.theta_estimation.fit_percent) +
       " %. Fit % = 100·(1 − ‖y − ŷ‖/‖y − mean y‖). Figures: `overlay.png` (logged against "
       "simulated, the held-out part in grey), `residual_acf.png`.\n";
  return s;
}

std::string overlay_csv(const Identification& r, const FlightLog& log) {
  std::string s =
      "time_s,part,theta_logged_deg,theta_model_deg,rate_logged_deg_s,rate_model_deg_s,"
      "theta_true_model_deg\n";
  char buf[200];
  for (std::size_t k = 0; k < log.size() && k < r.prediction.theta_deg.size(); ++k) {
    const int part = k < r.burn_in ? 0 : (k < r.split ? 1 : 2);
    std::snprintf(buf, sizeof buf, "%.4f,%d,%.4f,%.4f,%.3f,%.3f,%.4f\n",
                  log.time_s[k] - log.time_s[0], part, log.theta_deg[k], r.prediction.theta_deg[k],
                  log.rate_deg_s[k], r.prediction.rate_deg_s[k], r.prediction.true_theta_deg[k]);
    s += buf;
  }
  return s;
}

std::string residual_acf_csv(const Identification& r) {
  std::string s = "lag,theta_acf,rate_acf,band\n";
  char buf[120];
  const std::size_t n =
      std::min(r.theta.whiteness.autocorrelation.size(), r.rate.whiteness.autocorrelation.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%zu,%.5f,%.5f,%.5f\n", i + 1,
                  r.theta.whiteness.autocorrelation[i], r.rate.whiteness.autocorrelation[i],
                  r.theta.whiteness.band);
    s += buf;
  }
  return s;
}

std::map<std::string, std::string> bench_sources(const Identification& r, const std::string& log) {
  std::map<std::string, std::string> m;
  for (std::size_t i = 0; i < r.unknowns.size(); ++i) {
    const Unknown& u = r.unknowns[i];
    const fit::Estimate* e = estimate_of(r, i);
    const std::string text = e != nullptr
                                 ? "identified from " + log + ": " + u.prior.name + " = " +
                                       format("%.6g", e->value) + " ± " + format("%.3g", e->sigma) +
                                       " (1σ); prior: " + u.prior.source
                                 : "kept from the start bench: " + u.fixed_because;
    for (const std::string& key : keys_of(u)) m[key] = text;
  }
  return m;
}

}  // namespace identify
