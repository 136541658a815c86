// spec.cpp — reads and checks a tuning spec (see tune/spec.hpp and docs/tuning.md).
#include "tune/spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <utility>

#include <toml++/toml.h>

#include "design/profile_model.hpp"
#include "sim/config_fields.hpp"
#include "sim/fuzzy_model.hpp"
#include "sim/metric_fields.hpp"
#include "sim/scenario.hpp"
#include "sim/toml_file.hpp"
#include "tune/evaluate.hpp"

namespace tune {

namespace fs = std::filesystem;

const std::vector<std::string>& local_algorithms() {
  static const std::vector<std::string> names = {"LN_BOBYQA",       "LN_SBPLX",  "LN_NELDERMEAD",
                                                 "LN_NEWUOA_BOUND", "LN_PRAXIS", "LN_COBYLA"};
  return names;
}

const std::vector<std::string>& global_algorithms() {
  static const std::vector<std::string> names = {"GN_DIRECT_L", "GN_DIRECT", "GN_DIRECT_L_RAND",
                                                 "GN_CRS2_LM",  "GN_ISRES",  "GN_ESCH"};
  return names;
}

const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const sim::MetricField& f : sim::kMetricFields) v.emplace_back(f.name);
    for (const char* name : kTraceMetricNames) {
      if (std::find(v.begin(), v.end(), name) == v.end()) v.emplace_back(name);
    }
    return v;
  }();
  return names;
}

namespace {

using bicopter::SourcePlace;

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// Typed reads from the spec's tables by key, on the simulator's TOML layer.
class Reader : public sim::TomlReader {
 public:
  using TomlReader::TomlReader;

  // Reports each key of `t` that is not in `known`.
  void keys(const toml::table& t, const std::string& where, const std::vector<std::string>& known) {
    for (auto&& [k, node] : t) {
      if (std::find(known.begin(), known.end(), std::string(k.str())) == known.end())
        unknown_key(node, std::string(k.str()), where, known);
    }
  }

  bool real(const toml::table& t, const char* key, double& out, const std::string& where) {
    if (!get(t, sim::real_field(key, out), where + ".")) return false;
    if (std::isfinite(out)) return true;
    error(*t.get(key), where + "." + key + ": must be finite");
    return false;
  }
  bool integer(const toml::table& t, const char* key, long long& out, const std::string& where) {
    const toml::node* n = t.get(key);
    if (n == nullptr) return false;
    if (const auto* i = n->as_integer()) {
      out = i->get();
      return true;
    }
    error(*n, where + "." + key + ": expected an integer");
    return false;
  }
  bool string(const toml::table& t, const char* key, std::string& out, const std::string& where) {
    return get(t, sim::string_field(key, out), where + ".");
  }
  bool boolean(const toml::table& t, const char* key, bool& out, const std::string& where) {
    return get(t, sim::boolean_field(key, out), where + ".");
  }
  SourcePlace place_of(const toml::table& t, const char* key) const {
    const toml::node* n = t.get(key);
    return n != nullptr ? place(*n) : place(t);
  }

  // Each element of an array of tables `key`, with its place.
  void each(const toml::table& root, const char* key,
            const std::function<void(const toml::table&, const std::string&)>& fn) {
    const toml::node* n = root.get(key);
    if (n == nullptr) return;
    const auto* arr = n->as_array();
    if (arr == nullptr || !arr->is_array_of_tables()) {
      error(place(*n), std::string(key) + ": expected an array of tables ([[" + key + "]])");
      return;
    }
    std::size_t i = 0;
    for (const toml::node& e : *arr)
      fn(*e.as_table(), std::string(key) + "." + std::to_string(i++));
  }
};

std::string relative_to(const std::string& spec_file, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute()) return path;
  return (fs::path(spec_file).parent_path() / p).lexically_normal().string();
}

bool in(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// The kinds of the scenario keys ("real", "integer", ...), from the simulator's own list.
std::map<std::string, std::string> key_kinds() {
  sim::SimConfig c;
  std::map<std::string, std::string> kinds;
  for (const sim::Field& f : sim::config_fields(c)) kinds[f.key] = f.kind;
  return kinds;
}

double number_at(const nlohmann::json& config, const std::string& key) {
  std::string pointer = "/" + key;
  std::replace(pointer.begin(), pointer.end(), '.', '/');
  const nlohmann::json& v = config.at(nlohmann::json::json_pointer(pointer));
  return v.is_number() ? v.get<double>() : std::nan("");
}

void read_tune_table(Reader& r, const toml::table& root, Spec& s,
                     const std::string& start_override) {
  const toml::node* n = root.get("tune");
  const toml::table* t = n != nullptr ? n->as_table() : nullptr;
  if (t == nullptr) {
    r.error({r.file(), 1, 1}, "missing [tune] table (start, algorithm, max_evals, seed, ...)");
    return;
  }
  r.keys(*t, "[tune]",
         {"start", "output", "algorithm", "max_evals", "global_algorithm", "global_evals",
          "initial_step", "xtol_rel", "seed", "signal", "design_for_bench"});
  if (r.boolean(*t, "design_for_bench", s.design_for_bench, "tune"))
    s.design_for_bench_place = r.place_of(*t, "design_for_bench");
  if (r.string(*t, "start", s.start_profile_as_written, "tune")) {
    s.start_profile = relative_to(s.file, s.start_profile_as_written);
    if (start_override.empty() && !fs::is_regular_file(s.start_profile))
      r.error(r.place_of(*t, "start"), "cannot open start profile '" + s.start_profile + "'");
  } else if (start_override.empty()) {
    r.error(r.place(*t), "[tune] needs start = \"<controller profile>\"");
  }
  if (!start_override.empty()) {
    s.start_profile = start_override;
    s.start_profile_as_written = start_override;
    if (!fs::is_regular_file(start_override))
      r.error({start_override, 1, 1}, "cannot open start profile");
  }
  if (r.string(*t, "output", s.output, "tune")) s.output = relative_to(s.file, s.output);
  if (r.string(*t, "algorithm", s.algorithm, "tune") && !in(local_algorithms(), s.algorithm))
    r.error(r.place_of(*t, "algorithm"), "unknown algorithm '" + s.algorithm +
                                             "' (local algorithms: " + join(local_algorithms()) +
                                             ")");
  if (r.string(*t, "global_algorithm", s.global_algorithm, "tune") &&
      !in(global_algorithms(), s.global_algorithm))
    r.error(r.place_of(*t, "global_algorithm"),
            "unknown global algorithm '" + s.global_algorithm +
                "' (global algorithms: " + join(global_algorithms()) + ")");
  long long v = 0;
  if (r.integer(*t, "max_evals", v, "tune")) {
    if (v < 0 || v > 1000000)
      r.error(r.place_of(*t, "max_evals"), "max_evals must be in [0, 1000000]");
    s.max_evals = static_cast<int>(std::clamp(v, 0LL, 1000000LL));
  }
  if (r.integer(*t, "global_evals", v, "tune")) {
    if (v < 0 || v > 1000000)
      r.error(r.place_of(*t, "global_evals"), "global_evals must be in [0, 1000000]");
    s.global_evals = static_cast<int>(std::clamp(v, 0LL, 1000000LL));
  }
  if (!s.global_algorithm.empty() && s.global_evals == 0)
    r.error(r.place_of(*t, "global_algorithm"), "a global stage needs global_evals > 0");
  if (r.integer(*t, "seed", v, "tune")) {
    if (v < 0) r.error(r.place_of(*t, "seed"), "seed must be >= 0");
    s.seed = static_cast<std::uint64_t>(std::max(v, 0LL));
  }
  if (r.real(*t, "initial_step", s.initial_step, "tune") &&
      !(s.initial_step > 0.0 && s.initial_step <= 1.0))
    r.error(r.place_of(*t, "initial_step"),
            "initial_step must be in (0, 1] (a fraction of each parameter's range)");
  if (r.real(*t, "xtol_rel", s.xtol_rel, "tune") && !(s.xtol_rel > 0.0 && s.xtol_rel < 1.0))
    r.error(r.place_of(*t, "xtol_rel"), "xtol_rel must be in (0, 1)");
  std::string signal;
  if (r.string(*t, "signal", signal, "tune")) {
    if (signal == "true") {
      s.signal = Signal::Truth;
    } else if (signal == "estimate") {
      s.signal = Signal::Estimate;
    } else {
      r.error(r.place_of(*t, "signal"),
              "unknown signal '" + signal + "', expected \"true\" or \"estimate\"");
    }
  }
}

void read_parameters(Reader& r, const toml::table& root, Spec& s) {
  const std::map<std::string, std::string> kinds = key_kinds();
  r.each(root, "parameter", [&](const toml::table& t, const std::string& where) {
    r.keys(t, "[[parameter]]", {"key", "lower", "upper", "log"});
    Parameter p;
    p.place = r.place(t);
    bool ok = true;
    if (r.string(t, "key", p.key, where)) {
      const auto k = kinds.find(p.key);
      if (k == kinds.end()) {
        r.error(r.place_of(t, "key"), "unknown scenario key '" + p.key + "' (see `bicopter keys`)");
        ok = false;
      } else if (p.key.rfind("controller.", 0) != 0) {
        r.error(r.place_of(t, "key"), "'" + p.key +
                                          "' is not a controller key: the tuner writes a "
                                          "controller profile, so it tunes controller.* keys only");
        ok = false;
      } else if (k->second != "real") {
        r.error(r.place_of(t, "key"),
                "'" + p.key + "' is " + k->second + ", not a real number: it cannot be tuned");
        ok = false;
      }
      for (const Parameter& q : s.parameters) {
        if (q.key == p.key) {
          r.error(r.place_of(t, "key"), "'" + p.key + "' is tuned twice");
          ok = false;
        }
      }
    } else {
      r.error(p.place, "[[parameter]] needs key = \"<scenario key>\"");
      ok = false;
    }
    const bool has_lower = r.real(t, "lower", p.lower, where);
    const bool has_upper = r.real(t, "upper", p.upper, where);
    if (!has_lower || !has_upper) {
      r.error(p.place, "[[parameter]] needs lower and upper bounds");
      ok = false;
    } else if (!(p.lower < p.upper)) {
      r.error(r.place_of(t, "upper"), "upper (" + std::to_string(p.upper) +
                                          ") must be greater than lower (" +
                                          std::to_string(p.lower) + ")");
      ok = false;
    }
    if (r.boolean(t, "log", p.log, where) && p.log && !(p.lower > 0.0)) {
      r.error(r.place_of(t, "log"), "a log-scale parameter needs lower > 0");
      ok = false;
    }
    if (ok) s.parameters.push_back(p);
  });
  if (s.parameters.empty() && r.ok()) r.error({r.file(), 1, 1}, "no [[parameter]] to tune");
}

void read_scenarios(Reader& r, const toml::table& root, Spec& s) {
  r.each(root, "scenario", [&](const toml::table& t, const std::string& where) {
    r.keys(t, "[[scenario]]", {"path", "weight"});
    ScenarioRef sc;
    sc.place = r.place(t);
    std::string path;
    if (!r.string(t, "path", path, where)) {
      r.error(sc.place, "[[scenario]] needs path = \"<scenario file>\"");
      return;
    }
    sc.path = relative_to(s.file, path);
    if (!fs::is_regular_file(sc.path)) {
      r.error(r.place_of(t, "path"), "cannot open scenario file '" + sc.path + "'");
      return;
    }
    if (r.real(t, "weight", sc.weight, where) && sc.weight < 0.0)
      r.error(r.place_of(t, "weight"), "weight must be >= 0 (0: constraints only)");
    s.scenarios.push_back(sc);
  });
  if (s.scenarios.empty())
    r.error({r.file(), 1, 1}, "no [[scenario]] to evaluate");
  else if (std::none_of(s.scenarios.begin(), s.scenarios.end(),
                        [](const ScenarioRef& x) { return x.weight > 0.0; }))
    r.error(s.scenarios.front().place, "every scenario has weight 0: the cost would be empty");
}

void read_metric(Reader& r, const toml::table& t, const std::string& where, std::string& metric,
                 const SourcePlace& at) {
  if (!r.string(t, "metric", metric, where)) {
    r.error(at, where + " needs metric = \"<metric>\"");
  } else if (!in(metric_names(), metric)) {
    r.error(r.place_of(t, "metric"),
            "unknown metric '" + metric + "' (metrics: " + join(metric_names()) + ")");
  }
}

void read_cost(Reader& r, const toml::table& root, Spec& s) {
  r.each(root, "cost", [&](const toml::table& t, const std::string& where) {
    r.keys(t, "[[cost]]", {"metric", "weight", "above", "if_nan"});
    CostTerm c;
    c.place = r.place(t);
    read_metric(r, t, "[[cost]]", c.metric, c.place);
    r.real(t, "weight", c.weight, where);
    r.real(t, "above", c.above, where);
    r.real(t, "if_nan", c.if_nan, where);
    s.cost.push_back(c);
  });
  if (s.cost.empty()) r.error({r.file(), 1, 1}, "no [[cost]] term");
}

void read_constraints(Reader& r, const toml::table& root, Spec& s) {
  r.each(root, "constraint", [&](const toml::table& t, const std::string& where) {
    r.keys(t, "[[constraint]]", {"metric", "scenarios", "max", "min", "penalty", "if_nan"});
    Constraint c;
    c.place = r.place(t);
    read_metric(r, t, "[[constraint]]", c.metric, c.place);
    const bool has_max = r.real(t, "max", c.max, where);
    const bool has_min = r.real(t, "min", c.min, where);
    if (has_max == has_min) r.error(c.place, "[[constraint]] needs exactly one of max or min");
    if (r.real(t, "penalty", c.penalty, where) && !(c.penalty > 0.0))
      r.error(r.place_of(t, "penalty"), "penalty must be > 0");
    r.real(t, "if_nan", c.if_nan, where);
    if (const toml::node* n = t.get("scenarios")) {
      const auto* arr = n->as_array();
      if (arr == nullptr) {
        r.error(r.place(*n), where + ".scenarios: expected an array of scenario names");
      } else {
        for (const toml::node& e : *arr) {
          const auto* name = e.as_string();
          if (name == nullptr) {
            r.error(r.place(e), "expected a scenario name (string)");
            continue;
          }
          const bool known =
              std::any_of(s.scenarios.begin(), s.scenarios.end(),
                          [&](const ScenarioRef& x) { return x.name == name->get(); });
          if (!known) r.error(r.place(e), "no [[scenario]] is named '" + name->get() + "'");
          c.scenarios.push_back(name->get());
        }
      }
    }
    s.constraints.push_back(c);
  });
}

// The start profile's model drawn for the spec's bench from its design file, as `reproduce`
// flies it (design/profile_model.hpp).
void design_start_model(Reader& r, Spec& s, const sim::Scenario& first) {
  std::optional<design::BenchDesign> d;
  try {
    d = design::design_for_bench(first, s.bench);
  } catch (const bicopter::InputError& e) {
    for (const bicopter::Diagnostic& diag : e.diagnostics()) r.error(diag.place, diag.message);
    return;
  }
  if (!d) {
    r.error(s.design_for_bench_place,
            "design_for_bench needs a start profile whose one-input TSK model <name>.toml has "
            "its design file <name>.design.toml beside it");
    return;
  }
  s.design_file = d->design_file;
  s.designed_model_file = first.model_file;
  s.designed_model = sim::to_fuzzy_model(d->result.model);
}

// Loads every scenario under the start profile (names, start values), then each bound alone,
// so a bound the simulator rejects is reported at the bound.
void check_against_scenarios(Reader& r, Spec& s) {
  std::set<std::string> names;
  for (ScenarioRef& sc : s.scenarios) {
    const sim::Scenario loaded = sim::load_scenario(sc.path, {}, {s.start_profile}, s.bench);
    sc.name = loaded.config.name;
    if (!names.insert(sc.name).second)
      r.error(sc.place, "two scenarios are named '" + sc.name + "' (constraints refer to names)");
  }
  const sim::Scenario first =
      sim::load_scenario(s.scenarios.front().path, {}, {s.start_profile}, s.bench);
  if (s.design_for_bench) design_start_model(r, s, first);
  const nlohmann::json config = sim::resolved_config(first.config);
  for (Parameter& p : s.parameters) {
    p.start = number_at(config, p.key);
    if (!(p.start >= p.lower && p.start <= p.upper)) {
      r.error(p.place, p.key + ": the start profile's value " + std::to_string(p.start) +
                           " is outside [" + std::to_string(p.lower) + ", " +
                           std::to_string(p.upper) + "]");
    }
    for (double bound : {p.lower, p.upper}) {
      try {
        (void)sim::load_scenario(s.scenarios.front().path, {override_for(p.key, bound)},
                                 {s.start_profile}, s.bench);
      } catch (const bicopter::InputError& e) {
        r.error(p.place, p.key + ": the simulator rejects the bound " + std::to_string(bound) +
                             ": " + e.diagnostics().front().message);
      }
    }
  }
}

}  // namespace

Spec load_spec(const std::string& path, const std::string& start_override,
               const std::string& bench) {
  Spec s;
  s.file = path;
  s.bench = bench;
  const toml::table root = sim::parse_toml_file(path, "tuning spec");
  Reader r(path);
  r.keys(root, "the spec", {"tune", "parameter", "scenario", "cost", "constraint"});
  read_tune_table(r, root, s, start_override);
  read_parameters(r, root, s);
  read_scenarios(r, root, s);
  read_cost(r, root, s);
  r.throw_if_any();
  // Scenario names are needed to check the constraints' references.
  Reader late(path);
  check_against_scenarios(late, s);
  read_constraints(late, root, s);
  late.throw_if_any();
  return s;
}

CostDefinition cost_definition(const Spec& spec) {
  auto number = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  CostDefinition d;
  d.signal = spec.signal == Signal::Truth ? "true" : "estimate";
  for (const ScenarioRef& s : spec.scenarios)
    d.scenarios += fs::path(s.path).lexically_normal().string() + " " + number(s.weight) + "\n";
  for (const CostTerm& c : spec.cost)
    d.terms +=
        c.metric + " " + number(c.weight) + " " + number(c.above) + " " + number(c.if_nan) + "\n";
  for (const Constraint& c : spec.constraints)
    d.constraints += c.metric + " [" + join(c.scenarios) + "] " + number(c.max) + " " +
                     number(c.min) + " " + number(c.penalty) + " " + number(c.if_nan) + "\n";
  return d;
}

bool applies(const Constraint& c, const std::string& scenario) {
  return c.scenarios.empty() ||
         std::find(c.scenarios.begin(), c.scenarios.end(), scenario) != c.scenarios.end();
}

void drop_constraint(Spec& spec, const std::string& metric, const std::string& scenario,
                     const bicopter::SourcePlace& place) {
  const bool known = std::any_of(spec.scenarios.begin(), spec.scenarios.end(),
                                 [&](const ScenarioRef& sc) { return sc.name == scenario; });
  bool dropped = false;
  for (auto c = spec.constraints.begin(); c != spec.constraints.end();) {
    if (c->metric != metric || !known || !applies(*c, scenario)) {
      ++c;
      continue;
    }
    if (c->scenarios.empty()) {
      for (const ScenarioRef& sc : spec.scenarios) c->scenarios.push_back(sc.name);
    }
    c->scenarios.erase(std::find(c->scenarios.begin(), c->scenarios.end(), scenario));
    dropped = true;
    c = c->scenarios.empty() ? spec.constraints.erase(c) : c + 1;
  }
  if (!dropped)
    throw bicopter::InputError(
        {{place, "no constraint on " + metric + " in a scenario named '" + scenario + "'"}});
}

}  // namespace tune
