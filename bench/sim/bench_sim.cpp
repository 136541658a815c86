// bench_sim.cpp — simulator speed against its targets (run on demand, never as a test).
//   BM_ClosedLoopTrial   one 9 s closed-loop trial (−10 → 10°, TSK, full plant + rotor + ESC +
//                        MPU6050 + estimator models); the counter x_real_time must be ≥ 5000.
//   BM_MonteCarlo150     a 150-trial randomised batch on 1 and 2 threads; compare real times
//                        (the target is ≥ 1.7× from one to two threads).
#include <benchmark/benchmark.h>

#include "sim/loop.hpp"
#include "sim/montecarlo.hpp"
#include "sim/scenario.hpp"

namespace {

sim::Scenario tracking() {
  return sim::load_scenario(std::string(BICOPTER_SOURCE_DIR) + "/scenarios/track_10.toml");
}

// range(0) = 1: the scenario's 5 s pre-trial settling is simulated too (14 s of dynamics);
// range(0) = 0: the 9 s trial alone (settle_s = 0). x_real_time counts simulated seconds.
void BM_ClosedLoopTrial(benchmark::State& state) {
  sim::Scenario s = tracking();
  if (state.range(0) == 0) s.config.loop.settle_s = 0.0;
  auto controller = sim::make_controller(s);
  const double simulated_s = s.config.loop.duration_s + s.config.loop.settle_s;
  for (auto _ : state) {
    sim::TrialResult r = sim::run_trial(s.config, *controller);
    benchmark::DoNotOptimize(r.truth.rmse_deg);
  }
  state.counters["x_real_time"] = benchmark::Counter(
      simulated_s * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosedLoopTrial)
    ->ArgName("with_settle")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);

void BM_MonteCarlo150(benchmark::State& state) {
  sim::Scenario s = tracking();
  s.config.montecarlo.randomise = true;
  auto controller = sim::make_controller(s);
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    sim::BatchResult b = sim::run_batch(s.config, *controller, 150, threads);
    benchmark::DoNotOptimize(b.truth.back().rmse_deg);
  }
  state.counters["trials_per_s"] = benchmark::Counter(
      150.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MonteCarlo150)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
