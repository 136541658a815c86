// learn_command.cpp — see learn_command.hpp and docs/learn.md.
#include "learn_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench_option.hpp"
#include "bicopter/diagnostic.hpp"
#include "bicopter/interop/fis.hpp"
#include "bicopter/interop/fll.hpp"
#include "bicopter/output/directory_output.hpp"
#include "bicopter/output/file_output.hpp"
#include "bicopter/output/gnuplot.hpp"
#include "bicopter/output/interrupt.hpp"
#include "bicopter/output/text.hpp"
#include "bicopter/print_diagnostics.hpp"
#include "bicopter/report/exit_code.hpp"
#include "learn/closed_loop.hpp"
#include "learn_data.hpp"
#include "sim/tsk_controller.hpp"

namespace {

struct LearnOptions {
  std::vector<std::string> recordings;
  std::string out, model, report, closed_loop, bench;
  std::string inputs = "e", terms = "7", shape = "triangle";
  double validation = 0.25;
  int epochs = 50, patience = 5, max_evals = 0, threads = 0;
  bool fixed_premises = false, plots = true, quiet = false;
};

[[noreturn]] void fail(const bicopter::InputError& e) {
  bicopter::print_diagnostics(e);
  throw CLI::RuntimeError(2);
}

[[noreturn]] void fail_at(const std::string& where, long line, const std::string& what) {
  fail(bicopter::InputError({{{where, line, line > 0 ? 1 : 0}, what}}));
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

// The consequent inputs (a prefix of e, de, ie: the order the TSK controller feeds them) and
// the partition of the first of them (one term count each); ranges come from the data later.
std::vector<std::string> inputs_of(const LearnOptions& o) {
  const std::vector<std::string> names = split_list(o.inputs);
  const std::vector<std::string> order = {"e", "de", "ie"};
  if (names.empty() || names.size() > order.size() ||
      !std::equal(names.begin(), names.end(), order.begin()))
    fail_at("--inputs", 0,
            "'" + o.inputs +
                "': the inputs are e, e,de or e,de,ie (the order the TSK controller "
                "feeds them)");
  return names;
}

learn::Partition partition_of(const LearnOptions& o, const std::vector<std::string>& names) {
  learn::Partition p;
  p.shape = o.shape == "gaussian" ? learn::Shape::Gaussian : learn::Shape::Triangle;
  const std::vector<std::string> counts = split_list(o.terms);
  if (counts.empty() || counts.size() > std::min<std::size_t>(2, names.size()))
    fail_at("--terms", 0,
            "'" + o.terms +
                "': one term count for each premise input, e (7) or e and de (5,3), "
                "among the --inputs");
  for (std::size_t i = 0; i < counts.size(); ++i) {
    char* end = nullptr;
    const long k = std::strtol(counts[i].c_str(), &end, 10);
    if (counts[i].empty() || *end != '\0' || k < 2 || k > 15)
      fail_at("--terms", 0, "'" + counts[i] + "': a term count is a whole number in [2, 15]");
    p.inputs.push_back({names[i], 0.0, 1.0, static_cast<int>(k)});
  }
  if (p.rules() > sim::kMaxTskRules)
    fail_at("--terms", 0,
            "'" + o.terms + "' makes " + std::to_string(p.rules()) +
                " rules; the TSK controller holds at most " + std::to_string(sim::kMaxTskRules));
  return p;
}

const std::vector<double>& column(const bicopter::CommandRecording& r, std::size_t i) {
  return i == 0 ? r.e_deg : i == 1 ? r.de_deg_s : r.ie_deg_s;
}

struct Split {
  learn::Data train, validation;
  std::vector<int> set;  ///< per sample: 0 training, 1 validation
};

// Blocks of one second; every m-th block of each recording (m = round(1/fraction)) is held out
// for validation, so both sets cover every flight from start to end.
Split split_of(const std::vector<bicopter::CommandRecording>& recordings, std::size_t inputs,
               double fraction) {
  Split s;
  for (learn::Data* d : {&s.train, &s.validation}) {
    d->inputs = inputs;
    d->y.assign(2, {});
  }
  const auto every = static_cast<std::size_t>(fraction > 0.0 ? std::round(1.0 / fraction) : 0);
  for (const bicopter::CommandRecording& r : recordings) {
    const auto block = static_cast<std::size_t>(std::max(1.0, std::round(1.0 / r.period_s)));
    for (std::size_t k = 0; k < r.size(); ++k) {
      const bool held = every > 0 && (k / block) % every == every - 1;
      learn::Data& d = held ? s.validation : s.train;
      for (std::size_t i = 0; i < inputs; ++i) d.x.push_back(column(r, i)[k]);
      for (int j = 0; j < 2; ++j) d.y[static_cast<std::size_t>(j)].push_back(r.duty_pct[j][k]);
      s.set.push_back(held ? 1 : 0);
    }
  }
  return s;
}

// The recordings one after the other (their samples, lines and the file each came from).
bicopter::CommandRecording joined(const std::vector<bicopter::CommandRecording>& recordings,
                                  std::vector<std::size_t>& source) {
  bicopter::CommandRecording all;
  for (std::size_t f = 0; f < recordings.size(); ++f) {
    const bicopter::CommandRecording& r = recordings[f];
    all.kind += (f ? ", " : "") + r.kind;
    all.line.insert(all.line.end(), r.line.begin(), r.line.end());
    all.e_deg.insert(all.e_deg.end(), r.e_deg.begin(), r.e_deg.end());
    all.de_deg_s.insert(all.de_deg_s.end(), r.de_deg_s.begin(), r.de_deg_s.end());
    all.ie_deg_s.insert(all.ie_deg_s.end(), r.ie_deg_s.begin(), r.ie_deg_s.end());
    for (int j = 0; j < 2; ++j)
      all.duty_pct[j].insert(all.duty_pct[j].end(), r.duty_pct[j].begin(), r.duty_pct[j].end());
    source.insert(source.end(), r.size(), f);
  }
  return all;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : " ") + n;
  return s;
}

std::string exact(double v) { return bicopter::interop::format_number(v); }

std::string command_line(const LearnOptions& o) {
  std::string s = "bicopter learn " + list(o.recordings) + " --inputs " + o.inputs + " --terms " +
                  o.terms + " --shape " + o.shape + " --out " + o.out + " --model " + o.model;
  if (o.fixed_premises) s += " --fixed-premises";
  if (!o.closed_loop.empty()) s += " --closed-loop " + o.closed_loop;
  return s;
}

std::string history_csv(const learn::Learned& l) {
  std::string s = "epoch,train_rmse_pct,validation_rmse_pct\n";
  for (const learn::Epoch& e : l.history)
    s += std::to_string(e.epoch) + "," + number(e.train_rmse) + "," + number(e.validation_rmse) +
         "\n";
  return s;
}

// Every sample with its set and both commands, recorded and learned (numbers that read back
// exactly: the cross-checks compare the learned column with other evaluators).
std::string samples_csv(const bicopter::CommandRecording& r, const std::vector<std::size_t>& source,
                        const Split& s, const learn::Learned& l) {
  learn::Data all;
  all.inputs = l.inputs;
  for (std::size_t k = 0; k < r.size(); ++k)
    for (std::size_t i = 0; i < l.inputs; ++i) all.x.push_back(column(r, i)[k]);
  const auto y = learn::predict(l.partition, l.premises, l.consequents, all);
  std::string out =
      "sample,line,validation,e_deg,de_deg_s,duty1_pct,duty2_pct,learned1_pct,"
      "learned2_pct\n";
  for (std::size_t k = 0; k < r.size(); ++k)
    out += std::to_string(k) + "," + std::to_string(r.line[k]) + "," + std::to_string(s.set[k]) +
           "," + exact(r.e_deg[k]) + "," + exact(r.de_deg_s[k]) + "," + exact(r.ie_deg_s[k]) + "," +
           exact(r.duty_pct[0][k]) + "," + exact(r.duty_pct[1][k]) + "," + exact(y[0][k]) + "," +
           exact(y[1][k]) + "," + std::to_string(source[k]) + "\n";
  return out;
}

std::string plot_script(const std::string& recording) {
  const std::string title = bicopter::output::gnuplot_string("learned TSK against " + recording);
  return bicopter::output::gnuplot_csv_figures(
      "The learned TSK against the recording (run: gnuplot plots.gp).",
      R"gp(  set output "commands.".fmt
  set multiplot layout 2,1 title )gp" +
          title + R"gp(
  set xlabel "sample"
  set ylabel "rotor 1 [duty %]"
  plot "samples.csv" using 1:($3 == 1 ? $7 : 1/0) with points pt 7 ps 0.5 lc "blue" title "recorded (validation)", \
       "" using 1:($3 == 0 ? $7 : 1/0) with points pt 7 ps 0.3 lc "black" title "recorded (training)", \
       "" using 1:9 with lines lc "red" title "learned"
  set ylabel "rotor 2 [duty %]"
  plot "samples.csv" using 1:($3 == 1 ? $8 : 1/0) with points pt 7 ps 0.5 lc "blue" title "recorded (validation)", \
       "" using 1:($3 == 0 ? $8 : 1/0) with points pt 7 ps 0.3 lc "black" title "recorded (training)", \
       "" using 1:10 with lines lc "red" title "learned"
  unset multiplot
  set output "history.".fmt
  set title "hybrid learning: RMSE per epoch"
  set xlabel "epoch"
  set ylabel "RMSE [duty %]"
  set logscale y
  plot "history.csv" using 1:2 with linespoints title "training", "" using 1:3 with linespoints title "validation"
  unset output
)gp");
}

std::string model_text(const bicopter::interop::Model& m, const std::string& path) {
  const bool fis = bicopter::interop::format_of(path) == bicopter::interop::Format::Fis;
  const auto text = fis ? bicopter::interop::write_fis(m) : bicopter::interop::write_fll(m);
  if (!text) throw bicopter::InputError({{{path, 0, 0}, text.error.message}});
  return *text.value;
}

void learn_command(const LearnOptions& o) {
  bicopter::output::stop_on_signals();
  const std::vector<std::string> names = inputs_of(o);
  learn::Partition p = partition_of(o, names);
  if (!bicopter::interop::format_of(o.model))
    fail_at("--model", 0, "'" + o.model + "': the model file is .fll or .fis");
  std::vector<bicopter::CommandRecording> recordings;
  bicopter::DiagnosticList problems;
  for (const std::string& f : o.recordings) {
    try {
      recordings.push_back(bicopter::read_command_recording(f));
      if (recordings.back().size() == 0) problems.add({f, 2, 1}, "no sample in the recording");
    } catch (const bicopter::InputError& e) {
      for (const bicopter::Diagnostic& d : e.diagnostics()) problems.add(d.place, d.message);
    }
  }
  try {
    problems.throw_if_any();
  } catch (const bicopter::InputError& e) {
    fail(e);
  }
  std::vector<std::size_t> source;
  const bicopter::CommandRecording r = joined(recordings, source);
  const std::string& last = o.recordings.back();
  std::vector<learn::Variable> inputs;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto [lo, hi] = std::minmax_element(column(r, i).begin(), column(r, i).end());
    if (!(*hi > *lo))
      fail_at(last, r.line.back(),
              "input " + names[i] + " never changes in the recordings: nothing to learn");
    inputs.push_back({names[i], *lo, *hi});
    if (i < p.inputs.size()) p.inputs[i].min = *lo, p.inputs[i].max = *hi;
  }
  const Split split = split_of(recordings, names.size(), o.validation);
  // Twice the consequent unknowns, so the least squares are overdetermined with room to spare.
  const std::size_t needed = 2 * p.regressors(names.size());
  if (split.train.size() < needed)
    fail_at(last, r.line.back(),
            "the recordings have " + std::to_string(split.train.size()) + " training samples; a " +
                o.terms + "-term model needs at least " + std::to_string(needed));
  const std::vector<learn::Variable> outputs = {{"rotor1", 0.0, 100.0}, {"rotor2", 0.0, 100.0}};

  const int code = bicopter::exit_code_of([&] {
    // Every destination is checked before the learning starts.
    bicopter::output::FileOutput profile_file(o.out);
    bicopter::output::FileOutput model_file(o.model);
    std::optional<bicopter::output::DirectoryOutput> report;
    if (!o.report.empty()) report.emplace(o.report);
    learn::Options options;
    options.learn_premises = !o.fixed_premises;
    options.max_epochs = o.epochs;
    options.patience = o.patience;
    learn::Learned l;
    try {
      l = learn::learn(p, learn::uniform_premises(p), split.train, split.validation, options);
    } catch (const fit::FitError& e) {
      throw bicopter::InputError({{{o.recordings.front(), r.line.front(), 1}, e.what()}});
    }
    if (!o.quiet)
      std::printf(
          "learned: %zu rules, epoch %d of %zu (%s); RMSE training %.4g %%, validation "
          "%.4g %%\n",
          p.rules(), l.best_epoch, l.history.size() - 1, l.stop_reason.c_str(), l.train_rmse,
          l.validation_rmse);
    std::vector<std::string> header = {
        bicopter::output::one_line(o.out) +
            " — a TSK controller profile written by `bicopter learn`; re-run the command "
            "rather than editing the model by hand.",
        "command:  " + bicopter::output::one_line(command_line(o)),
        "revision: bicopter " BICOPTER_VERSION " (" BICOPTER_GIT_REVISION ")",
        "learned:  " + std::to_string(split.train.size()) + " training and " +
            std::to_string(split.validation.size()) + " validation samples of " +
            bicopter::output::one_line(list(o.recordings)) + " (" + r.kind + "), " +
            learn::to_string(p.shape) + " terms; RMSE training " + number(l.train_rmse) +
            " %, validation " + number(l.validation_rmse) + " % (epoch " +
            std::to_string(l.best_epoch) + ", " + l.stop_reason + ")"};
    if (!o.closed_loop.empty()) {
      learn::ClosedLoopOptions c{o.closed_loop, o.bench, o.max_evals, o.threads};
      const learn::ClosedLoop cl =
          learn::refine_closed_loop(l, inputs, outputs, c, [&](const fit::Step& s) {
            if (!o.quiet && (s.improved || s.eval % 50 == 0))
              std::fprintf(stderr, "closed loop: eval %4d cost %-12.6g best %-12.6g%s\n", s.eval,
                           s.cost, s.best, s.improved ? " *" : "");
          });
      l = cl.model;
      header.push_back("closed loop: " + bicopter::output::one_line(o.closed_loop) + " cost " +
                       number(cl.initial.cost) + " -> " + number(cl.final.cost) + " in " +
                       std::to_string(cl.evals) + " evaluations");
      if (!o.quiet)
        std::printf("closed loop: cost %.6g -> %.6g in %d evaluations\n", cl.initial.cost,
                    cl.final.cost, cl.evals);
    }
    const bicopter::interop::Model m = learn::to_model(
        l, inputs, outputs, "learned", "learned by bicopter learn from " + list(o.recordings));
    sim::Issues issues;
    if (sim::TskController::create(m, issues) == nullptr)
      throw std::logic_error("the learned model does not fly: " + issues.front().message);
    model_file.write(model_text(m, o.model));
    profile_file.write(learn::profile_text(o.out, o.model, header));
    if (report) {
      bicopter::output::write_file(report->file("history.csv"), history_csv(l));
      bicopter::output::write_file(report->file("samples.csv"), samples_csv(r, source, split, l));
      bicopter::output::write_file(report->file("plots.gp"), plot_script(list(o.recordings)));
      std::string message;
      if (o.plots && !bicopter::output::render_plots(report->path(), "plots.gp", message))
        std::fprintf(stderr, "learn: no figures: %s\n", message.c_str());
    }
    model_file.commit();
    profile_file.commit();
    if (report) report->commit();
    if (!o.quiet)
      std::printf("written to %s and %s%s%s\n", o.out.c_str(), o.model.c_str(),
                  report ? " and " : "", o.report.c_str());
  });
  if (code != 0) throw CLI::RuntimeError(code);
}

}  // namespace

Command register_learn(CLI::App& parent) {
  auto o = std::make_shared<LearnOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "learn",
      "Learn a TSK controller from recorded flights (trace.csv files of bicopter run, or "
      "telemetry logs of bicopter rig): a grid partition on e (or e and de), least squares for "
      "the rules' linear consequents and Levenberg-Marquardt for the membership functions, "
      "with a validation split and early stopping (docs/learn.md); optionally refined in "
      "closed loop on a tuning spec's cost. Writes the model (FLL or FIS) and a controller "
      "profile that flies it.");
  cmd->add_option("recordings", o->recordings,
                  "trace.csv or telemetry CSV files of the flights (learned from together)")
      ->required();
  cmd->add_option("--inputs", o->inputs,
                  "the consequents' inputs: e (default), e,de or e,de,ie (ė and ∫e formed from "
                  "e as the TSK controller forms them)");
  cmd->add_option("--terms", o->terms,
                  "terms per premise input, the first of --inputs: 7 (on e, the default) or 5,3 "
                  "(a grid on e and de)");
  cmd->add_option("--shape", o->shape, "membership functions: triangle (default) or gaussian")
      ->check(CLI::IsMember({"triangle", "gaussian"}));
  cmd->add_option("--out", o->out, "controller profile to write (TOML)")->required();
  cmd->add_option("--model", o->model, "model file to write: .fll or .fis")->required();
  cmd->add_option("--report", o->report,
                  "directory for history.csv, samples.csv and their figures (optional)");
  cmd->add_option("--validation", o->validation,
                  "fraction of the flight held out for validation, in 1 s blocks (default 0.25; "
                  "0: none, no early stopping)")
      ->check(CLI::Range(0.0, 0.5));
  cmd->add_option("--epochs", o->epochs, "most premise iterations (default 50)")
      ->check(CLI::Range(0, 10000));
  cmd->add_option("--patience", o->patience,
                  "epochs without a better validation RMSE before stopping (default 5)")
      ->check(CLI::Range(1, 10000));
  cmd->add_flag("--fixed-premises", o->fixed_premises,
                "keep the uniform partition; learn the consequents only");
  cmd->add_option("--closed-loop", o->closed_loop,
                  "tuning spec whose scenarios, cost, constraints and budget refine the "
                  "consequents in closed loop (its [[parameter]] list is not used)");
  bicopter::add_bench_option(cmd, o->bench);
  cmd->add_option(
         "--max-evals", o->max_evals,
         "closed loop's budget: N local evaluations, no global stage (default: the spec's stages)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--threads", o->threads, "closed loop's workers per evaluation (0: all cores)")
      ->check(CLI::Range(0, 256));
  cmd->add_flag(
      "--no-plots", [o](std::int64_t) { o->plots = false; }, "do not run gnuplot");
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  cmd->callback([o] { learn_command(*o); });
  return {cmd, ran_during_parsing};
}
