// model.cpp — shared helpers of the interop library.
#include "bicopter/interop/model.hpp"

#include "convert.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "bicopter/input_file.hpp"
#include "bicopter/interop/fis.hpp"
#include "bicopter/interop/fll.hpp"
#include "bicopter/output/file_output.hpp"
#include "bicopter/output/location.hpp"

namespace bicopter::interop {

// Shapes share tsk's names (fuzzylite's class names) and parameter counts.
const char* to_string(TermKind k) {
  if (k == TermKind::Constant) return "Constant";
  if (k == TermKind::Linear) return "Linear";
  return tsk::to_string(detail::shape_of(k));
}

int parameter_count(TermKind k) {
  if (k == TermKind::Constant) return 1;
  if (k == TermKind::Linear) return -1;
  return tsk::parameter_count(detail::shape_of(k));
}

bool is_output_kind(TermKind k) { return k == TermKind::Constant || k == TermKind::Linear; }

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  if (x == 0) return std::signbit(x) ? "-0" : "0";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

bool parse_number(const std::string& token, double& out) {
  if (token.empty()) return false;
  const char* b = token.data();
  const char* e = b + token.size();
  bool negative = false;
  if (*b == '+' || *b == '-') {
    negative = *b == '-';
    ++b;
  }
  if (b == e || *b == '+' || *b == '-') return false;
  const std::string rest(b, e);
  if (rest == "nan" || rest == "NaN" || rest == "NAN") {
    out = std::nan("");
    return true;
  }
  if (rest == "inf" || rest == "Inf" || rest == "INF" || rest == "infinity" || rest == "Infinity") {
    out = negative ? -HUGE_VAL : HUGE_VAL;
    return true;
  }
  double v = 0;
  const auto r = std::from_chars(b, e, v, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != e) return false;
  // from_chars also reads "nan"/"inf" spellings handled above; anything else is a finite value.
  if (!std::isfinite(v)) return false;
  out = negative ? -v : v;
  return true;
}

std::optional<Format> format_of(const std::string& path) {
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos) return std::nullopt;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "fll") return Format::Fll;
  if (ext == "fis") return Format::Fis;
  return std::nullopt;
}

Expected<std::string> read_text_file(const std::string& path) {
  Expected<std::string> r;
  r.value.emplace();
  const std::string why = read_input_file(path, *r.value);
  if (!why.empty()) return Expected<std::string>::fail({{path, 0, 0}, "cannot open file: " + why});
  return r;
}

Expected<Model> read_model_file(const std::string& path) {
  const auto fmt = format_of(path);
  if (!fmt) {
    return Expected<Model>::fail({{path, 0, 0}, "unknown model format (expected .fll or .fis)"});
  }
  auto text = read_text_file(path);
  if (!text) return Expected<Model>::fail(text.error);
  return *fmt == Format::Fll ? read_fll(*text.value, path) : read_fis(*text.value, path);
}

std::optional<Diagnostic> write_model_file(const Model& m, const std::string& path) {
  const auto fmt = format_of(path);
  if (!fmt) return Diagnostic{{path, 0, 0}, "unknown model format (expected .fll or .fis)"};
  auto text = *fmt == Format::Fll ? write_fll(m) : write_fis(m);
  if (!text) {
    Diagnostic d = text.error;
    if (d.place.file.empty()) d.place.file = path;
    return d;
  }
  return write_text_file(path, *text.value);
}

std::optional<Diagnostic> write_text_file(const std::string& path, const std::string& text) {
  try {
    output::replace_file(path, text);
  } catch (const output::LocationError& e) {
    return Diagnostic{{e.path(), 0, 0}, e.reason()};
  } catch (const std::exception& e) {
    return Diagnostic{{path, 0, 0}, e.what()};
  }
  return std::nullopt;
}

}  // namespace bicopter::interop
