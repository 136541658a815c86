#include "bicopter/report/paper_results.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>
#include <type_traits>

#include <toml++/toml.h>

#include "bicopter/diagnostic.hpp"
#include "sim/metric_fields.hpp"
#include "sim/toml_file.hpp"

namespace bicopter {

namespace {

// Reads on the simulator's TOML layer; every error is collected, none stops the reading.
class Reader : public sim::TomlReader {
 public:
  using TomlReader::TomlReader;

  const toml::table* table(const toml::node& n, const std::string& what) {
    if (!n.is_table()) error(n, what + ": expected a table");
    return n.as_table();
  }

  std::string text(const toml::node& n, const std::string& what) {
    if (!n.is_string()) {
      error(n, what + ": expected a string");
      return {};
    }
    return n.as_string()->get();
  }

  std::optional<double> number(const toml::node& n, const std::string& what) {
    if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
    if (!n.is_floating_point()) {
      error(n, what + ": expected a number");
      return std::nullopt;
    }
    return n.as_floating_point()->get();
  }

  PaperValue value(const toml::node& n, const std::string& what) {
    PaperValue v;
    const toml::table* t = table(n, what);
    if (t == nullptr) return v;
    for (const auto& [k, node] : *t) {
      const std::string key(k.str());
      if (key == "value") {
        v.value = number(node, what + ".value");
      } else if (key == "std") {
        v.std = number(node, what + ".std");
      } else if (key == "text") {
        v.text = text(node, what + ".text");
      } else if (key == "source") {
        v.source = text(node, what + ".source");
      } else {
        unknown_key(node, what + "." + key, "",
                    {what + ".value", what + ".std", what + ".text", what + ".source"});
      }
    }
    if (v.source.empty()) error(n, what + ": every reported number needs a source");
    if (!v.value && v.text.empty()) error(n, what + ": needs a value or a text");
    return v;
  }

  PaperExperiment experiment(const toml::node& n, const std::string& what) {
    PaperExperiment e;
    const toml::table* t = table(n, what);
    if (t == nullptr) return e;
    for (const auto& [k, node] : *t) {
      const std::string key(k.str());
      if (key == "notes") {
        if (!node.is_array()) {
          error(node, what + ".notes: expected an array of strings");
          continue;
        }
        for (const toml::node& s : *node.as_array()) e.notes.push_back(text(s, what + ".notes"));
      } else if (sim::find_metric(key) != nullptr) {
        e.metrics[key] = value(node, what + "." + key);
      } else {
        std::vector<std::string> metrics;
        for (const sim::MetricField& f : sim::kMetricFields) metrics.emplace_back(f.name);
        error(node, "unknown metric '" + what + "." + key + "'" + sim::did_you_mean(key, metrics));
      }
    }
    return e;
  }

  LiteratureRow literature(const toml::node& n) {
    LiteratureRow r;
    std::pair<const char*, std::string*> fields[] = {
        {"ref", &r.ref},   {"method", &r.method}, {"validation", &r.validation},
        {"rmse", &r.rmse}, {"iae", &r.iae},       {"se", &r.se},
        {"os", &r.os},     {"st", &r.st},         {"source", &r.source}};
    const toml::table* t = table(n, "literature");
    if (t == nullptr) return r;
    for (const auto& [k, node] : *t) {
      bool known = false;
      for (auto& [name, out] : fields) {
        if (k.str() == name) {
          *out = text(node, std::string("literature.") + name);
          known = true;
        }
      }
      if (!known) unknown_key(node, "literature." + std::string(k.str()), "", keys(fields));
    }
    if (r.ref.empty() || r.source.empty()) error(n, "literature: ref and source are required");
    return r;
  }

  void targets(const toml::node& n, PaperResults& out) {
    std::pair<const char*, double*> fields[] = {
        {"tracking_rmse_deg", &out.targets.tracking_rmse_deg},
        {"tracking_overshoot_pct", &out.targets.tracking_overshoot_pct},
        {"tracking_steady_state_error_deg", &out.targets.tracking_steady_state_error_deg},
        {"tracking_max_abs_error_deg", &out.targets.tracking_max_abs_error_deg},
        {"robust_max_deviation_deg", &out.targets.robust_max_deviation_deg},
        {"mc_final_error_deg", &out.targets.mc_final_error_deg},
        {"return_band_deg", &out.targets.return_band_deg},
        {"return_hold_s", &out.targets.return_hold_s}};
    const toml::table* t = table(n, "targets");
    if (t == nullptr) return;
    for (auto& [name, dest] : fields) {
      const toml::node* v = t->get(name);
      if (v == nullptr) {
        error(n, std::string("targets.") + name + " is missing");
      } else if (const auto x = number(*v, std::string("targets.") + name)) {
        *dest = *x;
      }
    }
    std::vector<std::string> known = keys(fields);
    known.push_back("targets.source");
    for (const auto& [k, node] : *t) {
      const std::string key(k.str());
      if (key == "source") {
        out.targets_source = text(node, "targets.source");
        continue;
      }
      bool found = false;
      for (auto& f : fields) found = found || key == f.first;
      if (!found) unknown_key(node, "targets." + key, "", known);
    }
  }

 private:
  // The key paths of a table's fields ("literature.ref"), for suggestions.
  template <typename T, std::size_t N>
  static std::vector<std::string> keys(const std::pair<const char*, T*> (&fields)[N]) {
    std::vector<std::string> v;
    const std::string table = std::is_same_v<T, double> ? "targets." : "literature.";
    for (const auto& f : fields) v.push_back(table + f.first);
    return v;
  }
};

}  // namespace

std::string PaperValue::display() const {
  if (!text.empty()) return text;
  char buf[64];
  if (std && value) {
    std::snprintf(buf, sizeof buf, "%g ± %g", *value, *std);
  } else {
    std::snprintf(buf, sizeof buf, "%g", value.value_or(0.0));
  }
  return buf;
}

const PaperValue* PaperResults::find(const std::string& experiment,
                                     const std::string& metric) const {
  const auto e = experiments.find(experiment);
  if (e == experiments.end()) return nullptr;
  const auto m = e->second.metrics.find(metric);
  return m == e->second.metrics.end() ? nullptr : &m->second;
}

PaperResults load_paper_results(const std::string& path) {
  const toml::table root = sim::parse_toml_file(path, "the paper-results file");
  Reader r(path);
  PaperResults out;
  bool have_targets = false;
  for (const auto& [k, node] : root) {
    const std::string key(k.str());
    if (key == "paper") {
      if (const toml::table* t = r.table(node, "paper")) {
        if (const toml::node* c = t->get("citation")) out.citation = r.text(*c, "paper.citation");
        if (const toml::node* s = t->get("signal")) out.signal = r.text(*s, "paper.signal");
      }
    } else if (key == "experiment") {
      if (const toml::table* t = r.table(node, "experiment")) {
        for (const auto& [id, e] : *t)
          out.experiments[std::string(id.str())] =
              r.experiment(e, "experiment." + std::string(id.str()));
      }
    } else if (key == "literature") {
      if (!node.is_array()) {
        r.error(node, "literature: expected an array of tables");
        continue;
      }
      for (const toml::node& row : *node.as_array()) out.literature.push_back(r.literature(row));
    } else if (key == "targets") {
      r.targets(node, out);
      have_targets = true;
    } else {
      r.unknown_key(node, key, "", {"paper", "experiment", "literature", "targets"});
    }
  }
  if (!have_targets) r.error({path, 1, 1}, "the [targets] table is missing");
  r.throw_if_any();
  return out;
}

}  // namespace bicopter
