#include "sim/montecarlo.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "sim/parallel.hpp"
#include "sim/rng.hpp"

namespace sim {

SimConfig trial_config(const SimConfig& base, int index) {
  SimConfig c = base;
  c.seed = mix_seed(base.seed + static_cast<std::uint64_t>(index));
  if (base.montecarlo.randomise) {
    Rng rng(c.seed ^ 0x5EEDC0FFEEull);  // parameter draws: their own stream, same trial seed
    randomise(c, rng);
  }
  return c;
}

BatchResult run_batch(const SimConfig& base, const Controller& prototype, int trials, int threads,
                      std::atomic<int>* done) {
  BatchResult b;
  const auto n = static_cast<std::size_t>(trials);
  b.configs.resize(n);
  b.truth.resize(n);
  b.estimate.resize(n);
  b.calibration.resize(n);
  for (int i = 0; i < trials; ++i) b.configs[static_cast<std::size_t>(i)] = trial_config(base, i);

  // Trials 2p and 2p + 1 run in lockstep on one worker (run_trial_pair).
  run_parallel((n + 1) / 2, threads, [&] {
    // Each worker: its own two controller copies and buffers, reused by every pair it runs.
    return [&, controllers = std::array{prototype.clone(), prototype.clone()},
            scratch = std::array<TrialResult, 2>{}](std::size_t p) mutable {
      const std::size_t first = 2 * p, count = std::min<std::size_t>(2, n - first);
      const SimConfig* configs[2];
      Controller* workers[2];
      Recording recordings[2];
      TrialResult* results[2];
      for (std::size_t l = 0; l < count; ++l) {
        const std::size_t i = first + l;
        configs[l] = &b.configs[i];
        workers[l] = controllers[l].get();
        // Trial 0 is kept in full (plots, trace.csv); the others only give their metrics.
        recordings[l] = i == 0 ? Recording::Trace : Recording::MetricsOnly;
        results[l] = i == 0 ? &b.first : &scratch[l];
      }
      if (count == 2) {
        run_trial_pair(configs, workers, recordings, results);
      } else {
        run_trial(*configs[0], *workers[0], recordings[0], *results[0]);
      }
      for (std::size_t l = 0; l < count; ++l) {
        const std::size_t i = first + l;
        b.truth[i] = results[l]->truth;
        b.estimate[i] = results[l]->estimate;
        b.calibration[i] = results[l]->calibration;
        if (done != nullptr) ++*done;
      }
    };
  });
  return b;
}

Summary summarise(const std::vector<Metrics>& m, double Metrics::*field) {
  Summary s;
  double sum = 0.0;
  for (const Metrics& x : m) {
    if (std::isfinite(x.*field)) {
      sum += x.*field;
      ++s.count;
    }
  }
  if (s.count == 0) return {std::nan(""), std::nan(""), 0};
  s.mean = sum / s.count;
  double sq = 0.0;
  for (const Metrics& x : m) {
    if (std::isfinite(x.*field)) sq += (x.*field - s.mean) * (x.*field - s.mean);
  }
  s.std = s.count > 1 ? std::sqrt(sq / (s.count - 1)) : 0.0;
  return s;
}

}  // namespace sim
