// The firmware's form of a model (firmware/core/tsk_model.hpp): 15 peaks of an ordered
// partition, four float coefficients per rule and rotor, a symmetric input range.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "bicopter/output/text.hpp"
#include "design/design.hpp"

namespace design {

namespace output = bicopter::output;

namespace {

// Q16.16 as fw::q16(raw), rounded here so the target converts nothing; values beyond the
// range (the unbounded integral band, 1e9) become the saturated extreme, Q16.16's infinity.
std::string q16(double x) {
  const tsk::q16_16 v(x);
  if (v.infinite()) return x > 0 ? "tsk::infinity<tsk::q16_16>()" : "-tsk::infinity<tsk::q16_16>()";
  return "q16(" + std::to_string(v.raw()) + ")";
}

std::string f(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}

// The peaks when the terms are the firmware's partition (shoulder, triangles between
// neighbouring peaks, shoulder), else empty.
std::vector<double> partition_peaks(const sim::TskModel& m) {
  const std::size_t n = m.rules.size();
  std::vector<double> p(n);
  for (std::size_t i = 0; i < n; ++i) {
    const tsk::Term<double>& t = m.rules[i].term;
    p[i] = i == 0 ? t.c : t.b;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const tsk::Term<double>& t = m.rules[i].term;
    tsk::Term<double> want;
    if (i == 0) {
      want = tsk::left_shoulder(p[0], p[1]);
    } else if (i + 1 == n) {
      want = tsk::right_shoulder(p[n - 2], p[n - 1]);
    } else {
      want = tsk::triangle(p[i - 1], p[i], p[i + 1]);
    }
    if (t.shape != want.shape || t.a != want.a || t.b != want.b || t.c != want.c || t.d != want.d ||
        t.height != want.height)
      return {};
  }
  return p;
}

}  // namespace

bool firmware_header(const sim::TskModel& m, const std::string& symbol, const std::string& guard,
                     const std::string& provenance, std::string& text, std::string& why,
                     bool fixed_point) {
  constexpr std::size_t kTerms = 15;  // fw::kTskTerms
  const std::vector<double> peaks =
      m.rules.size() == kTerms ? partition_peaks(m) : std::vector<double>{};
  if (peaks.empty()) {
    why =
        "the firmware holds 15 terms forming an ordered partition (left shoulder, triangles "
        "between neighbouring peaks, right shoulder); this layout is not one";
    return false;
  }
  if (m.input_min_deg != -m.input_max_deg) {
    why = "the firmware clamps e to a symmetric range; input_range_deg must be [-x, x]";
    return false;
  }
  if (fixed_point) {
    double worst = std::fabs(m.input_max_deg);
    for (const double p : peaks) worst = std::fmax(worst, std::fabs(p));
    for (const sim::TskRule& r : m.rules) {
      for (int j = 0; j < 2; ++j) {
        for (int k = 0; k < 4; ++k) worst = std::fmax(worst, std::fabs(r.consequent[j][k]));
      }
    }
    for (const double v : {m.fallback_duty_pct[0], m.fallback_duty_pct[1], m.rate_filter_s,
                           m.integral_limit_deg_s}) {
      worst = std::fmax(worst, std::fabs(v));
    }
    if (!(worst < 32768.0)) {
      why = "--scalar q16_16 holds values up to 32767.99998 in magnitude; the model has " +
            std::to_string(worst);
      return false;
    }
  }
  // The literal of one value in the header's scalar.
  auto f = [fixed_point](double x) { return fixed_point ? q16(x) : design::f(x); };
  std::ostringstream out;
  out << "// " << provenance << "\n//\n// Generated from the model '" << output::one_line(m.name)
      << "'; edit the design file and regenerate, not this file.\n"
      << "#ifndef " << guard << "\n#define " << guard << "\n\n#include \"../tsk_model.hpp\"\n\n"
      << "namespace fw {\n\n// {offset %, % per deg, % per deg/s, % per deg·s} for rotor 1, rotor "
         "2.\n"
      << "// clang-format off\n"
      << "inline constexpr " << (fixed_point ? "BasicTskModel<tsk::q16_16>" : "TskModel") << " "
      << symbol << " = {\n    " << f(m.input_max_deg) << ",\n    {";
  for (std::size_t i = 0; i < kTerms; ++i) out << (i ? ", " : "") << f(peaks[i]);
  out << "},\n    {\n";
  for (const sim::TskRule& r : m.rules) {
    out << "        {";
    for (int j = 0; j < 2; ++j) {
      const double* c = r.consequent[j];
      out << (j ? ", " : "") << "{" << f(c[0]) << ", " << f(c[1]) << ", " << f(c[2]) << ", "
          << f(c[3]) << "}";
    }
    out << "},  // " << r.name << "\n";
  }
  out << "    },\n    {" << f(m.fallback_duty_pct[0]) << ", " << f(m.fallback_duty_pct[1])
      << "},\n    " << f(m.rate_filter_s) << ",\n    " << f(m.integral_limit_deg_s) << ",\n    "
      << f(std::min(m.integral_band_deg, 1e9))
      << ",\n};\n// clang-format on\n\n}  // namespace fw\n\n#endif  // " << guard << "\n";
  text = out.str();
  return true;
}

}  // namespace design
