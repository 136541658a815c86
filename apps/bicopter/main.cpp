// bicopter — the command line of bicopter-tsk: it parses, the libraries (report/, sim/, design/,
// tune/, interop/) do the work. Each subcommand registers itself (command.hpp).
//   bicopter run SCENARIO [--bench BENCH] [--controller PROFILE]... [--set key=value]...
//                [--out DIR] [--threads N] [--no-plots] [--quiet]
//   bicopter reproduce [--out DIR] [--bench BENCH] [--controller PROFILE] [--threads N] [--quiet]
//   bicopter compare [--out DIR] [--bench BENCH] [--controller PROFILE]... [--threads N] [--quiet]
//   bicopter keys        every scenario key with its type and default value
//   bicopter fis eval|convert|surface|codegen   FLL/FIS/FLD models (interop/README.md)
//   bicopter design DESIGN --out MODEL [--figures DIR]   control curves → TSK model
//   bicopter firmware PROFILE --out DIR         a controller profile as firmware data
//   bicopter rig --port DEVICE [...]            the rig firmware's ground station (rig_command.hpp)
//   bicopter station [--port D | --sil] [RUN...] the ground station in the browser (station/)
//   bicopter mamdani-fll SCENARIO [--set key=value]... [--out FILE]   the Mamdani controller as FLL
//   bicopter tune SPEC [--bench BENCH] [--out PROFILE] ...   tune a profile (docs/tuning.md)
//   bicopter infer --out BENCH [--bench START] [--budget N]   a bench from the paper's figures
#include <CLI/CLI.hpp>
#include <vector>

#include "command.hpp"
#include "design_command.hpp"
#include "firmware_command.hpp"
#include "fis_command.hpp"
#include "identify_command.hpp"
#include "infer_command.hpp"
#include "keys_command.hpp"
#include "learn_command.hpp"
#include "mamdani_fll_command.hpp"
#include "report_cli.hpp"
#include "rig_command.hpp"
#include "run_command.hpp"
#if BICOPTER_HAS_STATION
#include "station/station_command.hpp"
#endif
#include "tune_command.hpp"

namespace {

// `fis eval|convert|surface|codegen` (interop's command line) does its work while parsing.
Command register_fis(CLI::App& parent) {
  return {bicopter::interop::add_fis_command(parent), ran_during_parsing};
}

// Every subcommand, in the order `bicopter --help` lists them; a new one is one more line.
// clang-format off
constexpr RegisterCommand kCommands[] = {
    register_run,
    register_reproduce,
    register_compare,
    register_keys,
    register_fis,
    register_design,
    register_firmware,
    bicopter::register_rig,
#if BICOPTER_HAS_STATION
    bicopter::register_station,
#endif
    register_mamdani_fll,
    register_tune,
    register_identify,
    register_infer,
    register_learn,
};
// clang-format on

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "bicopter: simulate the 1-DOF bicopter bench (plant, rotors, MPU6050, estimator) "
      "under a TSK, PID or Mamdani controller, write traces, metrics and plots; read, write, "
      "evaluate "
      "and compile fuzzy models (FLL, FIS, FLD)."};
  app.set_version_flag("--version", std::string(BICOPTER_VERSION) + " (" BICOPTER_GIT_REVISION ")");
  app.require_subcommand(1);
  std::vector<Command> commands;
  for (const RegisterCommand add : kCommands) commands.push_back(add(app));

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
  for (const Command& c : commands) {
    if (c.app->parsed()) return c.run();
  }
  return 2;  // unreachable: require_subcommand(1) makes parse() fail without one
}
