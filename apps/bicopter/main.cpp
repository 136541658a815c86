// bicopter — the command line of bicopter-tsk (thin: parses, calls sim/ and interop/).
//   bicopter run SCENARIO [--controller PROFILE]... [--set key=value]... [--out DIR]
//                [--threads N] [--no-plots] [--quiet]
//   bicopter reproduce [--out DIR] [--controller PROFILE] [--threads N] [--quiet]
//   bicopter compare [--out DIR] [--controller PROFILE]... [--threads N] [--quiet]
//   bicopter keys        every scenario key with its type and default value
//   bicopter fis eval|convert|surface|codegen   FLL/FIS/FLD models (interop/README.md)
//   bicopter design DESIGN --out MODEL [--figures DIR]   control curves → TSK model
//   bicopter rig --port DEVICE [...]            the rig firmware's ground station (rig_command.hpp)
//   bicopter station [--port D | --sil] [RUN...] the ground station in the browser (station/)
//   bicopter mamdani-fll SCENARIO [--set key=value]... [--out FILE]   the Mamdani controller as FLL
//   bicopter tune SPEC [--out PROFILE] ...      tune a controller profile (docs/tuning.md)
#include <CLI/CLI.hpp>
#include <cstdio>

#include "design_command.hpp"
#include "fis_command.hpp"
#include "mamdani_fll_command.hpp"
#include "report_command.hpp"
#include "rig_command.hpp"
#if BICOPTER_HAS_STATION
#include "station/station_command.hpp"
#endif
#include "run_command.hpp"
#include "sim/scenario.hpp"
#include "tune_command.hpp"

namespace {

int keys_command() {
  sim::SimConfig c;
  for (const sim::Field& f : sim::config_fields(c)) {
    std::printf("%-44s %-28s default %s\n", f.key.c_str(), f.kind.c_str(), f.get().dump().c_str());
  }
  std::printf("%-44s %s\n", "[[trajectory.move]]", "start_s, target_deg, duration_s, shape");
  std::printf(
      "%-44s %s\n", "[[disturbance.forced_rotors]]",
      "start_s, period_s, duration_s, count, rotor1_duty_pct, rotor2_duty_pct, swap_each_time");
  std::printf("%-44s %s\n", "[[disturbance.torque_impulse]]", "start_s, duration_s, torque_n_m");
  std::printf("%-44s %s\n", "[[disturbance.payload_step]]", "start_s, mass_kg, position_m");
  std::printf("%-44s %s\n", "[[disturbance.sensor_dropout]]", "start_s, duration_s, mode");
  std::printf("\nRanges, units and meanings: docs/simulator.md\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "bicopter: simulate the 1-DOF bicopter bench (plant, rotors, MPU6050, estimator) "
      "under a TSK, PID or Mamdani controller, write traces, metrics and plots; read, write, "
      "evaluate "
      "and compile fuzzy models (FLL, FIS, FLD)."};
  app.set_version_flag("--version", std::string(BICOPTER_VERSION) + " (" BICOPTER_GIT_REVISION ")");
  app.require_subcommand(1);

  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand(
      "run",
      "Run one scenario (or its Monte Carlo batch) and write trace.csv, metrics.json, "
      "manifest.json and plots into the output directory, atomically.");
  run_cmd
      ->add_option("scenario", run.scenario, "scenario file (TOML), e.g. scenarios/track_10.toml")
      ->required();
  run_cmd->add_option("--controller", run.profiles,
                      "controller profile: a TOML file of [controller...] tables, e.g. "
                      "controllers/pid.toml (repeatable; applied before --set)");
  run_cmd
      ->add_option("--set", run.overrides,
                   "override a scenario key, e.g. --set plant.inertia_kg_m2=0.02 "
                   "(value in TOML syntax; repeatable; see `bicopter keys`)")
      ->allow_extra_args(false);
  run_cmd->add_option("--out", run.out_dir,
                      "output directory (default runs/<scenario name>); "
                      "replaced only when the run is complete");
  run_cmd->add_option("--threads", run.threads, "worker threads for Monte Carlo (0 = all cores)")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_flag_callback(
      "--no-plots", [&run] { run.plots = false; }, "do not run gnuplot");
  run_cmd->add_flag("--quiet", run.quiet, "no progress or summary");

  bicopter::ReportOptions reproduce, compare;
  auto report_options = [](CLI::App* cmd, bicopter::ReportOptions& r) {
    cmd->add_option("--experiments", r.experiments,
                    "run only these suite experiments (comma-separated ids, e.g. "
                    "step_10,track_10; default: all)")
        ->delimiter(',');
    cmd->add_option("--root", r.root,
                    "directory holding scenarios/, controllers/ and data/ (default: .)");
    cmd->add_option("--paper-data", r.paper_data,
                    "the paper's reported numbers (default: ROOT/data/paper_results.toml)");
    cmd->add_option("--threads", r.threads, "worker threads for Monte Carlo (0 = all cores)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag_callback(
        "--no-plots", [&r] { r.plots = false; }, "no gnuplot figures in the run directories");
    cmd->add_flag("--quiet", r.quiet, "no progress or summary");
  };
  CLI::App* reproduce_cmd = app.add_subcommand(
      "reproduce",
      "Run every experiment of the paper in simulation (10-degree step, five tracking cases, "
      "three robustness runs, three Monte Carlo batches) and write report.md, report.html "
      "(self-contained), summary.json and one run directory per experiment, atomically.");
  reproduce_cmd->add_option("--out", reproduce.out_dir, "output directory (default out)");
  reproduce_cmd->add_option("--controller", reproduce.controllers,
                            std::string("controller profile reported on (default ROOT/") +
                                bicopter::kDefaultReportController + ")");
  report_options(reproduce_cmd, reproduce);
  CLI::App* compare_cmd = app.add_subcommand(
      "compare",
      "Run several controllers on the paper's experiments and write a Table 9-style "
      "comparison (compare.md, compare.html, compare.json), atomically.");
  compare_cmd->add_option("--out", compare.out_dir, "output directory (default runs/compare)");
  compare_cmd->add_option(
      "--controller", compare.controllers,
      "controller profile (repeatable; default: every ROOT/controllers/*.toml)");
  report_options(compare_cmd, compare);

  CLI::App* keys_cmd =
      app.add_subcommand("keys", "List every scenario key with its type and default.");
  CLI::App* fis_cmd = bicopter::interop::add_fis_command(app);
  int design_exit = 0;
  CLI::App* design_cmd = add_design_command(app, design_exit);
  bicopter::RigOptions rig;
  CLI::App* rig_cmd = bicopter::add_rig_command(app, rig);
#if BICOPTER_HAS_STATION
  bicopter::StationOptions station;
  CLI::App* station_cmd = bicopter::add_station_command(app, station);
#endif
  MamdaniFllOptions fll;
  CLI::App* fll_cmd = app.add_subcommand(
      "mamdani-fll",
      "Write the scenario's Mamdani controller (controller.kind = \"mamdani\") as a fuzzylite "
      "FLL file, to standard output or --out.");
  fll_cmd->add_option("scenario", fll.scenario, "scenario file (TOML)")->required();
  fll_cmd->add_option("--set", fll.overrides, "override a scenario key (as for run)")
      ->allow_extra_args(false);
  fll_cmd->add_option("--out", fll.out, "FLL file to write (default: standard output)");
  CLI::App* tune_cmd = add_tune_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {  // a subcommand failed in its callback; it said why
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  if (keys_cmd->parsed()) return keys_command();
  if (reproduce_cmd->parsed()) return bicopter::reproduce_command(reproduce);
  if (compare_cmd->parsed()) return bicopter::compare_command(compare);
  if (fis_cmd->parsed() || tune_cmd->parsed()) return 0;  // they ran during parsing
  if (design_cmd->parsed()) return design_exit;
  if (rig_cmd->parsed()) return bicopter::rig_command(rig);
#if BICOPTER_HAS_STATION
  if (station_cmd->parsed()) return bicopter::station_command(station);
#endif
  if (fll_cmd->parsed()) return mamdani_fll_command(fll);
  return run_command(run);
}
