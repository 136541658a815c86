// bench_sim.cpp — simulator speed (run on demand, never as a test). Every benchmark reports
// x_real_time = simulated seconds per second (per CPU second of the benchmark thread for one
// trial; per wall second for the multi-threaded batch and the tuner). Five repetitions each;
// compare the medians.
//   BM_ClosedLoopTrial   one 9 s closed-loop trial (−10 → 10°, TSK, full plant + rotor + ESC +
//                        MPU6050 + estimator models), with_settle: the 5 s pre-trial settling
//                        simulated too; trace: 1 = every column recorded, 0 = metrics only (as
//                        tuning and Monte Carlo batches run), into a reused result.
//   BM_ClosedLoopTrialPair  two such trials (metrics only, no settling, different noise seeds)
//                        in lockstep on one thread (run_trial_pair, as Monte Carlo batches and
//                        the tuner run them): x_real_time counts both, per CPU second of the one
//                        core, so it is the throughput per core; BM_ClosedLoopTrial is one
//                        trial's speed (its latency).
//   BM_PlantSteps        the plant alone (the trial's 9000 plant steps, inputs switched every
//                        control period): what a trial cannot go below. BM_PlantStepsPair: two
//                        plants in the lanes of RigPair, both counted.
//   BM_MonteCarlo150     a 150-trial randomised batch on 1 and 2 threads (the ratio of the two
//                        medians is the thread scaling, given two otherwise idle cores).
//   BM_TunerCost         one cost evaluation of the PID tuning spec (tuning/pid.toml: 18 trials)
//                        at its start profile, on 1 and 2 threads.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "sim/loop.hpp"
#include "sim/montecarlo.hpp"
#include "sim/rig.hpp"
#include "sim/rig_pair.hpp"
#include "sim/scenario.hpp"
#include "tune/evaluate.hpp"
#include "tune/spec.hpp"

namespace {

const std::string kSource = BICOPTER_SOURCE_DIR;

sim::Scenario tracking() { return sim::load_scenario(kSource + "/scenarios/track_10.toml"); }

double simulated_s(const sim::SimConfig& c) { return c.loop.duration_s + c.loop.settle_s; }

benchmark::Counter real_time_ratio(double simulated_per_iteration, const benchmark::State& s) {
  return benchmark::Counter(simulated_per_iteration * static_cast<double>(s.iterations()),
                            benchmark::Counter::kIsRate);
}

// The threaded benchmarks: range(0) = threads, timed by the wall clock.
void on_one_and_two_threads(benchmark::internal::Benchmark* b) {
  b->ArgName("threads")->Arg(1)->Arg(2)->Repetitions(5)->Unit(benchmark::kMillisecond);
  b->UseRealTime();
}

void BM_ClosedLoopTrial(benchmark::State& state) {
  sim::Scenario s = tracking();
  if (state.range(0) == 0) s.config.loop.settle_s = 0.0;
  const sim::Recording recording =
      state.range(1) == 1 ? sim::Recording::Trace : sim::Recording::MetricsOnly;
  auto controller = sim::make_controller(s);
  sim::TrialResult r;
  for (auto _ : state) {
    sim::run_trial(s.config, *controller, recording, r);
    benchmark::DoNotOptimize(r.truth.rmse_deg);
  }
  state.counters["x_real_time"] = real_time_ratio(simulated_s(s.config), state);
}
BENCHMARK(BM_ClosedLoopTrial)
    ->ArgNames({"with_settle", "trace"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Repetitions(5)
    ->Unit(benchmark::kMicrosecond);

void BM_ClosedLoopTrialPair(benchmark::State& state) {
  sim::Scenario s[2] = {tracking(), tracking()};
  std::unique_ptr<sim::Controller> controllers[2];
  for (int l = 0; l < 2; ++l) {
    s[l].config.loop.settle_s = 0.0;
    s[l].config.seed += static_cast<std::uint64_t>(l);  // the lanes' noise differs
    controllers[l] = sim::make_controller(s[l]);
  }
  const sim::SimConfig* configs[2] = {&s[0].config, &s[1].config};
  sim::Controller* workers[2] = {controllers[0].get(), controllers[1].get()};
  const sim::Recording recordings[2] = {sim::Recording::MetricsOnly, sim::Recording::MetricsOnly};
  sim::TrialResult r[2];
  sim::TrialResult* results[2] = {&r[0], &r[1]};
  for (auto _ : state) {
    sim::run_trial_pair(configs, workers, recordings, results);
    benchmark::DoNotOptimize(r[0].truth.rmse_deg);
    benchmark::DoNotOptimize(r[1].truth.rmse_deg);
  }
  state.counters["x_real_time"] =
      real_time_ratio(simulated_s(s[0].config) + simulated_s(s[1].config), state);
}
BENCHMARK(BM_ClosedLoopTrialPair)->Repetitions(5)->Unit(benchmark::kMicrosecond);

// The plant alone: the 9 s trial's 9000 RK4 steps of bar and rotors, with the pulses switched
// between 1295/1305 and 1305/1295 µs every control period and nothing else (no sensor,
// estimator, controller or ESC frames). The floor under BM_ClosedLoopTrial/with_settle:0.
struct PlantAlone {
  sim::SimConfig c = tracking().config;
  sim::RigModel model{
      &c.plant,
      {&c.rotor[0], &c.rotor[1]},
      sim::bar_constants(c.plant, {{c.rotor[0].thrust_coeff_n_s2, c.rotor[1].thrust_coeff_n_s2}})};
  sim::RigStep step = sim::rig_step(model.rotor, c.loop.plant_step_s);
  int substeps = static_cast<int>(std::lround(c.loop.control_period_s / c.loop.plant_step_s));
  int periods = static_cast<int>(std::lround(c.loop.duration_s / c.loop.control_period_s));
  double speed[2][2];  // [phase][rotor]

  PlantAlone() {
    for (int i = 0; i < 2; ++i) {
      speed[0][i] = sim::steady_speed_rad_s(i == 0 ? 1295.0 : 1305.0, c.rotor[i]);
      speed[1][i] = sim::steady_speed_rad_s(i == 0 ? 1305.0 : 1295.0, c.rotor[i]);
    }
  }
  // Plant `lane` at the start (the second one in the opposite phase), and its hold in period k.
  sim::RigState start(int lane) const {
    sim::RigState x;
    x.speed_rad_s[0] = speed[lane][0];
    x.speed_rad_s[1] = speed[lane][1];
    return x;
  }
  void hold_in(int k, int lane, sim::RigHold& hold) const {
    hold.steady_speed_rad_s[0] = speed[(k + lane) % 2][0];
    hold.steady_speed_rad_s[1] = speed[(k + lane) % 2][1];
  }
};

void BM_PlantSteps(benchmark::State& state) {
  const PlantAlone p;
  for (auto _ : state) {
    sim::RigState x = p.start(0);
    sim::RigHold hold;
    for (int k = 0; k < p.periods; ++k) {
      p.hold_in(k, 0, hold);
      sim::SineCosine sc = sim::bar_sine_cosine(x.theta_rad);
      for (int j = 0; j < p.substeps; ++j) x = p.model.step(x, hold, p.step, sc);
    }
    benchmark::DoNotOptimize(x.theta_rad);
  }
  state.counters["x_real_time"] = real_time_ratio(p.c.loop.duration_s, state);
}
BENCHMARK(BM_PlantSteps)->Repetitions(5)->Unit(benchmark::kMicrosecond);

// The same for two plants in RigPair's lanes, carried through each period as batches do.
void BM_PlantStepsPair(benchmark::State& state) {
  const PlantAlone p;
  const sim::RigModel* const models[2] = {&p.model, &p.model};
  const sim::RigStep* const steps[2] = {&p.step, &p.step};
  const sim::RigPair pair(models, steps);
  for (auto _ : state) {
    sim::RigState x[2] = {p.start(0), p.start(1)};
    sim::RigHold hold[2];
    for (int k = 0; k < p.periods; ++k) {
      sim::SineCosine sc[2];
      for (int l = 0; l < 2; ++l) {
        p.hold_in(k, l, hold[l]);
        sc[l] = sim::bar_sine_cosine(x[l].theta_rad);
      }
      sim::RigLanes lanes = sim::RigLanes::of(x, sc);  // in registers through the period
      for (int j = 0; j < p.substeps; ++j) pair.step(hold, lanes);
      for (int l = 0; l < 2; ++l) x[l] = lanes.state(l);
    }
    benchmark::DoNotOptimize(x[0].theta_rad);
    benchmark::DoNotOptimize(x[1].theta_rad);
  }
  state.counters["x_real_time"] = real_time_ratio(2.0 * p.c.loop.duration_s, state);
}
BENCHMARK(BM_PlantStepsPair)->Repetitions(5)->Unit(benchmark::kMicrosecond);

void BM_MonteCarlo150(benchmark::State& state) {
  sim::Scenario s = tracking();
  s.config.montecarlo.randomise = true;
  auto controller = sim::make_controller(s);
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    sim::BatchResult b = sim::run_batch(s.config, *controller, 150, threads);
    benchmark::DoNotOptimize(b.truth.back().rmse_deg);
  }
  state.counters["x_real_time"] = real_time_ratio(150.0 * simulated_s(s.config), state);
}
BENCHMARK(BM_MonteCarlo150)->Apply(on_one_and_two_threads);

void BM_TunerCost(benchmark::State& state) {
  const tune::Spec spec = tune::load_spec(kSource + "/tuning/pid.toml");
  double simulated = 0.0;  // per evaluation, over every scenario and trial
  for (const tune::ScenarioRef& sc : spec.scenarios) {
    const sim::Scenario s = sim::load_scenario(sc.path, {}, {spec.start_profile});
    simulated += simulated_s(s.config) * std::max(s.config.montecarlo.trials, 1);
  }
  const tune::Evaluator evaluator(spec, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const tune::Evaluation e = evaluator.evaluate_profile(spec.start_profile);
    benchmark::DoNotOptimize(e.cost);
  }
  state.counters["x_real_time"] = real_time_ratio(simulated, state);
}
BENCHMARK(BM_TunerCost)->Apply(on_one_and_two_threads);

}  // namespace

BENCHMARK_MAIN();
