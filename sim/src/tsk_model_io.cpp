// TSK model files (TOML): a [model] table and one [[rule]] per term, left to right.
//   [model]  name, description, input_range_deg = [min, max], rate_filter_s,
//            integral_limit_deg_s, integral_band_deg, fallback_duty_pct = [rotor1, rotor2]
//   [[rule]] name, shape = "left_shoulder" | "triangle" | "trapezoid" | "right_shoulder",
//            points_deg = the shape's breakpoints (2, 3, 4, 2 numbers),
//            rotor1 = { offset_pct, error_pct_per_deg, rate_pct_per_deg_s, integral_pct_per_deg_s }
//            rotor2 = { ... }   (missing coefficients are 0)
#include <cmath>
#include <iomanip>
#include <ostream>

#include "sim/scenario.hpp"
#include "sim/toml_file.hpp"

namespace sim {

namespace {

class ModelReader {
 public:
  explicit ModelReader(std::string file) : r_(std::move(file)) {}

  TskModel read(const toml::table& root) {
    TskModel m;
    for (auto&& [k, v] : root) {
      const std::string key(k.str());
      if (key == "model" && v.is_table()) {
        read_header(*v.as_table(), m);
      } else if (key == "rule" && v.is_array_of_tables()) {
        r_.record("rule", r_.place(v));
        for (const toml::node& rule : *v.as_array())
          m.rules.push_back(read_rule(*rule.as_table(), m.rules.size()));
      } else {
        r_.error(v, "unknown key '" + key + "' (expected [model] and [[rule]])");
      }
    }
    if (m.rules.empty() && r_.ok()) r_.error({r_.file(), 1, 1}, "no [[rule]] found");
    r_.throw_if_any();
    return m;
  }
  const KeyPlaces& places() const { return r_.places(); }

 private:
  void read_header(const toml::table& t, TskModel& m) {
    const Fields f = {string_field("name", m.name), string_field("description", m.description),
                      real_field("rate_filter_s", m.rate_filter_s),
                      real_field("integral_limit_deg_s", m.integral_limit_deg_s),
                      real_field("integral_band_deg", m.integral_band_deg)};
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (key == "input_range_deg") {
        r_.record("model." + key, r_.place(v));
        read_pair(v, key, m.input_min_deg, m.input_max_deg);
      } else if (key == "fallback_duty_pct") {
        r_.record("model." + key, r_.place(v));
        read_pair(v, key, m.fallback_duty_pct[0], m.fallback_duty_pct[1]);
      } else {
        r_.set(with_pairs(f, {"input_range_deg", "fallback_duty_pct"}), key, v, "[model]",
               "model.");
      }
    }
  }

  TskRule read_rule(const toml::table& t, std::size_t index) {
    TskRule rule;
    std::string shape = "triangle";
    std::vector<double> points;
    const toml::node* points_node = nullptr;
    const std::string path = "rule." + std::to_string(index) + ".";
    const Fields f = {string_field("name", rule.name), string_field("shape", shape)};
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (key == "points_deg") {
        points_node = &v;
        r_.record(path + key, r_.place(v));
        const auto* arr = v.as_array();
        if (arr == nullptr) {
          r_.error(v, "points_deg: expected an array of numbers");
          continue;
        }
        for (const toml::node& p : *arr) {
          if (auto d = p.value<double>()) {
            points.push_back(*d);
          } else {
            r_.error(p, "points_deg: expected a number");
          }
        }
      } else if (key == "rotor1" || key == "rotor2") {
        read_consequent(v, key, rule.consequent[key == "rotor1" ? 0 : 1]);
      } else {
        r_.set(with_pairs(f, {"points_deg", "rotor1", "rotor2"}), key, v, "[[rule]]", path);
      }
    }
    const toml::node& where =
        points_node != nullptr ? *points_node : static_cast<const toml::node&>(t);
    std::string why;
    if (!make_model_term(shape, points, rule.term, why)) {
      r_.error(why.rfind("unknown shape", 0) == 0 ? static_cast<const toml::node&>(t) : where,
               "rule '" + rule.name + "': " + why);
    }
    return rule;
  }

  void read_consequent(const toml::node& v, const std::string& key, double (&c)[4]) {
    const auto* t = v.as_table();
    if (t == nullptr) {
      r_.error(v, key + ": expected a table { offset_pct = ..., error_pct_per_deg = ... }");
      return;
    }
    const Fields f = {real_field("offset_pct", c[0]), real_field("error_pct_per_deg", c[1]),
                      real_field("rate_pct_per_deg_s", c[2]),
                      real_field("integral_pct_per_deg_s", c[3])};
    for (auto&& [k, x] : *t) r_.set(f, std::string(k.str()), x, key);
  }

  void read_pair(const toml::node& v, const std::string& key, double& a, double& b) {
    const auto* arr = v.as_array();
    if (arr == nullptr || arr->size() != 2 || !arr->get(0)->value<double>() ||
        !arr->get(1)->value<double>()) {
      r_.error(v, key + ": expected two numbers [a, b]");
      return;
    }
    a = *arr->get(0)->value<double>();
    b = *arr->get(1)->value<double>();
  }

  // The keys read outside `fields`, named so that an unknown key's suggestion can be one of them.
  static Fields with_pairs(Fields fields, const std::vector<std::string>& others) {
    for (const std::string& k : others) fields.push_back({k, "", nullptr, nullptr});
    return fields;
  }

  TomlReader r_;
};

void write_consequent(std::ostream& out, const char* rotor, const double (&c)[4]) {
  out << rotor << " = { offset_pct = " << c[0] << ", error_pct_per_deg = " << c[1];
  if (c[2] != 0.0) out << ", rate_pct_per_deg_s = " << c[2];
  if (c[3] != 0.0) out << ", integral_pct_per_deg_s = " << c[3];
  out << " }\n";
}

TskModel read_model(const std::string& name, const std::function<toml::table()>& parse,
                    KeyPlaces* places) {
  ModelReader reader(name);
  TskModel m = reader.read(parse());
  if (places != nullptr) *places = reader.places();
  return m;
}

}  // namespace

TskModel load_tsk_model(const std::string& path, KeyPlaces* places) {
  return read_model(
      path, [&] { return parse_toml_file(path, "TSK model file"); }, places);
}

TskModel load_tsk_model_text(const std::string& text, const std::string& name, KeyPlaces* places) {
  return read_model(
      name, [&] { return parse_toml_text(text, name); }, places);
}

}  // namespace sim

namespace sim {

bool make_model_term(const std::string& shape, const std::vector<double>& points,
                     tsk::Term<double>& term, std::string& why) {
  const bool known = shape == "trapezoid" || shape == "triangle" || shape == "left_shoulder" ||
                     shape == "right_shoulder";
  if (!known) {
    why = "unknown shape '" + shape + "' (left_shoulder, triangle, trapezoid, right_shoulder)";
    return false;
  }
  const std::size_t want = shape == "trapezoid" ? 4 : (shape == "triangle" ? 3 : 2);
  if (points.size() != want) {
    why = "shape " + shape + " needs " + std::to_string(want) + " points_deg";
    return false;
  }
  if (shape == "triangle") {
    term = tsk::triangle(points[0], points[1], points[2]);
  } else if (shape == "trapezoid") {
    term = tsk::trapezoid(points[0], points[1], points[2], points[3]);
  } else if (shape == "left_shoulder") {
    term = tsk::left_shoulder(points[0], points[1]);
  } else {
    term = tsk::right_shoulder(points[0], points[1]);
  }
  if (tsk::validate_term(term) != tsk::Status::Ok) {
    why = tsk::to_string(tsk::validate_term(term));
    return false;
  }
  return true;
}

void write_tsk_model(const TskModel& m, std::ostream& out) {
  const auto flags = out.flags();
  const auto precision = out.precision();
  out << std::setprecision(12);
  out << "[model]\nname = " << toml::value<std::string>(m.name)
      << "\ndescription = " << toml::value<std::string>(m.description) << "\ninput_range_deg = ["
      << m.input_min_deg << ", " << m.input_max_deg << "]\nrate_filter_s = " << m.rate_filter_s
      << "\nintegral_limit_deg_s = " << m.integral_limit_deg_s;
  if (m.integral_band_deg < 1e9) out << "\nintegral_band_deg = " << m.integral_band_deg;
  out << "\nfallback_duty_pct = [" << m.fallback_duty_pct[0] << ", " << m.fallback_duty_pct[1]
      << "]\n";
  for (const TskRule& r : m.rules) {
    const tsk::Term<double>& t = r.term;
    out << "\n[[rule]]\nname = " << toml::value<std::string>(r.name) << "\n";
    if (t.shape == tsk::Shape::Triangle) {
      out << "shape = \"triangle\"\npoints_deg = [" << t.a << ", " << t.b << ", " << t.c << "]\n";
    } else if (std::isinf(t.a)) {
      out << "shape = \"left_shoulder\"\npoints_deg = [" << t.c << ", " << t.d << "]\n";
    } else if (std::isinf(t.d)) {
      out << "shape = \"right_shoulder\"\npoints_deg = [" << t.a << ", " << t.b << "]\n";
    } else {
      out << "shape = \"trapezoid\"\npoints_deg = [" << t.a << ", " << t.b << ", " << t.c << ", "
          << t.d << "]\n";
    }
    write_consequent(out, "rotor1", r.consequent[0]);
    write_consequent(out, "rotor2", r.consequent[1]);
  }
  out.flags(flags);
  out.precision(precision);
}

}  // namespace sim
