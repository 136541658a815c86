#include "identify/identify.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace identify {

namespace {

double spread(const std::vector<double>& v, std::size_t from, std::size_t to) {
  const double n = static_cast<double>(to - from);
  const double mean =
      std::accumulate(v.begin() + static_cast<long>(from), v.begin() + static_cast<long>(to), 0.0) /
      n;
  double s = 0.0;
  for (std::size_t k = from; k < to; ++k) s += (v[k] - mean) * (v[k] - mean);
  return std::sqrt(s / n);
}

std::vector<double> slice(const std::vector<double>& v, std::size_t from, std::size_t to) {
  return {v.begin() + static_cast<long>(from), v.begin() + static_cast<long>(to)};
}

ChannelCheck check_channel(const std::vector<double>& measured, const std::vector<double>& model,
                           std::size_t from, std::size_t to) {
  ChannelCheck c;
  const std::vector<double> y = slice(measured, from, to), yhat = slice(model, from, to);
  c.fit_percent = fit_percent(y, yhat);
  std::vector<double> e(y.size());
  for (std::size_t k = 0; k < y.size(); ++k) e[k] = y[k] - yhat[k];
  c.whiteness = whiteness(e);
  return c;
}

void select(std::vector<Unknown>& unknowns, const std::vector<std::string>& names, bool free) {
  for (const std::string& name : names) {
    auto it = std::find_if(unknowns.begin(), unknowns.end(),
                           [&](const Unknown& u) { return u.prior.name == name; });
    if (it == unknowns.end()) {
      std::string known;
      for (const Unknown& u : unknowns) known += (known.empty() ? "" : ", ") + u.prior.name;
      throw fit::FitError("no unknown named '" + name + "' (there are: " + known + ")");
    }
    it->free = free;
  }
}

// The log's resolution of each channel (the CSV's digits: 0.01°, 0.1 °/s): a floor for a
// channel's weight, so that a channel fitted to its last digit does not take all of it.
constexpr double kResolution[2] = {0.01, 0.1};

}  // namespace

fit::Stages Options::default_stages() {
  fit::Stages s;
  s.global_algorithm = "GN_CRS2_LM";
  s.global_evals = 1200;
  s.algorithm = "LN_BOBYQA";
  s.max_evals = 1500;
  s.scan_resolved = true;
  s.scan_jointly = true;  // the two ESC delays trade against each other (correlated −0.9)
  // The delays' cost is multimodal (docs/identify.md): each pair has its own optimum of the
  // bench and the start, and a scan at one pair's optimum ranks the others too high.
  s.hold_resolved = true;
  s.scan_starts = 4;
  s.start_evals = 300;
  s.initial_step = 0.05;
  s.xtol_rel = 1e-6;
  return s;
}

std::size_t minimum_samples(const Options& o, double period_s) {
  const double estimation_s = std::max(o.burn_in_s, o.first_burn_in_s) + o.min_estimation_s;
  return static_cast<std::size_t>(
      std::ceil(estimation_s / (1.0 - o.validation_fraction) / period_s));
}

Identification identify(const ModelBench& start, const FlightLog& log, const Options& o,
                        const fit::Observer& observer) {
  Identification out;
  out.start = start;
  out.start.start = flight_start_of(log, start.config.imu.gyro_bias_dps);
  double pulses = 0.0;
  for (std::size_t k = 0; k < log.size(); ++k)
    pulses += 0.5 * (log.pulse_us[0][k] + log.pulse_us[1][k]);
  out.trim_pulse_us = log.size() > 0 ? pulses / static_cast<double>(log.size()) : 0.0;
  out.unknowns = unknowns(out.start, out.trim_pulse_us);
  select(out.unknowns, o.free, true);
  select(out.unknowns, o.fix, false);
  std::vector<fit::Parameter> priors;
  for (std::size_t i = 0; i < out.unknowns.size(); ++i) {
    if (!out.unknowns[i].free) continue;
    out.free.push_back(i);
    priors.push_back(out.unknowns[i].prior);
  }
  const std::size_t n = log.size();
  if (n < minimum_samples(o, log.period_s))
    throw fit::FitError("the log has " + std::to_string(n) + " samples; the identification needs " +
                        std::to_string(minimum_samples(o, log.period_s)));
  out.split =
      static_cast<std::size_t>(std::floor((1.0 - o.validation_fraction) * static_cast<double>(n)));
  out.burn_in = static_cast<std::size_t>(std::ceil(o.burn_in_s / log.period_s));
  const double s_theta = spread(log.theta_deg, out.burn_in, out.split);
  const double s_rate = spread(log.rate_deg_s, out.burn_in, out.split);
  if (!(s_theta > 0.01) || !(s_rate > 0.1))
    throw fit::FitError("the log does not move (estimate spread " + std::to_string(s_theta) +
                        "°, rate spread " + std::to_string(s_rate) +
                        " °/s): an identification needs excitation");

  std::vector<double> all_start;
  for (const Unknown& u : out.unknowns) all_start.push_back(u.prior.start);
  const auto bench_of = [&](const std::vector<double>& x) {
    std::vector<double> values = all_start;
    for (std::size_t j = 0; j < out.free.size(); ++j) values[out.free[j]] = x[j];
    return apply(out.unknowns, out.start, values);
  };
  const auto predict = [&](const std::vector<double>& x) {
    const ModelBench b = bench_of(x);
    return simulate(model_config(b, log.period_s), b, log, out.split);
  };
  double scale[2] = {s_theta, s_rate};  // the first pass: each channel over its spread
  std::size_t from = out.burn_in;       // the pass's first residual sample
  const fit::ResidualFunction residuals = [&](const std::vector<double>& x) {
    const Prediction p = predict(x);
    std::vector<double> r;
    r.reserve(2 * (out.split - from));
    for (std::size_t k = from; k < out.split; ++k) {
      r.push_back((log.theta_deg[k] - p.theta_deg[k]) / scale[0]);
      r.push_back((log.rate_deg_s[k] - p.rate_deg_s[k]) / scale[1]);
    }
    return r;
  };
  std::vector<double> x_start;
  for (const fit::Parameter& p : priors) x_start.push_back(p.start);
  // The first fit keeps the flight's start at the log's first row and its residuals begin
  // after the longer burn-in, by which a wrong start has died out; with the bench near its
  // optimum, the refits fit the start too (over the short burn-in, nearly a quadratic in it).
  std::vector<std::size_t> first_free;  // indices into priors
  for (std::size_t j = 0; j < priors.size(); ++j)
    if (o.reweight_passes == 0 || !is_flight_start(out.unknowns[out.free[j]]))
      first_free.push_back(j);
  out.first_burn_in =
      first_free.size() < priors.size()
          ? std::max(out.burn_in,
                     static_cast<std::size_t>(std::ceil(o.first_burn_in_s / log.period_s)))
          : out.burn_in;
  fit::Stages stages = o.stages;
  std::vector<std::string> stop_reasons;
  int evals = 0;
  for (int pass = 0;; ++pass) {
    if (pass == 0 && first_free.size() < priors.size()) {
      from = out.first_burn_in;
      std::vector<fit::Parameter> some;
      for (std::size_t j : first_free) some.push_back(priors[j]);
      const auto full = [&](const std::vector<double>& x) {
        std::vector<double> all = x_start;
        for (std::size_t j = 0; j < first_free.size(); ++j) all[first_free[j]] = x[j];
        return all;
      };
      out.fit = fit::least_squares(
          some, stages, [&](const std::vector<double>& x) { return residuals(full(x)); }, observer);
      out.fit.minimum.best = full(out.fit.minimum.best);
    } else {
      from = out.burn_in;
      out.fit = fit::least_squares(priors, stages, residuals, observer);
    }
    evals += out.fit.minimum.evals;
    for (const std::string& why : out.fit.minimum.stop_reasons)
      stop_reasons.push_back(pass == 0 ? why : "refit " + std::to_string(pass) + " " + why);
    if (pass == o.reweight_passes) break;
    // Reweight each channel by its residual RMS at this optimum (the noise level's estimate)
    // and refit locally from it.
    const Prediction p = predict(out.fit.minimum.best);
    double ss[2] = {0.0, 0.0};
    for (std::size_t k = from; k < out.split; ++k) {
      ss[0] += (log.theta_deg[k] - p.theta_deg[k]) * (log.theta_deg[k] - p.theta_deg[k]);
      ss[1] += (log.rate_deg_s[k] - p.rate_deg_s[k]) * (log.rate_deg_s[k] - p.rate_deg_s[k]);
    }
    const double m = static_cast<double>(out.split - from);
    for (int c = 0; c < 2; ++c) scale[c] = std::max(std::sqrt(ss[c] / m), kResolution[c]);
    for (std::size_t j = 0; j < priors.size(); ++j) priors[j].start = out.fit.minimum.best[j];
    stages.global_algorithm.clear();
  }
  out.channel_scale[0] = scale[0];
  out.channel_scale[1] = scale[1];
  from = out.burn_in;
  out.fit.minimum.start = x_start;
  out.fit.minimum.start_cost =
      fit::sum_of_squares(residuals(x_start), 2 * (out.split - out.burn_in));
  out.fit.minimum.evals = evals;
  out.fit.minimum.stop_reasons = stop_reasons;
  out.fitted = bench_of(out.fit.minimum.best);

  out.prediction = simulate(model_config(out.fitted, log.period_s), out.fitted, log, n);
  out.theta = check_channel(log.theta_deg, out.prediction.theta_deg, out.split, n);
  out.rate = check_channel(log.rate_deg_s, out.prediction.rate_deg_s, out.split, n);
  out.theta_estimation =
      check_channel(log.theta_deg, out.prediction.theta_deg, out.burn_in, out.split);
  const double trim[2] = {out.trim_pulse_us, out.trim_pulse_us};
  out.viscous_damping = viscous_damping_at(out.fitted.config, trim);
  out.thrust_mismatch = thrust_mismatch_at(out.fitted.config, out.trim_pulse_us);
  return out;
}

}  // namespace identify
