#include "run_command.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "bench_option.hpp"
#include "bicopter/diagnostic.hpp"
#include "bicopter/output/directory_output.hpp"
#include "bicopter/output/interrupt.hpp"
#include "bicopter/output/location.hpp"
#include "bicopter/print_diagnostics.hpp"
#include "bicopter/report/exit_code.hpp"
#include "bicopter/report/experiment.hpp"
#include "sim/loop.hpp"
#include "sim/montecarlo.hpp"
#include "sim/scenario.hpp"

namespace {

// Prints "trials done/total" to stderr while the batch runs (only on long batches).
void show_progress(const std::atomic<int>& done, int total, const std::atomic<bool>& finished) {
  int shown = -1;
  while (!finished.load()) {
    const int d = done.load();
    if (d != shown) {
      std::fprintf(stderr, "\r  trials %d/%d", d, total);
      std::fflush(stderr);
      shown = d;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  std::fprintf(stderr, "\r  trials %d/%d\n", done.load(), total);
}

// One line per signal; a batch prints its means.
void print_metrics(const char* signal, const sim::Metrics& m) {
  std::printf(
      "%-11s RMSE %.4f deg, IAE %.4f deg*s, max|e| %.4f deg, SE %.4f deg, OS %.3f %%, "
      "ST(2%%) %.3f s\n",
      signal, m.rmse_deg, m.iae_deg_s, m.max_abs_error_deg, m.steady_state_error_deg,
      m.overshoot_pct, m.settling_time_2pct_s);
}

}  // namespace

Command register_run(CLI::App& parent) {
  auto run = std::make_shared<RunOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "run",
      "Run one scenario (or its Monte Carlo batch) and write trace.csv, metrics.json, "
      "manifest.json and plots into the output directory, atomically.");
  cmd->add_option("scenario", run->scenario, "scenario file (TOML), e.g. scenarios/track_10.toml")
      ->required();
  bicopter::add_bench_option(cmd, run->bench);
  cmd->add_option("--controller", run->profiles,
                  "controller profile: a TOML file of [controller...] tables, e.g. "
                  "controllers/pid.toml (repeatable; applied before --set)");
  cmd->add_option("--set", run->overrides,
                  "override a scenario key, e.g. --set plant.inertia_kg_m2=0.02 "
                  "(value in TOML syntax; repeatable; see `bicopter keys`)")
      ->allow_extra_args(false);
  cmd->add_option("--out", run->out_dir,
                  "output directory (default runs/<scenario name>); "
                  "replaced only when the run is complete");
  cmd->add_option("--threads", run->threads, "worker threads for Monte Carlo (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--trial", run->trial,
                  "fly trial N of the scenario's Monte Carlo batch alone: its drawn rig becomes "
                  "the run's bench, so a controller designed from the bench (lqr, "
                  "state_feedback, pdc_tsk, the TSK feedforward) is designed for that draw; the "
                  "manifest records the drawn configuration")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag_callback(
      "--no-plots", [run] { run->plots = false; }, "do not run gnuplot");
  cmd->add_flag("--quiet", run->quiet, "no progress or summary");

  return {cmd, [run] { return run_command(*run); }};
}

int run_command(const RunOptions& o) {
  bicopter::output::stop_on_signals();
  sim::Scenario s;
  std::unique_ptr<sim::Controller> controller;
  try {
    s = sim::load_scenario(o.scenario, o.overrides, o.profiles, o.bench);
    if (o.threads >= 0) s.config.montecarlo.threads = o.threads;
    if (o.trial >= 0) {
      if (o.trial >= s.config.montecarlo.trials) {
        std::fprintf(stderr, "%s:1:1: error: --trial %d: the scenario's batch has %d trials\n",
                     o.scenario.c_str(), o.trial, s.config.montecarlo.trials);
        return 2;
      }
      s.config = sim::trial_config(s.config, o.trial);
      s.config.montecarlo.trials = 0;
    }
    controller = sim::make_controller(s);
  } catch (const bicopter::InputError& e) {
    bicopter::print_diagnostics(e);
    return 2;
  }

  return bicopter::exit_code_of([&] {
    // The scenario's name is content: it names one directory under runs/, never a path.
    const std::string out =
        o.out_dir.empty() ? "runs/" + bicopter::output::safe_component(s.config.name) : o.out_dir;
    bicopter::output::DirectoryOutput dir(out);
    const int trials = s.config.montecarlo.trials;
    std::atomic<int> done{0};
    std::atomic<bool> finished{false};
    std::thread progress;
    if (!o.quiet && trials > 0)
      progress = std::thread(show_progress, std::cref(done), trials, std::cref(finished));
    const bicopter::ExperimentResult r =
        bicopter::run_experiment(s, *controller, s.config.montecarlo.threads, &done);
    finished = true;
    if (progress.joinable()) progress.join();
    std::string message;
    if (!bicopter::write_run_files(dir.path(), s, r, {o.profiles, o.overrides}, o.plots, message))
      std::fprintf(stderr, "warning: %s\n", message.c_str());
    dir.commit();
    if (!o.quiet) {
      print_metrics("true angle:", r.truth);
      print_metrics("estimate:", r.estimate);
      std::printf("written to %s\n", out.c_str());
    }
  });
}
