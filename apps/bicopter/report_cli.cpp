#include "report_cli.hpp"

#include <memory>
#include <string>

#include "bench_option.hpp"
#include "bicopter/report/report_command.hpp"

namespace {

// The options both report commands share.
void add_report_options(CLI::App* cmd, bicopter::ReportOptions& r) {
  cmd->add_option("--experiments", r.experiments,
                  "run only these suite experiments (comma-separated ids, e.g. "
                  "step_10,track_10; default: all)")
      ->delimiter(',');
  cmd->add_option("--root", r.root,
                  "directory holding scenarios/, controllers/, benches/ and data/ (default: .)");
  cmd->add_option("--paper-data", r.paper_data,
                  "the paper's reported numbers (default: ROOT/data/paper_results.toml)");
  cmd->add_option("--threads", r.threads, "worker threads for Monte Carlo (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag_callback(
      "--no-plots", [&r] { r.plots = false; }, "no gnuplot figures in the run directories");
  cmd->add_flag("--quiet", r.quiet, "no progress or summary");
}

}  // namespace

Command register_reproduce(CLI::App& parent) {
  auto o = std::make_shared<bicopter::ReportOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "reproduce",
      "Run every experiment of the paper in simulation (10-degree step, five tracking cases, "
      "the robustness runs in both readings, three Monte Carlo batches) under the paper's "
      "controller and the project's improved TSK on every bench, each designed for that bench "
      "from its design file (written to models/<bench>_<controller>.toml), and write report.md, "
      "report.html (self-contained), summary.json and one run directory per bench, controller "
      "and experiment, atomically.");
  cmd->add_option("--out", o->out_dir, "output directory (default out)");
  cmd->add_option("--controller", o->controllers,
                  std::string("controller profile DIR/NAME.toml (repeatable; default ROOT/") +
                      bicopter::kReproduceControllers[0] + " and ROOT/" +
                      bicopter::kReproduceControllers[1] +
                      "); on the bench BENCH.toml it flies DIR/BENCH/NAME.toml when that exists");
  cmd->add_option("--bench", o->benches,
                  "bench file (repeatable; default: every ROOT/benches/*.toml, sorted; "
                  "docs/benches.md)");
  add_report_options(cmd, *o);
  return {cmd, [o] { return bicopter::reproduce_command(*o); }};
}

Command register_compare(CLI::App& parent) {
  auto o = std::make_shared<bicopter::ReportOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "compare",
      "Run several controllers on the paper's experiments and write a Table 9-style "
      "comparison (compare.md, compare.html, compare.json), atomically.");
  cmd->add_option("--out", o->out_dir, "output directory (default runs/compare)");
  cmd->add_option("--controller", o->controllers,
                  "controller profile DIR/NAME.toml (repeatable; default: every "
                  "ROOT/controllers/*.toml); on --bench BENCH.toml it flies DIR/BENCH/NAME.toml "
                  "when that exists");
  bicopter::add_bench_option(cmd, o->bench);
  add_report_options(cmd, *o);
  return {cmd, [o] { return bicopter::compare_command(*o); }};
}
