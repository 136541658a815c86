// identify_command.cpp — see identify_command.hpp and docs/identify.md.
#include "identify_command.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bicopter/diagnostic.hpp"
#include "bicopter/output/directory_output.hpp"
#include "bicopter/output/file_output.hpp"
#include "bicopter/output/gnuplot.hpp"
#include "bicopter/output/interrupt.hpp"
#include "bicopter/print_diagnostics.hpp"
#include "bicopter/report/exit_code.hpp"
#include "flight_log_csv.hpp"
#include "identify/identify.hpp"
#include "identify/report.hpp"
#include "sim/bench_file.hpp"
#include "telemetry_log.hpp"

namespace {

namespace fs = std::filesystem;

struct IdentifyOptions {
  std::string log, bench, out, report;
  std::vector<std::string> free, fix;
  double holdout = 0.3;
  bool plots = true;
  bool quiet = false;
};

[[noreturn]] void fail(const bicopter::InputError& e) {
  bicopter::print_diagnostics(e);
  throw CLI::RuntimeError(2);
}

[[noreturn]] void fail_at(const std::string& file, long line, long column,
                          const std::string& what) {
  fail(bicopter::InputError({{{file, line, column}, what}}));
}

void check_names(const identify::ModelBench& start, const std::vector<std::string>& names,
                 const char* option) {
  const std::vector<identify::Unknown> known = identify::unknowns(start, 1500.0);
  std::string list;
  for (const identify::Unknown& u : known) list += (list.empty() ? "" : ", ") + u.prior.name;
  for (const std::string& name : names) {
    bool found = false;
    for (const identify::Unknown& u : known) found = found || u.prior.name == name;
    if (!found)
      fail(bicopter::InputError(
          {{{option, 0, 0}, "no unknown named '" + name + "' (the unknowns: " + list + ")"}}));
  }
}

std::string command_line(const IdentifyOptions& o, const std::string& report) {
  std::string s = "bicopter identify " + o.log;
  if (!o.bench.empty()) s += " --bench " + o.bench;
  s += " --out " + o.out + " --report " + report;
  for (const std::string& f : o.free) s += " --free " + f;
  for (const std::string& f : o.fix) s += " --fix " + f;
  return s;
}

std::string plot_script(const std::string& log) {
  const std::string title = bicopter::output::gnuplot_string("identified bench against " + log);
  return bicopter::output::gnuplot_csv_figures(
      "The identified bench against the log (run: gnuplot plots.gp).",
      R"gp(  set output "overlay.".fmt
  set multiplot layout 2,1 title )gp" +
          title + R"gp(
  set xlabel "time [s]"
  set ylabel "estimate [deg]"
  plot "overlay.csv" using 1:($2 == 2 ? $3 : 1/0) with lines lc "grey" title "logged (held out)", \
       "" using 1:($2 < 2 ? $3 : 1/0) with lines lc "black" title "logged (estimation)", \
       "" using 1:4 with lines lc "red" title "simulated"
  set ylabel "gyro rate [deg/s]"
  plot "overlay.csv" using 1:5 with lines lc "black" title "logged", \
       "" using 1:6 with lines lc "red" title "simulated"
  unset multiplot
  set output "residual_acf.".fmt
  set title "autocorrelation of the held-out residuals (95 % band of white noise)"
  set xlabel "lag [samples]"
  set ylabel "rho"
  plot "residual_acf.csv" using 1:2 with impulses lw 2 title "estimate", \
       "" using ($1 + 0.2):3 with impulses lw 2 title "rate", \
       "" using 1:4 with lines dt 2 lc "black" title "band", "" using 1:(-$4) with lines dt 2 lc "black" notitle
  unset output
)gp");
}

void identify_command(const IdentifyOptions& o) {
  bicopter::output::stop_on_signals();
  std::vector<bicopter::TelemetryRow> rows;
  identify::ModelBench start;
  try {
    rows = bicopter::read_telemetry_csv(o.log);
    if (!o.bench.empty()) sim::load_bench(o.bench, start.config);
  } catch (const bicopter::InputError& e) {
    fail(e);
  }
  const bicopter::Flight flight = bicopter::flight_of(rows, o.log);
  if (flight.log.size() == 0)
    fail_at(o.log, 2, 1,
            "no armed flight in the log (no row with state 1 outside a landing or "
            "motor test)");
  identify::Options options;
  options.validation_fraction = o.holdout;
  options.free = o.free;
  options.fix = o.fix;
  check_names(start, o.free, "--free");
  check_names(start, o.fix, "--fix");
  const std::size_t needed = identify::minimum_samples(options, flight.log.period_s);
  if (flight.log.size() < needed) {
    char what[200];
    std::snprintf(what, sizeof what,
                  "the armed flight (lines %ld–%ld) is %zu samples, %.1f s; the identification "
                  "needs %zu (%.1f s)",
                  flight.first_line, flight.last_line, flight.log.size(),
                  static_cast<double>(flight.log.size()) * flight.log.period_s, needed,
                  static_cast<double>(needed) * flight.log.period_s);
    fail_at(o.log, flight.last_line, 1, what);
  }
  const std::string report =
      !o.report.empty()
          ? o.report
          : (fs::path(o.out).parent_path() / (fs::path(o.out).stem().string() + "_identify"))
                .string();

  const int code = bicopter::exit_code_of([&] {
    // Both destinations are checked before the (long) fit.
    bicopter::output::FileOutput bench_file(o.out);
    bicopter::output::DirectoryOutput report_dir(report);
    const auto progress = [&](const fit::Step& s) {
      if (o.quiet || !(s.improved || s.eval % 100 == 0)) return;
      std::fprintf(stderr, "identify: eval %5d %-6s cost %-12.6g best %-12.6g%s\n", s.eval,
                   s.stage.c_str(), s.cost, s.best, s.improved ? " *" : "");
    };
    identify::Identification r;
    try {
      r = identify::identify(start, flight.log, options, progress);
    } catch (const fit::FitError& e) {  // a log that cannot be fitted (it does not move)
      throw bicopter::InputError({{{o.log, flight.first_line, 1}, e.what()}});
    }
    sim::BenchText text;
    text.name = fs::path(o.out).stem().string();
    text.description = "identified from " + o.log + " by bicopter identify";
    text.header = {fs::path(o.out).filename().string() +
                       " — a bench written by `bicopter identify`; re-run the command rather than "
                       "editing the identified values by hand.",
                   "command:  " + command_line(o, report),
                   "revision: bicopter " BICOPTER_VERSION " (" BICOPTER_GIT_REVISION ")",
                   "report:   " + report + "/report.md"};
    text.sources = identify::bench_sources(r, o.log);
    std::ostringstream bench_text;
    sim::write_bench(r.fitted.config, text, bench_text);
    bench_file.write(bench_text.str());

    const std::string md = identify::report_markdown(r, flight.log, command_line(o, report));
    bicopter::output::write_file(report_dir.file("report.md"), md);
    bicopter::output::write_file(report_dir.file("overlay.csv"),
                                 identify::overlay_csv(r, flight.log));
    bicopter::output::write_file(report_dir.file("residual_acf.csv"),
                                 identify::residual_acf_csv(r));
    bicopter::output::write_file(report_dir.file("plots.gp"), plot_script(o.log));
    std::string plot_message;
    if (o.plots && !bicopter::output::render_plots(report_dir.path(), "plots.gp", plot_message))
      std::fprintf(stderr, "identify: no figures: %s\n", plot_message.c_str());
    bench_file.commit();
    report_dir.commit();
    if (!o.quiet) {
      std::printf("%s", fit::table(r.fit.uncertainty).c_str());
      std::printf("held out: estimate fit %.1f %%, rate fit %.1f %%; residuals %s\n",
                  r.theta.fit_percent, r.rate.fit_percent,
                  r.theta.whiteness.white && r.rate.whiteness.white ? "white" : "not white");
      std::printf("written to %s and %s/\n", o.out.c_str(), report.c_str());
    }
  });
  if (code != 0) throw CLI::RuntimeError(code);
}

}  // namespace

Command register_identify(CLI::App& parent) {
  auto o = std::make_shared<IdentifyOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "identify",
      "Fit the simulator's bench to a rig's telemetry log (bicopter rig --csv): inertia, "
      "stiffness, damping, rotor 2's mismatch and dead zone, rotor lag, ESC delays, gyro bias "
      "and the flight's state at the log's first row, with uncertainties and a held-out validation "
      "(docs/identify.md); write the bench file "
      "and a report directory.");
  cmd->add_option("log", o->log, "telemetry CSV of the flight")->required();
  cmd->add_option("--bench", o->bench,
                  "start bench file: the known values (arm, rotor 1's thrust curve, ESC, IMU, "
                  "estimator) and the starting guesses (default: the built-in reference bench)");
  cmd->add_option("--out", o->out, "bench file to write")->required();
  cmd->add_option("--report", o->report,
                  "report directory to write (default: <out stem>_identify beside --out)");
  cmd->add_option("--free", o->free,
                  "also fit this unknown (fixed by default), e.g. "
                  "imu.accel_offset_deg; repeatable");
  cmd->add_option("--fix", o->fix,
                  "keep this unknown at the start bench's value (a start.* one at the log's "
                  "first row); repeatable");
  cmd->add_option("--holdout", o->holdout, "fraction of the log held out for validation")
      ->check(CLI::Range(0.1, 0.6));
  cmd->add_flag(
      "--no-plots", [o](std::int64_t) { o->plots = false; }, "do not run gnuplot");
  cmd->add_flag("--quiet", o->quiet, "no progress or summary");
  cmd->callback([o] { identify_command(*o); });
  return {cmd, ran_during_parsing};
}
