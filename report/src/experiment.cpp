#include "bicopter/report/experiment.hpp"

#include <chrono>

#include "bicopter/output/directory_output.hpp"
#include "bicopter/output/gnuplot.hpp"
#include "sim/loop.hpp"
#include "sim/output.hpp"
#include "tsk/version.hpp"

namespace bicopter {

ExperimentResult run_experiment(const sim::Scenario& s, const sim::Controller& controller,
                                int threads, std::atomic<int>* done) {
  ExperimentResult r;
  const auto start = std::chrono::steady_clock::now();
  r.window = sim::metrics_window(s.config);
  r.trials = s.config.montecarlo.trials;
  if (r.trials > 0) {
    r.batch = sim::run_batch(s.config, controller, r.trials, threads, done);
    r.truth_spread = sim::summarise(r.batch.truth);
    r.estimate_spread = sim::summarise(r.batch.estimate);
    r.truth = r.truth_spread.mean;
    r.estimate = r.estimate_spread.mean;
    r.trace = std::move(r.batch.first.trace);
  } else {
    std::unique_ptr<sim::Controller> c = controller.clone();
    sim::TrialResult t = sim::run_trial(s.config, *c);
    r.truth = t.truth;
    r.estimate = t.estimate;
    r.trace = std::move(t.trace);
    if (done != nullptr) ++*done;
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

nlohmann::json metrics_json(const ExperimentResult& r) {
  return r.trials > 0 ? sim::batch_metrics_json(r.batch, r.window)
                      : sim::trial_metrics_json(r.truth, r.estimate, r.window);
}

nlohmann::json manifest_json(const sim::Scenario& s, const Provenance& p, int trials,
                             double seconds) {
  nlohmann::json j = {{"program", "bicopter"},
                      {"version", BICOPTER_VERSION},
                      {"tsk_version", TSK_VERSION_STRING},
                      {"git_revision", BICOPTER_GIT_REVISION},
                      {"scenario_file", s.file},
                      {"bench", sim::bench_json(s.bench)},
                      {"controller_profiles", p.profiles},
                      {"overrides", p.overrides},
                      {"model_file", s.model_file},
                      {"seed", s.config.seed},
                      {"trials", trials},
                      {"wall_time_s", seconds},
                      {"config", sim::resolved_config(s.config)}};
  if (!p.model_design.is_null()) j["model_design"] = p.model_design;
  return j;
}

bool write_run_files(const std::string& dir, const sim::Scenario& s, const ExperimentResult& r,
                     const Provenance& p, bool plots, std::string& plot_message) {
  if (r.trials > 0) output::write_file(dir + "/trials.csv", sim::trials_csv(r.batch));
  output::write_file(dir + "/trace.csv", sim::trace_csv(r.trace));
  output::write_file(dir + "/metrics.json", metrics_json(r).dump(2) + "\n");
  output::write_file(dir + "/manifest.json",
                     manifest_json(s, p, r.trials, r.wall_time_s).dump(2) + "\n");
  output::write_file(dir + "/plot.gp",
                     sim::gnuplot_script(s.config.name + (r.trials > 0 ? " (trial 0)" : "")));
  return !plots || output::render_plots(dir, "plot.gp", plot_message);
}

}  // namespace bicopter
