// infer_command.cpp — see infer_command.hpp and docs/infer.md.
#include "infer_command.hpp"

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include "bench_option.hpp"
#include "bicopter/diagnostic.hpp"
#include "bicopter/output/file_output.hpp"
#include "bicopter/output/interrupt.hpp"
#include "bicopter/print_diagnostics.hpp"
#include "bicopter/report/exit_code.hpp"
#include "infer/infer.hpp"
#include "infer/report.hpp"
#include "sim/bench_file.hpp"

namespace {

namespace fs = std::filesystem;

struct InferOptions {
  infer::Options run;
  std::string reading = "additive";
  std::string out, report;
  bool quiet = false;
};

std::string command_line(const InferOptions& o, const std::string& report) {
  std::string s = "bicopter infer";
  if (!o.run.start_bench.empty()) s += " --bench " + o.run.start_bench;
  s += " --targets " + o.run.targets + " --design " + o.run.design + " --scenarios " +
       o.run.scenarios + " --reading " + o.reading + " --budget " + std::to_string(o.run.budget) +
       " --seed " + std::to_string(o.run.seed) + " --out " + o.out + " --report " + report;
  return s;
}

void infer_command(InferOptions o) {
  bicopter::output::stop_on_signals();
  o.run.reading =
      o.reading == "override" ? infer::ForcedReading::Override : infer::ForcedReading::Additive;
  const std::string report =
      !o.report.empty()
          ? o.report
          : (fs::path(o.out).parent_path() / (fs::path(o.out).stem().string() + "_infer.md"))
                .string();
  const int code = bicopter::exit_code_of([&] {
    const infer::Problem problem = infer::load_problem(o.run);
    // Both destinations are checked before the (long) fit.
    bicopter::output::FileOutput bench_file(o.out);
    bicopter::output::FileOutput report_file(report);
    const auto progress = [&](const fit::Step& s) {
      if (o.quiet || !(s.improved || s.eval % 25 == 0)) return;
      std::fprintf(stderr, "infer: eval %4d %-6s cost %-10.5g best %-10.5g%s\n", s.eval,
                   s.stage.c_str(), s.cost, s.best, s.improved ? " *" : "");
    };
    const infer::Inference r = infer::infer(problem, o.run, progress);
    const std::string line = command_line(o, report);
    sim::BenchText text;
    text.name = fs::path(o.out).stem().string();
    text.description = "inferred from the paper's reported figures by bicopter infer (" +
                       infer::summary_line(r) + ")";
    text.header = {
        fs::path(o.out).filename().string() +
            " — a bench inferred by `bicopter infer` from the paper's reported figures "
            "(docs/infer.md). Simulation, not measurement: the bench, within physical priors, on "
            "which the paper's e-only controller comes closest to the paper's calibration "
            "figures; the report says which figures it meets and which it misses.",
        "command:  " + line, "revision: bicopter " BICOPTER_VERSION " (" BICOPTER_GIT_REVISION ")",
        "report:   " + report,
        "Keys marked \"inferred\" carry their value, prior range and source; every other key is "
        "the start bench's (" +
            (o.run.start_bench.empty() ? std::string("the reference bench") : o.run.start_bench) +
            ", with its sources in benches/reference.toml)."};
    text.sources = infer::bench_sources(problem, r);
    std::ostringstream bench_text;
    sim::write_bench(r.bench, text, bench_text);
    sim::SimConfig check;
    sim::load_bench_text(bench_text.str(), o.out, check);  // round trip before anything moves
    bench_file.write(bench_text.str());
    report_file.write(infer::report_markdown(problem, o.run, r, line));
    bench_file.commit();
    report_file.commit();
    if (!o.quiet) {
      std::printf("%s", fit::table(r.fit.uncertainty).c_str());
      std::printf("%s\n", infer::summary_line(r).c_str());
      std::printf("%.0f s; written to %s and %s\n", r.seconds, o.out.c_str(), report.c_str());
    }
  });
  if (code != 0) throw CLI::RuntimeError(code);
}

}  // namespace

Command register_infer(CLI::App& parent) {
  auto o = std::make_shared<InferOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "infer",
      "Infer the bench parameters the datasheets leave open (inertia, bearing and propeller "
      "damping, restoring stiffness, rotor lag, rotor mismatch, command authority, vibration) "
      "from the paper's reported figures: the paper's e-only controller is designed for each "
      "candidate by the control-curve method, the calibration experiments run on it and their "
      "estimate-based figures are fitted within physical priors; write the bench file and a "
      "report with every figure's residual and what the figures pin down (docs/infer.md).");
  bicopter::add_bench_option(cmd, o->run.start_bench)
      ->description(
          "start bench file: the known values and the starting guesses (default: the "
          "reference bench, benches/reference.toml)");
  cmd->add_option("--targets", o->run.targets,
                  "the paper's figures with their sources (default: data/paper_results.toml)");
  cmd->add_option("--design", o->run.design,
                  "the control-curve design of the paper's e-only controller, without rate or "
                  "integral terms (default: models/paper_e_only.design.toml)");
  cmd->add_option("--scenarios", o->run.scenarios,
                  "directory of the paper's experiments (track_10.toml, ...; default: scenarios)");
  cmd->add_option("--out", o->out, "bench file to write (TOML, for --bench)")->required();
  cmd->add_option("--report", o->report,
                  "report to write (markdown; default: <out stem>_infer.md beside --out)");
  cmd->add_option("--reading", o->reading,
                  "reading of the forced-rotor runs that is fitted: additive (the split is "
                  "added to the running controller's command) or override (it replaces it); "
                  "the other is shown (default: additive, docs/infer.md)")
      ->check(CLI::IsMember({"additive", "override"}));
  cmd->add_option("--budget", o->run.budget,
                  "evaluations of the calibration cost: two thirds global (GN_CRS2_LM), the rest "
                  "local (LN_BOBYQA) (default: 3000, as benches/paper_rig.toml was made)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", o->run.seed, "seed of the global stage (default: 1)");
  cmd->add_option("--threads", o->run.threads, "worker threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--quiet", o->quiet, "no progress or summary");
  cmd->callback([o] { infer_command(*o); });
  return {cmd, ran_during_parsing};
}
