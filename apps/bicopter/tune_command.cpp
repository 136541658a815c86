// tune_command.cpp — see tune_command.hpp and docs/tuning.md.
#include "tune_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "bench_option.hpp"
#include "bicopter/diagnostic.hpp"
#include "bicopter/output/file_output.hpp"
#include "bicopter/output/interrupt.hpp"
#include "bicopter/print_diagnostics.hpp"
#include "bicopter/report/exit_code.hpp"
#include "sim/fields.hpp"
#include "tune/evaluate.hpp"
#include "tune/optimise.hpp"
#include "tune/profile.hpp"
#include "tune/spec.hpp"

namespace {

namespace fs = std::filesystem;

struct TuneOptions {
  std::string spec, out, start, bench;
  std::vector<std::string> dropped;  ///< METRIC@SCENARIO: constraints not checked there
  int max_evals = -1;                ///< −1: the spec's
  long long seed = -1;               ///< −1: the spec's
  int threads = 0;
  bool quiet = false;
  bool evaluate = false;
};

std::string leaf(const std::string& key) { return key.substr(key.rfind('.') + 1); }

std::string values_text(const tune::Spec& spec, const std::vector<double>& x) {
  std::string s;
  char buf[64];
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%s=%.5g", i ? " " : "", leaf(spec.parameters[i].key).c_str(),
                  x[i]);
    s += buf;
  }
  return s;
}

void print_breakdown(const tune::Spec& spec, const tune::Evaluation& e, const char* title) {
  std::printf("%s: cost %.6g = terms %.6g + penalty %.6g (%s)\n", title, e.cost, e.objective,
              e.penalty, e.feasible ? "feasible" : "infeasible");
  for (std::size_t s = 0; s < spec.scenarios.size(); ++s) {
    const tune::ScenarioOutcome& o = e.scenarios[s];
    std::printf("  %-22s w %-4g", o.name.c_str(), spec.scenarios[s].weight);
    if (!o.failure.empty()) {
      std::printf(" failed: %s\n", o.failure.c_str());
      continue;
    }
    if (spec.scenarios[s].weight == 0.0) {
      std::printf(" (constraints only)\n");
      continue;
    }
    for (const tune::CostTerm& t : spec.cost)
      std::printf(" %s %.4g", t.metric.c_str(), o.metrics.at(t.metric));
    std::printf(" -> %.5g\n", o.cost);
  }
  for (const std::string& v : e.violations) std::printf("  violated: %s\n", v.c_str());
}

std::string command_line(const TuneOptions& o, const std::string& out) {
  std::string s = "bicopter tune " + o.spec;
  if (!o.start.empty()) s += " --start " + o.start;
  if (!o.bench.empty()) s += " --bench " + o.bench;
  for (const std::string& d : o.dropped) s += " --drop-constraint " + d;
  s += " --out " + out;
  if (o.max_evals >= 0) s += " --max-evals " + std::to_string(o.max_evals);
  if (o.seed >= 0) s += " --seed " + std::to_string(o.seed);
  return s;
}

std::vector<std::string> header(const tune::Spec& spec, const TuneOptions& o,
                                const std::string& out, const std::string& log_name,
                                const tune::TuneResult& r) {
  std::vector<std::string> h = {
      fs::path(out).filename().string() +
          " — a controller profile written by `bicopter tune`; do not edit it by hand, change",
      "the spec and re-run the command (the result does not depend on --threads).",
      "command:   " + command_line(o, out),
      "spec:      " + spec.file + ", start profile " + spec.start_profile,
      "bench:     " + (spec.bench.empty() ? std::string("reference (built in)") : spec.bench),
      "revision:  bicopter " BICOPTER_VERSION " (" BICOPTER_GIT_REVISION ")"};
  if (spec.design_for_bench)
    h.insert(h.begin() + 5,
             "model:     " + fs::path(spec.designed_model_file).lexically_normal().string() +
                 " as designed for the bench from " + spec.design_file);
  std::string algorithm = spec.algorithm + " (max_evals " + std::to_string(spec.max_evals) + ")";
  if (!spec.global_algorithm.empty())
    algorithm = spec.global_algorithm + " (max_evals " + std::to_string(spec.global_evals) +
                "), then " + algorithm;
  h.push_back("algorithm: " + algorithm + ", seed " + std::to_string(spec.seed));
  std::string stops;
  for (const std::string& s : r.stop_reasons) stops += (stops.empty() ? "" : "; ") + s;
  h.push_back("evals:     " + std::to_string(r.evals) + " after the start point (" + stops + ")");
  h.push_back("cost:      " + sim::exact_number(r.initial.cost) + " (start) -> " +
              sim::exact_number(r.final.cost) + " (tuned), " +
              (r.final.feasible ? "all constraints met" : "constraints VIOLATED"));
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    h.push_back("           " + spec.parameters[i].key + ": " + sim::exact_number(r.start[i]) +
                " -> " + sim::exact_number(r.best[i]));
  }
  h.push_back("log:       " + log_name);
  return h;
}

[[noreturn]] void fail(const bicopter::InputError& e) {
  bicopter::print_diagnostics(e);
  throw CLI::RuntimeError(2);
}

void tune_command(const TuneOptions& o) {
  bicopter::output::stop_on_signals();
  tune::Spec spec;
  try {
    spec = tune::load_spec(o.spec, o.start, o.bench);
    for (const std::string& d : o.dropped) {
      const std::size_t at = d.find('@');
      const bicopter::SourcePlace place{"--drop-constraint", 1, 1};
      if (at == std::string::npos || at == 0 || at + 1 == d.size())
        throw bicopter::InputError({{place, "'" + d + "': expected METRIC@SCENARIO"}});
      tune::drop_constraint(spec, d.substr(0, at), d.substr(at + 1), place);
    }
  } catch (const bicopter::InputError& e) {
    fail(e);
  }
  if (o.max_evals >= 0) spec.max_evals = o.max_evals;
  if (o.seed >= 0) spec.seed = static_cast<std::uint64_t>(o.seed);
  const tune::Evaluator evaluator(spec, o.threads);
  if (o.evaluate) {
    print_breakdown(spec, evaluator.evaluate_profile(spec.start_profile),
                    spec.start_profile.c_str());
    return;
  }
  const std::string out = !o.out.empty() ? o.out : spec.output;
  if (out.empty()) {
    fail(bicopter::InputError(
        {{{spec.file, 1, 1}, "no output profile: give --out or [tune] output = \"...\""}}));
  }

  const int code = bicopter::exit_code_of([&] {
    const fs::path out_path(out);
    const std::string log_name = out_path.stem().string() + ".tune_log.csv";
    const std::string log_path = (out_path.parent_path() / log_name).string();
    // Both destinations are checked before the (long) optimisation.
    bicopter::output::FileOutput log_file(log_path);
    bicopter::output::FileOutput profile(out);
    auto progress = [&](const tune::LogRow& row, bool improved) {
      if (o.quiet || !(improved || row.eval % 25 == 0)) return;
      std::fprintf(stderr, "tune: eval %4d %-6s cost %-12.6g best %-12.6g%s %s\n", row.eval,
                   row.stage.c_str(), row.cost, row.best, improved ? " *" : "  ",
                   values_text(spec, row.x).c_str());
    };
    const tune::TuneResult r = tune::optimise(spec, evaluator, progress);
    log_file.write(tune::log_csv(spec, r));
    profile.write(tune::tuned_profile(spec, r.best, header(spec, o, out, log_name, r), out));
    log_file.commit();
    profile.commit();
    if (!o.quiet) {
      print_breakdown(spec, r.initial, "start");
      print_breakdown(spec, r.final, "tuned");
      std::printf("tuned: %s\nwritten to %s and %s\n", values_text(spec, r.best).c_str(),
                  out.c_str(), log_path.c_str());
    }
  });
  if (code != 0) throw CLI::RuntimeError(code);
}

}  // namespace

Command register_tune(CLI::App& parent) {
  auto o = std::make_shared<TuneOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "tune",
      "Tune a controller profile's keys with NLopt to minimise a spec's cost over its scenarios "
      "(docs/tuning.md); write the tuned profile and <name>.tune_log.csv beside it, atomically.");
  cmd->add_option("spec", o->spec, "tuning spec (TOML), e.g. tuning/pid.toml")->required();
  cmd->add_option("--out", o->out, "tuned profile to write (default: the spec's [tune] output)");
  cmd->add_option("--start", o->start, "start from this controller profile instead of the spec's");
  bicopter::add_bench_option(cmd, o->bench);
  cmd->add_option("--drop-constraint", o->dropped,
                  "METRIC@SCENARIO: do not check the spec's constraint on METRIC in SCENARIO, for "
                  "a bench on which no controller can meet it (repeatable; recorded in the "
                  "profile's header)");
  cmd->add_option("--max-evals", o->max_evals,
                  "evaluations of the local stage (default: the spec's max_evals)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", o->seed, "NLopt seed (default: the spec's seed)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads", o->threads,
                  "worker threads per evaluation (0 = all cores; results do not depend on it)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", o->quiet, "no progress or summary");
  cmd->add_flag(
      "--evaluate", o->evaluate,
      "only print the cost of the start profile (or --start), per scenario; write nothing");
  cmd->callback([o] { tune_command(*o); });
  return {cmd, ran_during_parsing};
}
