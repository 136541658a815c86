#include "bicopter/report/report_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "bicopter/diagnostic.hpp"
#include "bicopter/output/directory_output.hpp"
#include "bicopter/output/interrupt.hpp"
#include "bicopter/output/location.hpp"
#include "bicopter/print_diagnostics.hpp"
#include "bicopter/report/bench_model.hpp"
#include "bicopter/report/bench_tuning.hpp"
#include "bicopter/report/design_section.hpp"
#include "bicopter/report/estimator_section.hpp"
#include "bicopter/report/exit_code.hpp"
#include "bicopter/report/forced_readings.hpp"
#include "bicopter/report/report.hpp"
#include "bicopter/report/reproduction.hpp"
#include "bicopter/report/tuning_ranking.hpp"
#include "sim/bench_file.hpp"

namespace bicopter {

const char* const kReproduceControllers[2] = {"controllers/paper_tsk.toml",
                                              "controllers/improved_tsk.toml"};
const char* const kDefaultReportController = "controllers/improved_tsk.toml";

namespace fs = std::filesystem;

namespace {

constexpr const char* kDisclaimer =
    "**These are simulations on a reconstructed plant, not hardware measurements.** The "
    "paper's tables of rig parameters, membership breakpoints and consequents are lost "
    "(docs/paper.md), so the plant is the simulator's reconstruction (docs/plant.md) and the "
    "controller is this project's design. The paper's numbers were measured "
    "on its rig through an MPU6050; ours are computed on the simulated true bar angle, with "
    "the simulated estimate (what an IMU-based rig would report) beside them.";

// Which benches stand for which rig: said in the report whatever benches it was given.
constexpr const char* kBenchesNote =
    "No bench here is the paper's rig as measured. The reference bench (benches/reference.toml) "
    "is built from datasheets and comparable benches, each value with its source "
    "(docs/plant.md); the paper_rig bench (benches/paper_rig.toml), where it is among the "
    "benches below, was not measured either: its parameters were inferred from the paper's own "
    "reported figures, within stated prior ranges (docs/infer.md says how).";

// Every *.toml file in <root>/<sub>, sorted; `what` names them in the error when there is none.
std::vector<std::string> toml_files(const std::string& root, const char* sub, const char* what) {
  const fs::path dir = fs::path(root) / sub;
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".toml") out.push_back(e.path().string());
  }
  if (ec || out.empty())
    throw bicopter::InputError({{{dir.string(), 1, 1}, std::string("no ") + what + " found"}});
  std::sort(out.begin(), out.end());
  return out;
}

// compare's profiles: those given, else every ROOT/controllers/*.toml, each as it flies on the
// bench (profile_for_bench: controllers/paper_rig/pid.toml for controllers/pid.toml on
// benches/paper_rig.toml).
std::vector<std::string> compare_profiles(const ReportOptions& o) {
  std::vector<std::string> profiles =
      o.controllers.empty() ? toml_files(o.root, "controllers", "controller profiles (*.toml)")
                            : o.controllers;
  for (std::string& p : profiles) p = profile_for_bench(p, bench_label(o.bench));
  return profiles;
}

// Drops profiles naming the same file twice, keeping the first; makes labels unique.
std::vector<std::string> unique_files(const std::vector<std::string>& files) {
  std::vector<std::string> out;
  std::vector<fs::path> seen;
  for (const std::string& f : files) {
    std::error_code ec;
    const fs::path canon = fs::weakly_canonical(f, ec);
    if (std::find(seen.begin(), seen.end(), canon) != seen.end()) continue;
    seen.push_back(canon);
    out.push_back(f);
  }
  return out;
}

// Appends _2, _3, ... to a label seen before.
void make_unique(std::vector<std::string>& labels) {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    int n = 1;
    for (std::size_t j = 0; j < i; ++j) n += labels[j] == labels[i] ? 1 : 0;
    if (n > 1) labels[i] += "_" + std::to_string(n);
  }
}

void make_labels_unique(std::vector<LoadedController>& cs) {
  std::vector<std::string> labels;
  for (const LoadedController& c : cs) labels.push_back(c.label);
  make_unique(labels);
  for (std::size_t i = 0; i < cs.size(); ++i) cs[i].label = labels[i];
}

PaperResults load_paper(const ReportOptions& o) {
  return load_paper_results(o.paper_data.empty()
                                ? (fs::path(o.root) / "data" / "paper_results.toml").string()
                                : o.paper_data);
}

std::vector<ExperimentSpec> selected_experiments(const ReportOptions& o) {
  try {
    return select_experiments(o.experiments);
  } catch (const std::invalid_argument& e) {
    throw bicopter::InputError({{{"--experiments", 1, 1}, e.what()}});
  }
}

std::vector<ExperimentSpec> tracking_of(const std::vector<ExperimentSpec>& experiments) {
  std::vector<ExperimentSpec> tracking;
  for (const ExperimentSpec& e : experiments) {
    if (e.kind == ExperimentKind::Tracking) tracking.push_back(e);
  }
  return tracking;
}

// A TSK controller with a design file flies the model designed for the bench (`models`, by
// controller; nullopt for one that flies its profile's model as it is), as in `reproduce`.
struct Loaded {
  PaperResults paper;
  std::vector<LoadedController> controllers;
  std::vector<TuningRank> tunings;  ///< by controller
  std::vector<std::optional<BenchModel>> models;
  sim::BenchInfo bench;  ///< the bench every run uses
};

std::string compare_out(const ReportOptions& o) {
  return o.out_dir.empty() ? "runs/compare" : o.out_dir;
}

// All input is read and checked here, before any output exists.
Loaded load_all(const ReportOptions& o, const std::vector<std::string>& profiles) {
  Loaded l;
  l.paper = load_paper(o);
  const std::vector<ExperimentSpec> experiments = selected_experiments(o);
  for (const std::string& p : profiles)
    l.controllers.push_back(load_controller(p, o.root, experiments, {}, o.bench));
  make_labels_unique(l.controllers);
  for (LoadedController& c : l.controllers) {
    l.models.push_back(design_for_bench(c, o.bench, bench_label(o.bench), "bicopter compare"));
    if (l.models.back()) fly(c, *l.models.back(), compare_out(o));
  }
  l.tunings = rank_tunings(profiles, o.bench, o.root);
  if (!l.controllers.empty() && !l.controllers.front().scenarios.empty())
    l.bench = l.controllers.front().scenarios.front().bench;
  return l;
}

// One bench of `reproduce`: every controller on it, and each again on the tracking cases with the
// kalman_bias estimator.
// A profile with a tuning for the bench flies that tuning (`tunings`, by controller); a TSK
// controller with a design file flies the model designed for the bench (`models`, by controller;
// nullopt for one that flies its profile's model as it is).
struct LoadedBench {
  std::string label;
  sim::BenchInfo info;
  std::vector<LoadedController> controllers, sensitivity;
  std::vector<std::optional<BenchTuning>> tunings;
  std::vector<std::optional<BenchModel>> models;
};

std::string reproduce_out(const ReportOptions& o) { return o.out_dir.empty() ? "out" : o.out_dir; }

struct LoadedReproduction {
  PaperResults paper;
  std::vector<std::string> profiles;  ///< as given (a bench's tuning of one flies in its place)
  std::vector<LoadedBench> benches;
};

LoadedReproduction load_reproduction(const ReportOptions& o) {
  LoadedReproduction l;
  l.paper = load_paper(o);
  const std::vector<ExperimentSpec> experiments = selected_experiments(o);
  const std::vector<ExperimentSpec> tracking = tracking_of(experiments);
  std::vector<std::string> profiles = o.controllers;
  if (profiles.empty()) {
    for (const char* p : kReproduceControllers) profiles.push_back((fs::path(o.root) / p).string());
  }
  profiles = unique_files(profiles);
  l.profiles = profiles;
  const std::vector<std::string> benches = unique_files(
      o.benches.empty() ? toml_files(o.root, "benches", "bench files (*.toml)") : o.benches);
  std::vector<std::string> labels;
  for (const std::string& b : benches) labels.push_back(bench_label(b));
  make_unique(labels);
  for (std::size_t i = 0; i < benches.size(); ++i) {
    LoadedBench b;
    b.label = labels[i];
    for (const std::string& p : profiles) {
      b.tunings.push_back(bench_tuning_of(p, b.label));
      const std::string flown = b.tunings.back() ? b.tunings.back()->profile : p;
      b.controllers.push_back(load_controller(flown, o.root, experiments, {}, benches[i]));
      b.sensitivity.push_back(
          load_controller(flown, o.root, tracking, kalman_bias_overrides(), benches[i]));
      b.controllers.back().label = b.sensitivity.back().label = fs::path(p).stem().string();
    }
    make_labels_unique(b.controllers);
    for (std::size_t j = 0; j < b.controllers.size(); ++j) {
      b.models.push_back(
          design_for_bench(b.controllers[j], benches[i], b.label, "bicopter reproduce"));
      if (!b.models.back()) continue;
      fly(b.controllers[j], *b.models.back(), reproduce_out(o));
      fly(b.sensitivity[j], *b.models.back(), reproduce_out(o));
    }
    b.info = b.controllers.front().scenarios.front().bench;
    l.benches.push_back(std::move(b));
  }
  return l;
}

class Progress {
 public:
  Progress(bool quiet, std::size_t total) : quiet_(quiet), total_(total) {}
  void operator()(const std::string& label, const std::string& id) {
    ++done_;
    if (!quiet_)
      std::fprintf(stderr, "  [%zu/%zu] %s %s\n", done_, total_, label.c_str(), id.c_str());
  }

 private:
  bool quiet_;
  std::size_t total_, done_ = 0;
};

std::vector<SuiteRun> run_all(const Loaded& l, const ReportOptions& o) {
  std::size_t total = 0;
  for (const LoadedController& c : l.controllers) total += c.experiments.size();
  Progress progress(o.quiet, total);
  std::vector<SuiteRun> runs;
  for (const LoadedController& c : l.controllers) {
    runs.push_back(run_suite(c, l.paper.targets, o.threads,
                             [&](const std::string& id) { progress(c.label, id); }));
  }
  return runs;
}

// Every controller on every bench, bench by bench, with the sensitivity reruns.
std::vector<BenchRun> run_reproduction(const LoadedReproduction& l, const ReportOptions& o) {
  std::size_t total = 0;
  for (const LoadedBench& b : l.benches) {
    for (std::size_t i = 0; i < b.controllers.size(); ++i)
      total += b.controllers[i].experiments.size() + b.sensitivity[i].experiments.size();
  }
  Progress progress(o.quiet, total);
  std::vector<BenchRun> runs;
  for (const LoadedBench& b : l.benches) {
    for (std::size_t i = 0; i < b.controllers.size(); ++i) {
      const LoadedController& c = b.controllers[i];
      const std::string name = b.label + "/" + c.label;
      BenchRun r;
      r.bench_label = b.label;
      r.bench = b.info;
      r.run = run_suite(c, l.paper.targets, o.threads,
                        [&](const std::string& id) { progress(name, id); });
      r.kalman = run_suite(b.sensitivity[i], l.paper.targets, o.threads,
                           [&](const std::string& id) { progress(name + " kalman_bias", id); });
      r.place = {c.label + " on the " + b.label + " bench",
                 output::safe_component(b.label) + "/" + output::safe_component(c.label),
                 output::safe_component(b.label) + "_" + output::safe_component(c.label)};
      runs.push_back(std::move(r));
    }
  }
  return runs;
}

// Writes each run's directory (trace, metrics, manifest, plots) under `dir`.
void write_runs(const std::string& dir, const SuiteRun& run, const LoadedController& c,
                const std::string& prefix, bool plots,
                const nlohmann::json& model_design = nullptr) {
  for (std::size_t i = 0; i < run.outcomes.size(); ++i) {
    const fs::path d = fs::path(dir) / prefix / run.outcomes[i].spec.id;
    output::make_directories(d.string());
    std::string message;
    if (!write_run_files(d.string(), c.scenarios[i], run.outcomes[i].result,
                         {{c.profile}, {}, model_design}, plots, message))
      std::fprintf(stderr, "warning: %s: %s\n", d.string().c_str(), message.c_str());
  }
}

// Writes the model a controller flew, designed for the bench, when it flew one.
void write_model(output::DirectoryOutput& dir, const std::optional<BenchModel>& m) {
  if (!m) return;
  output::make_directories(dir.file("models"));
  output::write_file(dir.file(m->file), m->text);
}

void write_document(const std::string& dir, const Document& doc, const std::string& base,
                    const std::string& title) {
  output::make_directories((fs::path(dir) / "figures").string());
  for (const Block& b : doc.blocks()) {
    if (b.kind == Block::Kind::Figure) output::write_file((fs::path(dir) / b.file).string(), b.svg);
  }
  output::write_file((fs::path(dir) / (base + ".md")).string(), doc.markdown());
  output::write_file((fs::path(dir) / (base + ".html")).string(), doc.html(title));
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string fixed(double v, const char* f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string bench_sentence(const sim::BenchInfo& b) {
  return "Bench: **" + b.name + "** (" +
         (b.file.empty() ? "built in, = benches/reference.toml" : b.file) + "): " + b.description +
         ".";
}

std::string model_sentence(const BenchModel& m, const std::string& controller) {
  return "On the " + m.bench + " bench, **" + controller + "** flies [" + m.file + "](" + m.file +
         "), designed for that bench from " + m.design_file + " (rotor 2 at " +
         fixed(m.thrust_ratio, "%.4g") + " of rotor 1's thrust).";
}

// "On the paper_rig bench, **improved_tsk** flies its tuning for that bench, [profile](profile)
// (rate_scale = 0.3, ...), written by `bicopter tune ...`."
std::string tuning_sentence(const BenchTuning& t, const LoadedController& c,
                            const std::string& bench) {
  std::string keys;
  const nlohmann::json values = bench_tuning_json(t, c)["keys"];
  if (values.is_object()) {
    for (const auto& [k, v] : values.items())
      keys += (keys.empty() ? "" : ", ") + k + " = " +
              (v.is_number() ? fixed(v.get<double>(), "%.4g") : v.dump());
  }
  return "On the " + bench + " bench, **" + c.label + "** flies its tuning for that bench, `" +
         t.profile + "`" + (keys.empty() ? "" : " (" + keys + ")") +
         (t.record.command.empty() ? "" : ", written by `" + t.record.command + "`") + ".";
}

std::string provenance(const std::string& root) {
  return "Generated by `bicopter` " BICOPTER_VERSION " (" BICOPTER_GIT_REVISION
         ") from the scenarios in " +
         (fs::path(root) / "scenarios").string() + "/.";
}

// The design sections: one per bench and controller that flies a model designed for the bench.
void add_design_sections(Document& doc, const std::vector<LoadedBench>& benches,
                         const std::string& out_dir) {
  for (const LoadedBench& b : benches) {
    for (std::size_t i = 0; i < b.controllers.size(); ++i) {
      if (!b.models[i]) continue;
      const BenchModel& m = *b.models[i];
      const std::string label =
          output::safe_component(b.label) + "_" + output::safe_component(b.controllers[i].label);
      const fs::path scratch = fs::path(out_dir) / "design" / label;
      output::make_directories(scratch.string());
      std::string message;
      const DesignSectionSpec spec{m.design_file,
                                   b.controllers[i].label + " on the " + b.label + " bench", label,
                                   m.thrust_ratio};
      if (!add_design_section(doc, spec, scratch.string(), message))
        std::fprintf(stderr, "warning: design figures: %s\n", message.c_str());
    }
  }
}

nlohmann::json benches_json(const LoadedReproduction& l, const std::vector<BenchRun>& runs) {
  nlohmann::json out = nlohmann::json::array();
  std::size_t k = 0;
  for (const LoadedBench& b : l.benches) {
    nlohmann::json suites = nlohmann::json::array();
    for (std::size_t i = 0; i < b.controllers.size(); ++i, ++k) {
      const BenchRun& r = runs[k];
      suites.push_back({{"controller", r.run.label},
                        {"profile", r.run.profile},
                        {"kind", r.run.kind},
                        {"model", bench_model_json(b.controllers[i], b.models[i])},
                        {"tuning", bench_tuning_json(b.tunings[i], b.controllers[i])},
                        {"dir", r.place.dir},
                        {"experiments", experiments_json(r.run, l.paper)},
                        {"estimator_sensitivity",
                         {{"overrides", kalman_bias_overrides()},
                          {"experiments", experiments_json(r.kalman, l.paper)}}}});
    }
    out.push_back({{"label", b.label}, {"bench", sim::bench_json(b.info)}, {"runs", suites}});
  }
  return out;
}

}  // namespace

int reproduce_command(const ReportOptions& o) {
  output::stop_on_signals();
  const auto start = std::chrono::steady_clock::now();
  LoadedReproduction l;
  try {
    l = load_reproduction(o);
  } catch (const bicopter::InputError& e) {
    print_diagnostics(e);
    return 2;
  }
  return exit_code_of([&] {
    const std::string out = reproduce_out(o);
    output::DirectoryOutput dir(out);
    const std::vector<BenchRun> runs = run_reproduction(l, o);
    std::size_t k = 0;
    for (const LoadedBench& b : l.benches) {
      for (std::size_t i = 0; i < b.controllers.size(); ++i, ++k) {
        const nlohmann::json model = bench_model_json(b.controllers[i], b.models[i]);
        write_model(dir, b.models[i]);
        write_runs(dir.path(), runs[k].run, b.controllers[i], runs[k].place.dir, o.plots,
                   b.models[i] ? model : nlohmann::json());
        write_runs(dir.path(), runs[k].kalman, b.sensitivity[i],
                   runs[k].place.dir + "/sensitivity/kalman_bias", false,
                   b.models[i] ? model : nlohmann::json());
      }
    }
    const double seconds = seconds_since(start);
    const std::vector<ReproductionCheck> checks = reproduction_checks(runs, l.paper);

    Document doc;
    doc.heading(1, "The paper's experiments, reproduced in simulation");
    doc.paragraph(kDisclaimer);
    doc.paragraph(kBenchesNote);
    std::vector<std::string> about;
    const std::vector<LoadedController>& first = l.benches.front().controllers;
    for (std::size_t i = 0; i < first.size(); ++i)
      about.push_back("Controller **" + first[i].label + "** (" + first[i].kind + ", " +
                      l.profiles[i] + ").");
    for (const LoadedBench& b : l.benches) {
      about.push_back(bench_sentence(b.info));
      for (std::size_t i = 0; i < b.controllers.size(); ++i) {
        if (b.tunings[i])
          about.push_back(tuning_sentence(*b.tunings[i], b.controllers[i], b.label));
        if (b.models[i]) about.push_back(model_sentence(*b.models[i], b.controllers[i].label));
      }
    }
    doc.bullets(about);
    doc.paragraph("Paper: " + l.paper.citation + ". " + provenance(o.root) +
                  " Runs and report took " + fixed(seconds, "%.1f") +
                  " s on this host. Machine-readable: [summary.json](summary.json). Every "
                  "controller of controllers/ on the same experiments: `bicopter compare`.");
    add_headline_section(doc, runs, l.paper);
    add_checks_section(doc, checks);
    add_monte_carlo_section(doc, runs, l.paper);
    std::vector<TitledRun> titled;
    for (const BenchRun& r : runs) titled.push_back({r.place.title, &r.run});
    add_forced_readings_section(doc, titled, l.paper.targets.robust_max_deviation_deg);
    add_design_sections(doc, l.benches, dir.path());
    for (const BenchRun& r : runs) {
      add_reproduce_sections(doc, r.run, l.paper, r.place);
      add_estimator_section(doc, r.run, r.kalman, r.place.title);
    }
    write_document(dir.path(), doc, "report",
                   "bicopter-tsk: the paper's experiments in simulation");

    nlohmann::json controllers = nlohmann::json::array();
    for (std::size_t i = 0; i < first.size(); ++i)
      controllers.push_back(
          {{"label", first[i].label}, {"profile", l.profiles[i]}, {"kind", first[i].kind}});
    const nlohmann::json summary = {
        {"note", "simulated on a reconstructed plant, not hardware measurements"},
        {"benches_note", kBenchesNote},
        {"controllers", controllers},
        {"paper", l.paper.citation},
        {"targets_source", l.paper.targets_source},
        {"wall_time_s", seconds},
        {"benches", benches_json(l, runs)},
        {"checks", checks_json(checks)}};
    output::write_file(dir.file("summary.json"), summary.dump(2) + "\n");
    dir.commit();
    if (!o.quiet) {
      for (const ReproductionCheck& c : checks) {
        std::printf("%-10s %-14s %-62s %s\n", c.bench.c_str(), c.controller.c_str(), c.what.c_str(),
                    c.verdict.pass() ? "met" : "not met");
      }
      std::printf("report: %s/report.html, %s/report.md (%.1f s)\n", out.c_str(), out.c_str(),
                  seconds_since(start));
    }
  });
}

int compare_command(const ReportOptions& o) {
  output::stop_on_signals();
  const auto start = std::chrono::steady_clock::now();
  Loaded l;
  try {
    l = load_all(o, unique_files(compare_profiles(o)));
  } catch (const bicopter::InputError& e) {
    print_diagnostics(e);
    return 2;
  }
  return exit_code_of([&] {
    const std::string out = compare_out(o);
    output::DirectoryOutput dir(out);
    const std::vector<SuiteRun> runs = run_all(l, o);
    std::vector<std::string> models;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      write_model(dir, l.models[i]);
      write_runs(dir.path(), runs[i], l.controllers[i],
                 "compare/" + output::safe_component(runs[i].label), false,
                 l.models[i] ? bench_model_json(l.controllers[i], l.models[i]) : nlohmann::json());
      if (l.models[i]) models.push_back(model_sentence(*l.models[i], l.controllers[i].label));
    }
    const std::size_t reference = pick_reference(
        runs, profile_for_bench((fs::path(o.root) / kDefaultReportController).string(),
                                bench_label(o.bench)));
    const double seconds = seconds_since(start);
    Document doc;
    doc.heading(1, "Controllers compared on the paper's experiments, in simulation");
    doc.paragraph(kDisclaimer);
    doc.paragraph(bench_sentence(l.bench) + " " + provenance(o.root) + " Runs took " +
                  fixed(seconds, "%.1f") + " s. Machine-readable: [compare.json](compare.json).");
    if (!models.empty()) doc.bullets(models);
    add_comparison_sections(doc, runs, reference, l.paper, l.tunings);
    write_document(dir.path(), doc, "compare", "bicopter-tsk: controllers compared in simulation");
    nlohmann::json j = comparison_json(runs, reference, l.tunings);
    for (std::size_t i = 0; i < runs.size(); ++i)
      j["controllers"][i]["model"] = bench_model_json(l.controllers[i], l.models[i]);
    j["note"] = "simulated on a reconstructed plant, not hardware measurements";
    j["bench"] = sim::bench_json(l.bench);
    j["wall_time_s"] = seconds;
    output::write_file(dir.file("compare.json"), j.dump(2) + "\n");
    dir.commit();
    if (!o.quiet)
      std::printf("comparison: %s/compare.html (%.1f s)\n", out.c_str(), seconds_since(start));
  });
}

}  // namespace bicopter
