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

#include "sim/diagnostics.hpp"
#include "sim/scenario.hpp"
#include "sim/toml_file.hpp"

namespace sim {

namespace {

SourcePlace at(const toml::node& n, const std::string& file) {
  return {file, static_cast<long>(n.source().begin.line),
          static_cast<long>(n.source().begin.column)};
}

class ModelReader {
 public:
  explicit ModelReader(std::string file) : file_(std::move(file)) {}

  TskModel read(const toml::table& root) {
    TskModel m;
    for (auto&& [k, v] : root) {
      const std::string key(k.str());
      if (key == "model" && v.is_table()) {
        read_header(*v.as_table(), m);
      } else if (key == "rule" && v.is_array_of_tables()) {
        for (const toml::node& r : *v.as_array()) m.rules.push_back(read_rule(*r.as_table()));
      } else {
        fail(v, "unknown key '" + key + "' (expected [model] and [[rule]])");
      }
    }
    if (m.rules.empty() && diagnostics_.empty())
      diagnostics_.push_back({{file_, 1, 1}, "no [[rule]] found"});
    if (!diagnostics_.empty()) throw InputError(diagnostics_);
    return m;
  }

 private:
  void read_header(const toml::table& t, TskModel& m) {
    Fields f = {string_field("name", m.name), string_field("description", m.description),
                real_field("rate_filter_s", m.rate_filter_s),
                real_field("integral_limit_deg_s", m.integral_limit_deg_s),
                real_field("integral_band_deg", m.integral_band_deg)};
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (key == "input_range_deg") {
        read_pair(v, key, m.input_min_deg, m.input_max_deg);
      } else if (key == "fallback_duty_pct") {
        read_pair(v, key, m.fallback_duty_pct[0], m.fallback_duty_pct[1]);
      } else {
        set(f, key, v, "[model]");
      }
    }
  }

  TskRule read_rule(const toml::table& t) {
    TskRule r;
    std::string shape = "triangle";
    std::vector<double> points;
    const toml::node* points_node = nullptr;
    Fields f = {string_field("name", r.name), string_field("shape", shape)};
    for (auto&& [k, v] : t) {
      const std::string key(k.str());
      if (key == "points_deg") {
        points_node = &v;
        const auto* arr = v.as_array();
        if (arr == nullptr) {
          fail(v, "points_deg: expected an array of numbers");
          continue;
        }
        for (const toml::node& p : *arr) {
          if (auto d = p.value<double>()) {
            points.push_back(*d);
          } else {
            fail(p, "points_deg: expected a number");
          }
        }
      } else if (key == "rotor1" || key == "rotor2") {
        read_consequent(v, key, r.consequent[key == "rotor1" ? 0 : 1]);
      } else {
        set(f, key, v, "[[rule]]");
      }
    }
    const toml::node& where =
        points_node != nullptr ? *points_node : static_cast<const toml::node&>(t);
    std::string why;
    if (!make_model_term(shape, points, r.term, why)) {
      fail(why.rfind("unknown shape", 0) == 0 ? static_cast<const toml::node&>(t) : where,
           "rule '" + r.name + "': " + why);
    }
    return r;
  }

  void read_consequent(const toml::node& v, const std::string& key, double (&c)[4]) {
    const auto* t = v.as_table();
    if (t == nullptr) {
      fail(v, key + ": expected a table { offset_pct = ..., error_pct_per_deg = ... }");
      return;
    }
    Fields f = {real_field("offset_pct", c[0]), real_field("error_pct_per_deg", c[1]),
                real_field("rate_pct_per_deg_s", c[2]), real_field("integral_pct_per_deg_s", c[3])};
    for (auto&& [k, x] : *t) set(f, std::string(k.str()), x, key);
  }

  void read_pair(const toml::node& v, const std::string& key, double& a, double& b) {
    const auto* arr = v.as_array();
    if (arr == nullptr || arr->size() != 2 || !arr->get(0)->value<double>() ||
        !arr->get(1)->value<double>()) {
      fail(v, key + ": expected two numbers [a, b]");
      return;
    }
    a = *arr->get(0)->value<double>();
    b = *arr->get(1)->value<double>();
  }

  void set(Fields& fields, const std::string& key, const toml::node& v, const std::string& where) {
    for (Field& f : fields) {
      if (f.key == key) {
        const std::string why = f.set(v);
        if (!why.empty()) fail(v, key + ": " + why);
        return;
      }
    }
    fail(v, "unknown key '" + key + "' in " + where);
  }

  void fail(const toml::node& n, std::string message) {
    diagnostics_.push_back({at(n, file_), std::move(message)});
  }

  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

void write_consequent(std::ostream& out, const char* rotor, const double (&c)[4]) {
  out << rotor << " = { offset_pct = " << c[0] << ", error_pct_per_deg = " << c[1];
  if (c[2] != 0.0) out << ", rate_pct_per_deg_s = " << c[2];
  if (c[3] != 0.0) out << ", integral_pct_per_deg_s = " << c[3];
  out << " }\n";
}

TskModel read_model(const std::string& name, const std::function<toml::table()>& parse) {
  return ModelReader(name).read(parse());
}

}  // namespace

TskModel load_tsk_model(const std::string& path) {
  return read_model(path, [&] { return parse_toml_file(path, "TSK model file"); });
}

TskModel load_tsk_model_text(const std::string& text, const std::string& name) {
  return read_model(name, [&] { return parse_toml_text(text, name); });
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
