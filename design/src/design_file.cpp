// Design files (TOML), documented in docs/design.md:
//   [design]   name, description, input_range_deg = [min, max], fit = "least_squares"|"local",
//              grid_step_deg, and the model header keys passed through: rate_filter_s,
//              integral_limit_deg_s, integral_band_deg, fallback_duty_pct = [rotor1, rotor2]
//   [[term]]   name, shape (left_shoulder | triangle | trapezoid | right_shoulder), points_deg
//   [rotor1]   curve = [[error_deg, duty_pct], ...] (strictly increasing error),
//              rate_pct_per_deg_s, integral_pct_per_deg_s (optional, common to every rule)
//   [rotor2]   the same
// A two-input design (design/surface.hpp) adds a partition of ė and a duty curve along it:
//   [rate]        input_range_deg_s = [min, max], grid_step_deg_s
//   [[rate_term]] name, shape, points_deg_s
//   [rotorN]      rate_curve = [[rate_deg_s, duty_pct], ...] instead of rate_pct_per_deg_s
#include <cmath>
#include <functional>

#include "bicopter/diagnostic.hpp"
#include "design/design.hpp"
#include "sim/fields.hpp"
#include "sim/scenario.hpp"
#include "sim/toml_file.hpp"

namespace design {

namespace {

class DesignReader {
 public:
  explicit DesignReader(std::string file) : r_(std::move(file)) { d_.file = r_.file(); }

  Design read(const toml::table& root) {
    bool seen[2] = {false, false};
    for (auto&& [k, v] : root) {
      const std::string key(k.str());
      if (key == "design" && v.is_table()) {
        read_header(*v.as_table());
      } else if (key == "term" && v.is_array_of_tables()) {
        r_.record("rule", r_.place(v));
        for (const toml::node& t : *v.as_array())
          read_term(*t.as_table(), d_.header.rules, "points_deg");
      } else if (key == "rate_term" && v.is_array_of_tables()) {
        for (const toml::node& t : *v.as_array())
          read_term(*t.as_table(), d_.rate_terms, "points_deg_s");
      } else if (key == "rate" && v.is_table()) {
        read_rate(*v.as_table());
      } else if ((key == "rotor1" || key == "rotor2") && v.is_table()) {
        const int j = key == "rotor1" ? 0 : 1;
        seen[j] = true;
        read_rotor(*v.as_table(), key, d_.rotor[j]);
      } else {
        fail(v, "unknown key '" + key +
                    "' (expected [design], [[term]], [rotor1], [rotor2], [rate], [[rate_term]])");
      }
    }
    if (d_.rate_terms.size() == 1)
      fail(root, "a two-input design needs at least two [[rate_term]]");
    for (int j = 0; j < 2 && seen[j]; ++j) {
      const bool curve = !d_.rotor[j].rate_curve.points().empty();
      if (curve != d_.two_input()) {
        fail(root, std::string("[rotor") + char('1' + j) + "]: rate_curve goes with [[rate_term]]" +
                       (curve ? "; add the rate partition" : "; give it a rate_curve"));
      }
      if (curve && d_.rotor[j].rate_pct_per_deg_s != 0.0) {
        fail(root, std::string("[rotor") + char('1' + j) +
                       "]: rate_pct_per_deg_s and rate_curve exclude each other");
      }
    }
    if (d_.header.rules.size() < 2) fail(root, "a design needs at least two [[term]]");
    for (int j = 0; j < 2; ++j) {
      if (!seen[j]) fail(root, std::string("missing [rotor") + char('1' + j) + "] with its curve");
    }
    r_.throw_if_any();
    d_.places = r_.places();
    return d_;
  }

 private:
  void read_header(const toml::table& t) {
    sim::TskModel& m = d_.header;
    std::string fit = "least_squares";
    const toml::node* fit_node = nullptr;
    const sim::Fields f = {sim::string_field("name", m.name),
                           sim::string_field("description", m.description),
                           sim::string_field("fit", fit),
                           sim::real_field("grid_step_deg", d_.grid_step_deg),
                           sim::real_field("rate_filter_s", m.rate_filter_s),
                           sim::real_field("integral_limit_deg_s", m.integral_limit_deg_s),
                           sim::real_field("integral_band_deg", m.integral_band_deg),
                           {"input_range_deg", "", nullptr, nullptr},
                           {"fallback_duty_pct", "", nullptr, nullptr}};
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (key == "input_range_deg") {
        if (read_pair(v, key, m.input_min_deg, m.input_max_deg) &&
            !(m.input_min_deg < m.input_max_deg))
          fail(v, "input_range_deg: expected [min, max] with min < max");
      } else if (key == "fallback_duty_pct") {
        read_pair(v, key, m.fallback_duty_pct[0], m.fallback_duty_pct[1]);
      } else {
        if (key == "fit") fit_node = &v;
        set(f, key, v, "[design]");
      }
      r_.record("model." + key, r_.place(v));  // the key of the model it designs
    }
    if (fit == "local") {
      d_.fit = FitMethod::Local;
    } else if (fit != "least_squares") {
      fail(*fit_node,
           "fit: unknown value \"" + fit + "\", expected \"least_squares\" or \"local\"");
    }
    if (!(d_.grid_step_deg >= 1e-4 && d_.grid_step_deg <= 1.0)) {
      fail(t, "grid_step_deg must be in [0.0001, 1]");
    }
  }

  void read_rate(const toml::table& t) {
    const sim::Fields f = {sim::real_field("grid_step_deg_s", d_.grid_step_deg_s),
                           {"input_range_deg_s", "", nullptr, nullptr}};
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (key == "input_range_deg_s") {
        if (read_pair(v, key, d_.rate_min_deg_s, d_.rate_max_deg_s) &&
            !(d_.rate_min_deg_s < d_.rate_max_deg_s))
          fail(v, "input_range_deg_s: expected [min, max] with min < max");
      } else {
        set(f, key, v, "[rate]");
      }
    }
    if (!(d_.grid_step_deg_s >= 1e-3 && d_.grid_step_deg_s <= 100.0)) {
      fail(t, "grid_step_deg_s must be in [0.001, 100]");
    }
  }

  void read_term(const toml::table& t, std::vector<sim::TskRule>& into, const char* points_key) {
    sim::TskRule r;
    std::string shape;
    std::vector<double> points;
    const toml::node* where = &t;
    const sim::Fields f = {sim::string_field("name", r.name),
                           sim::string_field("shape", shape),
                           {points_key, "", nullptr, nullptr}};
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (key == points_key) {
        where = &v;
        if (&into == &d_.header.rules)
          r_.record("rule." + std::to_string(into.size()) + ".points_deg", r_.place(v));
        points = numbers(v, key);
      } else {
        set(f, key, v, "[[term]]");
      }
    }
    std::string why;
    if (!sim::make_model_term(shape, points, r.term, why)) {
      fail(*where, "term '" + r.name + "': " + why);
    }
    into.push_back(r);
  }

  void read_rotor(const toml::table& t, const std::string& name, RotorDesign& rd) {
    const sim::Fields f = {sim::real_field("rate_pct_per_deg_s", rd.rate_pct_per_deg_s),
                           sim::real_field("integral_pct_per_deg_s", rd.integral_pct_per_deg_s),
                           {"curve", "", nullptr, nullptr},
                           {"rate_curve", "", nullptr, nullptr}};
    bool has_curve = false;
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (key == "rate_curve") {
        rd.rate_curve = read_curve(v, key);
        continue;
      }
      if (key != "curve") {
        r_.set(f, key, v, "[" + name + "]", name + ".");  // places: "rotor1.rate_pct_per_deg_s"
        continue;
      }
      has_curve = true;
      rd.curve = read_curve(v, key);
    }
    if (!has_curve) fail(t, "[" + name + "] needs a curve = [[error_deg, duty_pct], ...]");
  }

  ControlCurve read_curve(const toml::node& v, const std::string& key) {
    const std::string x = key == "curve" ? "error_deg" : "rate_deg_s";
    std::vector<CurvePoint> points;
    const auto* arr = v.as_array();
    if (arr == nullptr) {
      fail(v, key + ": expected an array of [" + x + ", duty_pct] pairs");
      return {};
    }
    for (const toml::node& p : *arr) {
      CurvePoint c;
      if (!read_pair(p, key + " point", c.error_deg, c.duty_pct)) continue;
      if (!points.empty() && !(c.error_deg > points.back().error_deg)) {
        fail(p, key + ": " + x + " must increase strictly from point to point");
      }
      points.push_back(c);
    }
    if (points.size() < 2) fail(v, key + ": needs at least two points");
    return ControlCurve(std::move(points));
  }

  std::vector<double> numbers(const toml::node& v, const std::string& key) {
    std::vector<double> out;
    const auto* arr = v.as_array();
    if (arr == nullptr) {
      fail(v, key + ": expected an array of numbers");
      return out;
    }
    for (const toml::node& p : *arr) {
      if (auto x = p.value<double>(); x && std::isfinite(*x)) {
        out.push_back(*x);
      } else {
        fail(p, key + ": expected a finite number");
      }
    }
    return out;
  }

  bool read_pair(const toml::node& v, const std::string& key, double& a, double& b) {
    const std::vector<double> x = numbers(v, key);
    if (x.size() != 2) {
      if (v.is_array()) fail(v, key + ": expected two numbers [a, b]");
      return false;
    }
    a = x[0];
    b = x[1];
    return true;
  }

  void set(const sim::Fields& fields, const std::string& key, const toml::node& v,
           const std::string& where) {
    r_.set(fields, key, v, where);
  }

  void fail(const toml::node& n, std::string message) { r_.error(n, std::move(message)); }

  sim::TomlReader r_;
  Design d_;
};

Design read_design(const std::string& name, const std::function<toml::table()>& parse) {
  return DesignReader(name).read(parse());
}

}  // namespace

Design load_design(const std::string& path) {
  return read_design(path, [&] { return sim::parse_toml_file(path, "design file"); });
}

Design load_design_text(const std::string& text, const std::string& name) {
  return read_design(name, [&] { return sim::parse_toml_text(text, name); });
}

}  // namespace design
