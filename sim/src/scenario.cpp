#include "sim/scenario.hpp"
#include "sim/tuned_model.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "bicopter/diagnostic.hpp"
#include "sim/config_fields.hpp"
#include "sim/fuzzy_model.hpp"
#include "sim/lqr_controller.hpp"
#include "sim/pdc_controller.hpp"
#include "sim/state_feedback_controller.hpp"
#include "sim/toml_file.hpp"
#include "sim/tsk_feedforward.hpp"
#include "sim/units.hpp"

#ifndef BICOPTER_SOURCE_DIR
#define BICOPTER_SOURCE_DIR "."
#endif

namespace sim {

namespace {

constexpr double kDeg = kPi / 180.0;

// ---- arrays of tables: moves and disturbances --------------------------------------------------

Fields move_fields(Move& m) {
  return {real_field("start_s", m.start_s), real_field("target_deg", m.target_rad, kDeg),
          real_field("duration_s", m.duration_s),
          choice_field<MoveShape>("shape", m.shape,
                                  {{"parabolic", MoveShape::Parabolic},
                                   {"cubic", MoveShape::Cubic},
                                   {"step", MoveShape::Step}})};
}
Fields forced_fields(ForcedRotors& f) {
  return {real_field("start_s", f.start_s),
          real_field("period_s", f.period_s),
          real_field("duration_s", f.duration_s),
          integer_field("count", f.count),
          real_field("rotor1_duty_pct", f.rotor1_duty_pct),
          real_field("rotor2_duty_pct", f.rotor2_duty_pct),
          boolean_field("swap_each_time", f.swap_each_time),
          choice_field<ForcedMode>(
              "mode", f.mode,
              {{"override", ForcedMode::Override}, {"additive", ForcedMode::Additive}})};
}
Fields torque_fields(TorqueImpulse& t) {
  return {real_field("start_s", t.start_s), real_field("duration_s", t.duration_s),
          real_field("torque_n_m", t.torque_n_m)};
}
Fields payload_fields(PayloadStep& p) {
  return {real_field("start_s", p.start_s), real_field("mass_kg", p.mass_kg),
          real_field("position_m", p.position_m)};
}
Fields dropout_fields(SensorDropout& s) {
  return {real_field("start_s", s.start_s), real_field("duration_s", s.duration_s),
          choice_field<DropoutMode>("mode", s.mode,
                                    {{"hold", DropoutMode::Hold}, {"zero", DropoutMode::Zero}})};
}

// An array key, how many elements it has, and fields bound to element i (append when i == size).
struct ArrayKey {
  std::string key;
  std::function<std::size_t()> size;
  std::function<Fields(std::size_t)> element;
};

template <typename T>
ArrayKey array_key(std::string key, std::vector<T>& v, Fields (*fields)(T&)) {
  return {std::move(key), [&v] { return v.size(); },
          [&v, fields](std::size_t i) {
            if (i == v.size()) v.emplace_back();
            return fields(v[i]);
          }};
}

std::vector<ArrayKey> array_keys(SimConfig& c) {
  return {array_key("trajectory.move", c.trajectory.moves, &move_fields),
          array_key("disturbance.forced_rotors", c.disturbance.forced_rotors, &forced_fields),
          array_key("disturbance.torque_impulse", c.disturbance.torque_impulses, &torque_fields),
          array_key("disturbance.payload_step", c.disturbance.payload_steps, &payload_fields),
          array_key("disturbance.sensor_dropout", c.disturbance.sensor_dropouts, &dropout_fields)};
}

// ---- the loader ---------------------------------------------------------------------------------

class Loader {
 public:
  Loader(SimConfig& c, std::string file)
      : config_(c), reader_(std::move(file)), fields_(config_fields(c)) {
    for (Field& f : fields_) {
      by_key_[f.key] = &f;
      keys_.push_back(f.key);
    }
  }

  void load_table(const toml::table& t, const std::string& prefix) {
    for (auto&& [k, node] : t) {
      const std::string key =
          prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (auto it = by_key_.find(key); it != by_key_.end()) {
        apply(*it->second, node, key, reader_.place(node));
      } else if (const ArrayKey* a = find_array(key)) {
        load_array(*a, node, key);
      } else if (const auto* sub = node.as_table()) {
        load_table(*sub, key);
      } else if (const std::string hint = retired_key_hint(key); !hint.empty()) {
        reader_.error(node, "unknown key '" + key + "': " + hint);
      } else {
        reader_.unknown_key(node, key, "", keys_);
      }
    }
  }

  /// A controller profile: a TOML file that may set only controller.* keys, applied after the
  /// scenario (so one scenario runs under any controller) and before --set overrides.
  void load_profile(const toml::table& t, const std::string& file) {
    const std::string scenario_file = reader_.file();
    reader_.set_file(file);
    for (auto&& [k, node] : t) {
      if (k.str() == "controller") {
        if (const auto* sub = node.as_table()) {
          load_table(*sub, "controller");
          continue;
        }
      }
      error(reader_.place(node), "a controller profile sets only [controller...] tables, not '" +
                                     std::string(k.str()) + "'");
    }
    reader_.set_file(scenario_file);
  }

  void apply_override(const std::string& text, std::size_t index) {
    const bicopter::SourcePlace where{"--set " + std::to_string(index + 1), 1, 1};
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
      error(where, "expected key=value, got '" + text + "'");
      return;
    }
    const std::string key = trim(text.substr(0, eq));
    const std::string value = trim(text.substr(eq + 1));
    if (const auto nl = text.find_first_of("\r\n"); nl != std::string::npos) {
      // TOML would take a second line as a second key, which --set would then drop.
      error({where.file, 1, static_cast<long>(nl + 1)},
            "a --set value is one line; found a line break after '" + text.substr(0, nl) + "'");
      return;
    }
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
      parsed = toml::table{{"v", value}};  // a bare word is taken as a string
    }
    const toml::node& node = *parsed.get("v");
    const bicopter::SourcePlace at{where.file, 1, static_cast<long>(eq + 2)};
    if (auto it = by_key_.find(key); it != by_key_.end()) {
      apply(*it->second, node, key, at);
      return;
    }
    // An element of an array of tables: "trajectory.move.0.target_deg".
    for (const ArrayKey& a : arrays_) {
      if (key.rfind(a.key + ".", 0) != 0) continue;
      std::istringstream rest(key.substr(a.key.size() + 1));
      std::size_t i = 0;
      char dot = 0;
      std::string field;
      if ((rest >> i) && rest.get(dot) && dot == '.' && std::getline(rest, field) && i < a.size()) {
        Fields fs = a.element(i);
        for (Field& f : fs) {
          if (f.key == field) {
            apply(f, node, key, at);
            return;
          }
        }
      }
      error({where.file, 1, 1}, "unknown key '" + key + "' (" + a.key + " has " +
                                    std::to_string(a.size()) + " element(s), numbered from 0)");
      return;
    }
    const std::string hint = retired_key_hint(key);
    error({where.file, 1, 1},
          "unknown key '" + key + "'" + (hint.empty() ? did_you_mean(key, keys_) : ": " + hint));
  }

  void report_issues(const Issues& issues) {
    Issues remaining;  // of a key whose value was refused, the refusal is already reported
    for (const Issue& i : issues)
      if (rejected_.count(i.key) == 0) remaining.push_back(i);
    sim::report_issues(reader_.diagnostics(), remaining, reader_.places(), reader_.file());
  }

  void error(bicopter::SourcePlace p, std::string message) {
    reader_.error(std::move(p), std::move(message));
  }
  void throw_if_errors() const { reader_.throw_if_any(); }
  const KeyPlaces& origin() const { return reader_.places(); }
  /// Keys set by the layer under this one (the bench file), until a later layer sets them.
  void inherit(const KeyPlaces& places) {
    for (const auto& [key, at] : places) reader_.record(key, at);
  }

 private:
  void apply(const Field& f, const toml::node& n, const std::string& key,
             const bicopter::SourcePlace& at) {
    const std::string why = f.set(n);
    if (!why.empty()) {
      error(at, key + ": " + why);
      rejected_.insert(key);
    }
    reader_.record(key, at);
  }

  const ArrayKey* find_array(const std::string& key) const {
    for (const ArrayKey& a : arrays_) {
      if (a.key == key) return &a;
    }
    return nullptr;
  }

  void load_array(const ArrayKey& a, const toml::node& node, const std::string& key) {
    const auto* arr = node.as_array();
    if (arr == nullptr || !arr->is_array_of_tables()) {
      error(reader_.place(node), key + ": expected an array of tables ([[" + key + "]])");
      return;
    }
    for (const toml::node& element : *arr) {
      const std::size_t i = a.size();
      Fields fs = a.element(i);
      const std::string prefix = key + "." + std::to_string(i) + ".";
      for (auto&& [k, v] : *element.as_table()) {
        if (!reader_.set(fs, std::string(k.str()), v, "[[" + key + "]]", prefix))
          rejected_.insert(prefix + std::string(k.str()));
      }
      reader_.record(prefix.substr(0, prefix.size() - 1), reader_.place(element));
    }
  }

  static std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
  }

  SimConfig& config_;
  TomlReader reader_;
  Fields fields_;
  std::vector<std::string> keys_;
  std::vector<ArrayKey> arrays_ = array_keys(config_);
  std::map<std::string, Field*> by_key_;
  std::set<std::string> rejected_;  // keys whose value had the wrong type
};

bool uses_model(ControllerKind k) {
  return k == ControllerKind::Tsk || k == ControllerKind::AdaptiveTsk || k == ControllerKind::Tsk2;
}

std::string resolve_model_path(const std::string& model, const std::string& scenario_file) {
  namespace fs = std::filesystem;
  const fs::path m(model);
  if (m.is_absolute()) return model;
  const fs::path candidates[] = {fs::path(scenario_file).parent_path() / m, m,
                                 fs::path(BICOPTER_SOURCE_DIR) / m};
  for (const fs::path& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return c.string();
  }
  return (fs::path(scenario_file).parent_path() / m).string();
}

// What a load reads before any override applies: the config after the bench file, and the
// scenario's and profiles' parsed tables.
struct ScenarioInputs {
  SimConfig config;
  BenchInfo bench;
  KeyPlaces bench_places;
  toml::table table;
  std::vector<std::pair<std::string, toml::table>> profiles;  // (file, table)
};

ScenarioInputs read_inputs(const std::function<toml::table()>& parse,
                           const std::vector<std::string>& profiles, const std::string& bench) {
  ScenarioInputs in;
  if (!bench.empty()) in.bench = load_bench(bench, in.config, &in.bench_places);
  in.table = parse();
  for (const std::string& p : profiles)
    in.profiles.emplace_back(p, parse_toml_file(p, "controller profile"));
  return in;
}

// The scenario from what was read, with `overrides` applied; a TSK model at `known.model_file`
// is taken from `known` instead of its file.
Scenario assemble(const std::string& name, const ScenarioInputs& in,
                  const std::vector<std::string>& overrides, const Scenario* known = nullptr) {
  Scenario s;
  s.file = name;
  s.config = in.config;
  s.bench = in.bench;
  Loader loader(s.config, name);
  loader.inherit(in.bench_places);
  loader.load_table(in.table, "");
  for (const auto& [file, table] : in.profiles) loader.load_profile(table, file);
  for (std::size_t i = 0; i < overrides.size(); ++i) loader.apply_override(overrides[i], i);
  // Range checks run even after type errors, so one pass reports every error in the file.
  loader.report_issues(validate(s.config));
  loader.throw_if_errors();
  s.places = loader.origin();
  if (uses_model(s.config.controller.kind)) {
    // A relative model path is relative to the file that named it (scenario or profile).
    const auto set_by = loader.origin().find("controller.model");
    const std::string base =
        set_by != loader.origin().end() && set_by->second.file.rfind("--set", 0) != 0
            ? set_by->second.file
            : s.file;
    s.model_file = resolve_model_path(s.config.controller.model_path, base);
    if (known != nullptr && !known->model_file.empty() && known->model_file == s.model_file) {
      s.model = known->model;
      s.model_places = known->model_places;
    } else {
      s.model = load_fuzzy_model(s.model_file, &s.model_places);
    }
  }
  return s;
}

}  // namespace

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides,
                       const std::vector<std::string>& profiles, const std::string& bench) {
  return assemble(
      path, read_inputs([&] { return parse_toml_file(path, "scenario file"); }, profiles, bench),
      overrides);
}

Scenario load_scenario_text(const std::string& text, const std::string& name,
                            const std::vector<std::string>& overrides,
                            const std::vector<std::string>& profiles, const std::string& bench) {
  return assemble(name, read_inputs([&] { return parse_toml_text(text, name); }, profiles, bench),
                  overrides);
}

struct ScenarioFiles::Read {
  ScenarioInputs inputs;
  Scenario plain;  // loaded without overrides, for its TSK model (empty when that load failed)
};

ScenarioFiles::ScenarioFiles(const std::string& path, const std::vector<std::string>& profiles,
                             const std::string& bench)
    : path_(path) {
  auto read = std::make_shared<Read>();
  read->inputs =
      read_inputs([&] { return parse_toml_file(path, "scenario file"); }, profiles, bench);
  try {
    read->plain = assemble(path_, read->inputs, {});
  } catch (const bicopter::InputError&) {
    // Overrides may make it valid; then load() reads the model itself.
  }
  read_ = std::move(read);
}

Scenario ScenarioFiles::load(const std::vector<std::string>& overrides) const {
  return assemble(path_, read_->inputs, overrides, &read_->plain);
}

std::unique_ptr<Controller> make_controller(const Scenario& s) {
  Issues issues;
  std::unique_ptr<Controller> c;
  const SimConfig& cfg = s.config;
  const ControllerSpec& spec = cfg.controller;
  const double ts = cfg.loop.control_period_s;
  if (spec.kind == ControllerKind::Pid) {
    c = PidController::create(spec.pid, cfg.mapping, issues);
  } else if (spec.kind == ControllerKind::Lqr) {
    // The design uses the scenario's own (nominal) plant: Monte Carlo clones this controller.
    const DesignPlant plant = resolve_design_plant(spec.design, cfg.plant, cfg.rotor, cfg.mapping,
                                                   spec.lqr.law.base_duty_pct);
    c = LqrController::create(spec.lqr, plant, cfg.mapping, ts, issues);
  } else if (spec.kind == ControllerKind::StateFeedback) {
    const DesignPlant plant = resolve_design_plant(spec.design, cfg.plant, cfg.rotor, cfg.mapping,
                                                   spec.state_feedback.law.base_duty_pct);
    c = StateFeedbackController::create(spec.state_feedback, plant, cfg.mapping, ts, issues);
  } else if (spec.kind == ControllerKind::PdcTsk) {
    const DesignPlant plant = resolve_design_plant(spec.design, cfg.plant, cfg.rotor, cfg.mapping,
                                                   spec.pdc_tsk.near.law.base_duty_pct);
    c = PdcController::create(spec.pdc_tsk, plant, cfg.mapping, ts, issues);
  } else if (spec.kind == ControllerKind::Mamdani) {
    c = MamdaniController::create(spec.mamdani, cfg.mapping, issues);
  } else {
    // Every TSK kind flies the model with its tuning (controller.tsk or controller.tsk2) applied.
    const bicopter::interop::Model model = tuned_model(s);
    // The one-input kinds add the reference feedforward drawn from the design model.
    double feedforward[3];
    tsk_feedforward(cfg, feedforward);
    if (spec.kind == ControllerKind::Tsk2) {
      c = Tsk2Controller::create(model, spec.tsk2, issues);
    } else if (spec.kind == ControllerKind::AdaptiveTsk) {
      auto a = AdaptiveTskController::create(model, spec.adaptive, issues);
      if (a != nullptr) a->set_feedforward(feedforward);
      c = std::move(a);
    } else {
      auto t = TskController::create(model, issues);
      if (t != nullptr) t->set_feedforward(feedforward);
      c = std::move(t);
    }
  }
  if (c == nullptr) {
    // A model's issues point into the model file; a tsk2 setting's into the scenario/profile.
    const bool tsk = spec.kind == ControllerKind::Tsk || spec.kind == ControllerKind::AdaptiveTsk ||
                     (spec.kind == ControllerKind::Tsk2 && !issues.empty() &&
                      issues.front().key.rfind("controller.", 0) != 0);
    bicopter::DiagnosticList d;
    report_issues(d, issues, tsk ? s.model_places : s.places, tsk ? s.model_file : s.file);
    d.throw_if_any();
  }
  return with_reference_shaper(std::move(c), spec.reference_shaper);
}

bicopter::interop::Model tuned_model(const Scenario& s) {
  Issues tuning;
  const ControllerSpec& spec = s.config.controller;
  bicopter::interop::Model model = spec.kind == ControllerKind::Tsk2
                                       ? apply_tuning(s.model, spec.tsk2_tuning, tuning)
                                       : apply_tuning(s.model, spec.tsk, tuning);
  if (!tuning.empty()) {
    bicopter::DiagnosticList d;
    report_issues(d, tuning, s.places, s.file);
    d.throw_if_any();
  }
  return model;
}

nlohmann::json resolved_config(const SimConfig& config) {
  SimConfig c = config;  // fields bind to a mutable config; read from a copy
  nlohmann::json j;
  for (const Field& f : config_fields(c)) {
    std::string pointer = "/" + f.key;  // "plant.arm_m" → "/plant/arm_m"
    for (char& ch : pointer) ch = ch == '.' ? '/' : ch;
    j[nlohmann::json::json_pointer(pointer)] = f.get();
  }
  for (const ArrayKey& a : array_keys(c)) {
    nlohmann::json arr = nlohmann::json::array();
    for (std::size_t i = 0; i < a.size(); ++i) {
      nlohmann::json e;
      for (const Field& f : a.element(i)) e[f.key] = f.get();
      arr.push_back(e);
    }
    const auto dot = a.key.find('.');
    j[a.key.substr(0, dot)][a.key.substr(dot + 1)] = arr;
  }
  return j;
}

}  // namespace sim
