#include "bicopter/report/paper_results.hpp"

#include <cstdio>
#include <filesystem>
#include <set>

#include <toml++/toml.h>

#include "sim/diagnostics.hpp"
#include "sim/metric_fields.hpp"
#include "sim/toml_file.hpp"

namespace bicopter {

namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const toml::node& n, const std::string& message) const {
    const toml::source_position& b = n.source().begin;
    throw sim::InputError(
        {{{file_, static_cast<long>(b.line), static_cast<long>(b.column)}, message}});
  }

  const toml::table& table(const toml::node& n, const std::string& what) const {
    if (!n.is_table()) fail(n, what + ": expected a table");
    return *n.as_table();
  }

  std::string text(const toml::node& n, const std::string& what) const {
    if (!n.is_string()) fail(n, what + ": expected a string");
    return n.as_string()->get();
  }

  double number(const toml::node& n, const std::string& what) const {
    if (n.is_integer()) return static_cast<double>(n.as_integer()->get());
    if (!n.is_floating_point()) fail(n, what + ": expected a number");
    return n.as_floating_point()->get();
  }

  PaperValue value(const toml::node& n, const std::string& what) const {
    PaperValue v;
    for (const auto& [k, node] : table(n, what)) {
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
        fail(node, "unknown key '" + what + "." + key + "'");
      }
    }
    if (v.source.empty()) fail(n, what + ": every reported number needs a source");
    if (!v.value && v.text.empty()) fail(n, what + ": needs a value or a text");
    return v;
  }

  PaperExperiment experiment(const toml::node& n, const std::string& what) const {
    PaperExperiment e;
    for (const auto& [k, node] : table(n, what)) {
      const std::string key(k.str());
      if (key == "notes") {
        if (!node.is_array()) fail(node, what + ".notes: expected an array of strings");
        for (const toml::node& s : *node.as_array()) e.notes.push_back(text(s, what + ".notes"));
      } else if (sim::find_metric(key) != nullptr) {
        e.metrics[key] = value(node, what + "." + key);
      } else {
        fail(node, "unknown metric '" + what + "." + key + "'");
      }
    }
    return e;
  }

  LiteratureRow literature(const toml::node& n) const {
    LiteratureRow r;
    std::pair<const char*, std::string*> fields[] = {
        {"ref", &r.ref},   {"method", &r.method}, {"validation", &r.validation},
        {"rmse", &r.rmse}, {"iae", &r.iae},       {"se", &r.se},
        {"os", &r.os},     {"st", &r.st},         {"source", &r.source}};
    const toml::table& t = table(n, "literature");
    for (const auto& [k, node] : t) {
      bool known = false;
      for (auto& [name, out] : fields) {
        if (k.str() == name) {
          *out = text(node, std::string("literature.") + name);
          known = true;
        }
      }
      if (!known) fail(node, "unknown key 'literature." + std::string(k.str()) + "'");
    }
    if (r.ref.empty() || r.source.empty()) fail(n, "literature: ref and source are required");
    return r;
  }

  void targets(const toml::node& n, PaperResults& out) const {
    std::pair<const char*, double*> fields[] = {
        {"tracking_rmse_deg", &out.targets.tracking_rmse_deg},
        {"tracking_overshoot_pct", &out.targets.tracking_overshoot_pct},
        {"tracking_steady_state_error_deg", &out.targets.tracking_steady_state_error_deg},
        {"tracking_max_abs_error_deg", &out.targets.tracking_max_abs_error_deg},
        {"robust_max_deviation_deg", &out.targets.robust_max_deviation_deg},
        {"mc_final_error_deg", &out.targets.mc_final_error_deg},
        {"return_band_deg", &out.targets.return_band_deg},
        {"return_hold_s", &out.targets.return_hold_s}};
    const toml::table& t = table(n, "targets");
    for (auto& [name, dest] : fields) {
      const toml::node* v = t.get(name);
      if (v == nullptr) fail(n, std::string("targets.") + name + " is missing");
      *dest = number(*v, std::string("targets.") + name);
    }
    for (const auto& [k, node] : t) {
      const std::string key(k.str());
      if (key == "source") {
        out.targets_source = text(node, "targets.source");
        continue;
      }
      bool known = false;
      for (auto& f : fields) known = known || key == f.first;
      if (!known) fail(node, "unknown key 'targets." + key + "'");
    }
  }

 private:
  std::string file_;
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
  const Reader r(path);
  PaperResults out;
  bool have_targets = false;
  for (const auto& [k, node] : root) {
    const std::string key(k.str());
    if (key == "paper") {
      const toml::table& t = r.table(node, "paper");
      if (const toml::node* c = t.get("citation")) out.citation = r.text(*c, "paper.citation");
      if (const toml::node* s = t.get("signal")) out.signal = r.text(*s, "paper.signal");
    } else if (key == "experiment") {
      for (const auto& [id, e] : r.table(node, "experiment"))
        out.experiments[std::string(id.str())] =
            r.experiment(e, "experiment." + std::string(id.str()));
    } else if (key == "literature") {
      if (!node.is_array()) r.fail(node, "literature: expected an array of tables");
      for (const toml::node& row : *node.as_array()) out.literature.push_back(r.literature(row));
    } else if (key == "targets") {
      r.targets(node, out);
      have_targets = true;
    } else {
      r.fail(node, "unknown table '" + key + "'");
    }
  }
  if (!have_targets) throw sim::InputError({{{path, 1, 1}, "the [targets] table is missing"}});
  return out;
}

}  // namespace bicopter
