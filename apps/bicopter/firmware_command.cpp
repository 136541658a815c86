// `bicopter firmware PROFILE.toml [--bench BENCH.toml] --out DIR`: a controller profile as the
// firmware's data.
//
// The profile is read as the simulator reads it (a controller profile over the default
// scenario) on its bench: the one given, else the one its `bicopter tune` header records, else
// the reference bench (tuned_bench_file). A TSK whose model has a design file flies the model
// designed for that bench, as in `reproduce` and `compare` (design_for_bench,
// report/bench_model.hpp); the reference feedforward's weights are drawn from the bench's design
// model (sim/tsk_feedforward.hpp). The simulator's own code turns it into what it flies: the
// TSK kinds' model with the profile's controller.tsk tuning applied (sim::tuned_model), the
// two-input TSK's model, the adaptive TSK's, PID's, Mamdani's and the two-input TSK's settings as
// parsed. A bench given that is not the one the profile was tuned on is flown as told, with a
// note: the tuned terms are the other bench's. DIR receives
//   <stem>_model.hpp       the one-input TSK as fw::TskModel (tsk and adaptive_tsk profiles)
//   <stem>_tsk2_model.hpp  the two-input TSK as control::Tsk2Model (tsk2 profiles)
//   <stem>_profile.hpp     fw::FirmwareProfile: those models (else the shipped ones) and the
//                          parameter values that differ from the firmware's defaults, `ctrl`
//                          always
//   firmware_profile.hpp   kDefaultModel and kDefaultProfile for core/default_model.hpp
// Profiles the firmware cannot fly (LQR and state feedback: no way to load their gains; models
// outside the firmware's layout; values outside its parameter ranges) are refused at the key
// that makes them so, and nothing is written.
#include "firmware_command.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bicopter/diagnostic.hpp"
#include "bicopter/interop/codegen.hpp"
#include "bicopter/output/directory_output.hpp"
#include "bicopter/output/interrupt.hpp"
#include "bicopter/output/text.hpp"
#include "bicopter/print_diagnostics.hpp"
#include "bicopter/report/bench_model.hpp"
#include "bicopter/report/exit_code.hpp"
#include "bicopter/report/tuning_record.hpp"
#include "core/controller_kind.hpp"
#include "core/params.hpp"
#include "core/profile.hpp"
#include "design/surface.hpp"
#include "sim/scenario.hpp"
#include "sim/toml_file.hpp"
#include "sim/tsk_feedforward.hpp"
#include "sim/tuned_model.hpp"

namespace {

namespace fs = std::filesystem;
namespace interop = bicopter::interop;
namespace output = bicopter::output;

struct FirmwareOptions {
  std::string profile;
  std::string bench;
  std::string out;
  bool quiet = false;
};

// The firmware's law for a simulator controller kind (its row of the firmware's table, under
// the simulator's name), or why a build for it cannot be written.
struct Law {
  const fw::ControllerName* row = nullptr;
  const char* refused = nullptr;
};

Law law_of(sim::ControllerKind k) {
  if (k == sim::ControllerKind::Lqr || k == sim::ControllerKind::StateFeedback ||
      k == sim::ControllerKind::PdcTsk) {
    return {nullptr,
            "the firmware's state-feedback laws (state feedback, and the TSK of state-feedback "
            "laws) take gains designed on the desktop, and neither its link nor its build can "
            "load them yet; the firmware flies tsk, adaptive_tsk, tsk2, pid and mamdani profiles"};
  }
  const fw::ControllerName* row = fw::find_controller(sim::to_string(k));
  return {row, row != nullptr ? nullptr : "the firmware has no such law"};
}

// What DIR will hold.
struct Files {
  std::string model;       ///< "" when the profile flies no one-input TSK of its own
  std::string tsk2_model;  ///< "" when it flies no two-input TSK of its own
  std::string profile;
  std::string default_profile;
  std::string note;  ///< "" unless the bench given is not the one the profile was tuned on
};

// What the profile flies on its bench, and where that came from.
struct Flown {
  sim::Scenario scenario;
  std::string bench;  ///< the bench file, "" for the reference bench
  std::string model;  ///< the model's provenance: the profile's file, or its design for the bench
};

struct Names {
  std::string stem, model_symbol, model_guard, tsk2_symbol, tsk2_guard, profile_symbol,
      profile_guard, params_symbol;
};

// The symbols and guards carry "Profile" so that they never meet a shipped model's
// (controllers/paper_tsk.toml → kPaperTskProfileModel, not core/models' kPaperTskModel).
Names names_of(const std::string& profile_path) {
  Names n;
  n.stem = fs::path(profile_path).stem().string();
  interop::CodegenOptions c;
  interop::name_firmware_header(n.stem + "_profile_model.hpp", c);
  n.model_symbol = c.symbol;
  n.model_guard = c.guard;
  interop::name_firmware_header(n.stem + "_profile_tsk2_model.hpp", c);
  n.tsk2_symbol = c.symbol;
  n.tsk2_guard = c.guard;
  interop::name_firmware_header(n.stem + "_profile.hpp", c);
  n.profile_symbol = c.symbol;
  n.profile_guard = c.guard;
  n.params_symbol = c.symbol + "Params";
  return n;
}

std::string command_line(const FirmwareOptions& o) {
  return "bicopter firmware " + output::one_line(o.profile) +
         (o.bench.empty() ? std::string() : " --bench " + output::one_line(o.bench)) + " --out " +
         output::one_line(o.out);
}

// The parameter values of the profile that differ from the firmware's defaults (`ctrl`
// always), each checked against the parameter table as a `set` command would be.
std::vector<fw::ParamSetting> param_values(const sim::Scenario& s, const Law& law,
                                           sim::Issues& issues) {
  const sim::ControllerSpec& spec = s.config.controller;
  fw::Params p{};
  p.controller = static_cast<float>(law.row->kind);
  if (spec.kind == sim::ControllerKind::AdaptiveTsk) fw::set_adaptive_settings(p, spec.adaptive);
  if (spec.kind == sim::ControllerKind::Tsk || spec.kind == sim::ControllerKind::AdaptiveTsk) {
    double feedforward[3];
    sim::tsk_feedforward(s.config, feedforward);  // what the simulator's controller flies
    fw::set_tsk_feedforward(p, feedforward);
  }
  fw::set_reference_shaper(p, spec.reference_shaper.max_rate_deg_s,
                           spec.reference_shaper.max_accel_deg_s2);
  if (spec.kind == sim::ControllerKind::Pid) fw::set_pid_params(p, spec.pid);
  if (spec.kind == sim::ControllerKind::Mamdani) fw::set_mamdani_params(p, spec.mamdani);
  if (spec.kind == sim::ControllerKind::Tsk2) {
    fw::set_tsk2_signals(p, spec.tsk2.rate_filter_s, spec.tsk2.integral_limit_deg_s,
                         spec.tsk2.integral_band_deg);
  }
  const fw::Params defaults{};
  fw::Params checked{};
  std::vector<fw::ParamSetting> out;
  std::size_t count = 0;
  const fw::ParamInfo* table = fw::param_table(count);
  for (std::size_t i = 0; i < count; ++i) {
    const fw::ParamInfo& info = table[i];
    const float v = p.*(info.field);
    if (info.field != &fw::Params::controller && v == defaults.*(info.field)) continue;
    if (fw::set_param(checked, info.name, v, false) != fw::Result::Ok) {
      char why[160];
      std::snprintf(why, sizeof why,
                    "gives the firmware's parameter %s %.9g, outside its range [%g, %g]", info.name,
                    static_cast<double>(v), static_cast<double>(info.min),
                    static_cast<double>(info.max));
      issues.push_back({"controller.kind", why});
      continue;
    }
    out.push_back({info.name, v});
  }
  return out;
}

std::string model_header(const FirmwareOptions& o, const Names& n, const Flown& f,
                         sim::Issues& issues) {
  const sim::Scenario& s = f.scenario;
  interop::CodegenOptions c;
  c.form = interop::HeaderForm::Firmware;
  c.type = "float";
  c.symbol = n.model_symbol;
  c.guard = n.model_guard;
  c.source = n.stem + "_model.hpp — generated by\n//   " + command_line(o) +
             "\n// from the profile's model " + f.model +
             ",\n// with its controller.tsk tuning applied";
  auto text = interop::generate_header(sim::tuned_model(s), c);
  if (!text) {
    issues.push_back(
        {"controller.model", "is not in the firmware's layout: " + text.error.message});
    return {};
  }
  return *text.value;
}

std::string tsk2_header(const FirmwareOptions& o, const Names& n, const Flown& f) {
  const sim::Scenario& s = f.scenario;
  const std::string provenance = n.stem + "_tsk2_model.hpp — generated by\n//   " +
                                 command_line(o) + "\n// from the profile's model " + f.model +
                                 ",\n// with its controller.tsk2 tuning applied";
  return design::firmware_header(design::surface_model(sim::tuned_model(s), s.model_file),
                                 n.tsk2_symbol, n.tsk2_guard, provenance, s.model_file);
}

// "the paper_rig bench (benches/paper_rig.toml)", "the reference bench (built in)".
std::string bench_text(const std::string& bench_file) {
  return "the " + output::one_line(bicopter::bench_label(bench_file)) + " bench (" +
         (bench_file.empty() ? std::string("built in") : output::one_line(bench_file)) + ")";
}

std::string profile_header(const FirmwareOptions& o, const Names& n, const Flown& f, bool own_model,
                           bool own_tsk2, const std::vector<fw::ParamSetting>& params) {
  std::ostringstream h;
  h << "// " << n.stem << "_profile.hpp — generated by\n//   " << command_line(o)
    << "\n// The controller profile " << output::one_line(fs::path(o.profile).filename().string())
    << " as firmware data (core/profile.hpp), on " << bench_text(f.bench)
    << (own_model ? ",\n// over the model " + f.model : std::string()) << ". Do not edit.\n#ifndef "
    << n.profile_guard << "\n#define " << n.profile_guard << "\n\n"
    << (own_tsk2 ? "#include \"" + n.stem + "_tsk2_model.hpp\"\n"
                 : std::string("#include \"core/models/tsk2_model.hpp\"\n"))
    << (own_model ? "#include \"" + n.stem + "_model.hpp\"\n"
                  : std::string("#include \"core/models/paper_tsk_model.hpp\"\n"))
    << "#include \"core/profile.hpp\"\n\nnamespace fw {\n\n"
    << "inline constexpr ParamSetting " << n.params_symbol << "[] = {\n";
  for (const fw::ParamSetting& v : params)
    h << "    {\"" << v.name << "\", " << interop::float_literal(static_cast<double>(v.value))
      << "},\n";
  h << "};\n\ninline constexpr FirmwareProfile " << n.profile_symbol << " = {\n    &"
    << (own_model ? n.model_symbol : std::string("kPaperTskModel")) << ",\n    &"
    << (own_tsk2 ? n.tsk2_symbol : std::string("kTsk2Model")) << ",\n    " << n.params_symbol
    << ",\n    " << params.size() << ",\n};\n\n}  // namespace fw\n\n#endif  // " << n.profile_guard
    << "\n";
  return h.str();
}

std::string default_header(const FirmwareOptions& o, const Names& n) {
  std::ostringstream h;
  h << "// firmware_profile.hpp — generated by\n//   " << command_line(o)
    << "\n// The profile a build with BICOPTER_FIRMWARE_PROFILE flies (core/default_model.hpp)."
    << " Do not edit.\n#ifndef FW_FIRMWARE_PROFILE_HPP\n#define FW_FIRMWARE_PROFILE_HPP\n\n"
    << "#include \"" << n.stem << "_profile.hpp\"\n\nnamespace fw {\n\n"
    << "inline constexpr const TskModel& kDefaultModel = *" << n.profile_symbol << ".tsk;\n"
    << "inline constexpr const FirmwareProfile& kDefaultProfile = " << n.profile_symbol
    << ";\n\n}  // namespace fw\n\n#endif  // FW_FIRMWARE_PROFILE_HPP\n";
  return h.str();
}

// The profile on its bench, over the model `reproduce` flies there (throws InputError).
Flown flown(const FirmwareOptions& o, const Names& n) {
  Flown f;
  f.bench = o.bench.empty() ? bicopter::tuned_bench_file(o.profile) : o.bench;
  f.scenario =
      sim::load_scenario_text("name = \"firmware\"\n", o.profile, {}, {o.profile}, f.bench);
  sim::Scenario& s = f.scenario;
  f.model = output::one_line(s.model_file);
  const std::optional<bicopter::BenchModel> m = bicopter::design_for_bench(
      s, o.profile, n.stem, f.bench, bicopter::bench_label(f.bench), "bicopter firmware");
  if (m) {
    s.model = m->model;
    f.model +=
        " as designed for " + bench_text(f.bench) + " from " + output::one_line(m->design_file);
  }
  return f;
}

// The note for a bench given that is not the one the profile was tuned on; "" otherwise.
std::string bench_note(const FirmwareOptions& o) {
  const bicopter::TuningRecord t = bicopter::read_tuning_record(o.profile);
  if (o.bench.empty() || !t.tuned || t.tuned_on(o.bench)) return "";
  return o.profile + " was tuned on " + t.bench + "; its tuned terms are that bench's, flown on " +
         bench_text(o.bench);
}

Files build_files(const FirmwareOptions& o) {
  const Names n = names_of(o.profile);
  const Flown fl = flown(o, n);
  const sim::Scenario& s = fl.scenario;
  const sim::ControllerSpec& spec = s.config.controller;
  const Law law = law_of(spec.kind);
  sim::Issues issues;
  if (law.refused != nullptr) {
    issues.push_back({"controller.kind",
                      std::string("= \"") + sim::to_string(spec.kind) + "\": " + law.refused});
  } else {
    sim::make_controller(s);  // the simulator accepts it (throws InputError at its keys)
  }
  Files f;
  const bool own_model =
      spec.kind == sim::ControllerKind::Tsk || spec.kind == sim::ControllerKind::AdaptiveTsk;
  const bool own_tsk2 = spec.kind == sim::ControllerKind::Tsk2;
  if (issues.empty() && own_model) f.model = model_header(o, n, fl, issues);
  if (issues.empty() && own_tsk2) f.tsk2_model = tsk2_header(o, n, fl);
  const std::vector<fw::ParamSetting> params =
      issues.empty() ? param_values(s, law, issues) : std::vector<fw::ParamSetting>{};
  if (!issues.empty()) {
    bicopter::DiagnosticList d;
    sim::report_issues(d, issues, s.places, o.profile);
    d.throw_if_any();
  }
  f.profile = profile_header(o, n, fl, own_model, own_tsk2, params);
  f.default_profile = default_header(o, n);
  f.note = bench_note(o);
  return f;
}

int run(const FirmwareOptions& o) {
  output::stop_on_signals();
  Files f;
  try {
    f = build_files(o);
  } catch (const bicopter::InputError& e) {
    bicopter::print_diagnostics(e);
    return 2;
  }
  if (!f.note.empty()) std::fprintf(stderr, "note: %s\n", f.note.c_str());
  const Names n = names_of(o.profile);
  const int code = bicopter::exit_code_of([&] {
    output::DirectoryOutput dir(o.out);
    if (!f.model.empty()) output::write_file(dir.file(n.stem + "_model.hpp"), f.model);
    if (!f.tsk2_model.empty())
      output::write_file(dir.file(n.stem + "_tsk2_model.hpp"), f.tsk2_model);
    output::write_file(dir.file(n.stem + "_profile.hpp"), f.profile);
    output::write_file(dir.file("firmware_profile.hpp"), f.default_profile);
    dir.commit();
  });
  if (code == 0 && !o.quiet) {
    std::printf(
        "firmware data for %s written to %s; build with -DBICOPTER_FIRMWARE_PROFILE_DIR=%s\n",
        o.profile.c_str(), o.out.c_str(), o.out.c_str());
  }
  return code;
}

}  // namespace

Command register_firmware(CLI::App& parent) {
  auto o = std::make_shared<FirmwareOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "firmware",
      "Write a controller profile as the rig firmware's data: the TSK model with the profile's "
      "tuning applied (as the simulator flies it) and the parameter values that select the "
      "law and set its settings. A firmware build with BICOPTER_FIRMWARE_PROFILE_DIR=DIR "
      "flies it from power-up. Flies tsk, adaptive_tsk, tsk2, pid and mamdani profiles.");
  cmd->add_option("profile", o->profile, "controller profile, e.g. controllers/tsk_tuned.toml")
      ->required();
  cmd->add_option("--bench", o->bench,
                  "bench to fly on: a TSK's model with a design file is designed for it, as "
                  "`reproduce` does, and its design model gives the reference feedforward's "
                  "weights (default: the bench the profile's `bicopter tune` header records, "
                  "else the reference bench; docs/firmware.md)");
  cmd->add_option("--out", o->out,
                  "directory to write (replaced atomically; never one the program did not write)")
      ->required();
  cmd->add_flag("--quiet", o->quiet, "print nothing on success");
  return {cmd, [o] { return run(*o); }};
}
