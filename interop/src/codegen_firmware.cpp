// codegen_firmware.cpp — a Model as the firmware's model form (firmware/core/tsk_model.hpp):
// 15 peaks of an ordered partition on e, four coefficients per rule and rotor, a symmetric
// input range. The other form of generate_header (codegen.hpp).
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <tsk.hpp>

#include "bicopter/interop/codegen.hpp"
#include "bicopter/output/text.hpp"

namespace bicopter::interop {

namespace {

constexpr std::size_t kTerms = 15;  // fw::kTskTerms
constexpr std::size_t kRotors = 2;  // fw::kTskRotors

// Q16.16 as fw::q16(raw), rounded here so the target converts nothing; values beyond the
// range (the unbounded integral band, 1e9) become the saturated extreme, Q16.16's infinity.
std::string q16(double x) {
  const tsk::q16_16 v(x);
  if (v.infinite()) return x > 0 ? "tsk::infinity<tsk::q16_16>()" : "-tsk::infinity<tsk::q16_16>()";
  return "q16(" + std::to_string(v.raw()) + ")";
}

// One rule's consequent for one rotor: {offset, a_e, a_d, a_i}.
struct Coefficients {
  double k[4] = {0, 0, 0, 0};
};

// The firmware's layout read off a model, or a reason why the model is not in it.
struct Layout {
  double range = 0;
  double peaks[kTerms] = {};
  Coefficients rule[kTerms][kRotors];
  std::string rule_name[kTerms];
  double fallback[kRotors] = {50.0, 50.0};
};

// An open shoulder, or one closed beyond the input range (as FIS writes it): both give the same
// membership on the clamped input.
bool left_shoulder(const Term& t, double min, double c, double d) {
  if (t.kind != TermKind::Trapezoid || t.params.size() != 4) return false;
  const auto& p = t.params;
  return p[2] == c && p[3] == d && ((std::isinf(p[0]) && std::isinf(p[1])) || p[1] <= min);
}
bool right_shoulder(const Term& t, double max, double a, double b) {
  if (t.kind != TermKind::Trapezoid || t.params.size() != 4) return false;
  const auto& p = t.params;
  return p[0] == a && p[1] == b && ((std::isinf(p[2]) && std::isinf(p[3])) || p[2] >= max);
}

std::string read_layout(const Model& m, Layout& l) {
  if (m.inputs.empty() || m.inputs.size() > 3 || m.outputs.size() != kRotors) {
    return "the firmware's model has inputs e [, de [, ie]] and two outputs (rotor 1, rotor 2)";
  }
  const InputVariable& e = m.inputs[0];
  if (!(e.max > 0) || e.min != -e.max) {
    return "the firmware clamps e to a symmetric range; the range of '" + e.name +
           "' must be [-x, x]";
  }
  l.range = e.max;
  for (std::size_t i = 1; i < m.inputs.size(); ++i) {
    if (!m.inputs[i].terms.empty()) {
      return "the firmware's premises are on e only; '" + m.inputs[i].name + "' has terms";
    }
  }
  const std::string partition =
      "the firmware holds 15 terms forming an ordered partition (left shoulder, triangles "
      "between neighbouring peaks, right shoulder); this layout is not one";
  if (e.terms.size() != kTerms) return partition;
  for (std::size_t i = 0; i < kTerms; ++i) {
    const Term& t = e.terms[i];
    if (t.height && *t.height != 1.0) return partition;
    if (i == 0 && t.params.size() == 4) l.peaks[i] = t.params[2];
    if (i > 0 && t.params.size() >= 2) l.peaks[i] = t.params[1];
  }
  const double* p = l.peaks;
  for (std::size_t i = 0; i < kTerms; ++i) {
    const Term& t = e.terms[i];
    const bool ok = i == 0            ? left_shoulder(t, e.min, p[0], p[1])
                    : i + 1 == kTerms ? right_shoulder(t, e.max, p[i - 1], p[i])
                                      : t.kind == TermKind::Triangle && t.params.size() == 3 &&
                                            t.params[0] == p[i - 1] && t.params[2] == p[i + 1];
    if (!ok) return partition;
    l.rule_name[i] = t.name;
  }
  for (std::size_t j = 0; j < kRotors; ++j) {
    const OutputVariable& o = m.outputs[j];
    if (o.defuzzifier != Defuzzifier::WeightedAverage || o.lock_range) {
      return "the firmware's outputs are weighted averages without a locked range; '" + o.name +
             "' is not";
    }
    if (std::isfinite(o.default_value)) l.fallback[j] = o.default_value;
  }
  // One rule per term, "if e is T then rotor1 is A and rotor2 is B", A and B Constant or Linear.
  bool seen[kTerms][kRotors] = {};
  const std::size_t n = m.inputs.size();
  for (const RuleBlock& b : m.blocks) {
    for (const Rule& r : b.rules) {
      if (r.antecedent.size() != 1 || r.effective_weight() != 1.0) {
        return "the firmware's rules have one condition on e and weight 1";
      }
      const Proposition& c = r.antecedent[0];
      if (c.input != 0 || c.any || c.negated || c.term >= kTerms) {
        return "the firmware's rules have one condition on e and weight 1";
      }
      for (const Conclusion& k : r.consequent) {
        if (k.output >= kRotors || k.term >= m.outputs[k.output].terms.size()) {
          return "a rule names a missing output term";
        }
        if (seen[c.term][k.output]) return "the firmware has one rule per term and rotor";
        seen[c.term][k.output] = true;
        const Term& t = m.outputs[k.output].terms[k.term];
        double* x = l.rule[c.term][k.output].k;
        if (t.kind == TermKind::Constant && t.params.size() == 1) {
          x[0] = t.params[0];
        } else if (t.kind == TermKind::Linear &&
                   (t.params.size() == n || t.params.size() == n + 1)) {
          for (std::size_t i = 0; i < n; ++i) x[1 + i] = t.params[i];
          if (t.params.size() == n + 1) x[0] = t.params[n];
        } else {
          return "output term '" + t.name + "' is not Constant or Linear";
        }
      }
    }
  }
  for (std::size_t i = 0; i < kTerms; ++i) {
    for (std::size_t j = 0; j < kRotors; ++j) {
      if (!seen[i][j]) return "the firmware has one rule per term and rotor";
    }
  }
  return "";
}

}  // namespace

std::string float_literal(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}

void name_firmware_header(const std::string& header_path, CodegenOptions& options) {
  const std::string stem = std::filesystem::path(header_path).stem().string();
  options.symbol = "k";
  options.guard = "FW_CORE_MODELS_";
  bool upper = true;
  for (char c : stem) {
    const bool alnum = std::isalnum(static_cast<unsigned char>(c)) != 0;
    const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (alnum) options.symbol += upper ? u : c;
    upper = !alnum;
    options.guard += alnum ? u : '_';
  }
  options.guard += "_HPP";
}

Expected<std::string> generate_firmware_header(const Model& m, const CodegenOptions& options) {
  auto fail = [](const std::string& why) { return Expected<std::string>::fail({{"", 0, 0}, why}); };
  if (options.type != "float" && options.type != "q16_16") {
    return fail("the firmware's model scalar is float or q16_16");
  }
  const bool fixed_point = options.type == "q16_16";
  Layout l;
  const std::string why = read_layout(m, l);
  if (!why.empty()) return fail(why);
  const SignalSettings& s = m.signals;
  if (fixed_point) {
    double worst = std::fabs(l.range);
    for (const double p : l.peaks) worst = std::fmax(worst, std::fabs(p));
    for (const auto& r : l.rule) {
      for (const Coefficients& c : r) {
        for (const double k : c.k) worst = std::fmax(worst, std::fabs(k));
      }
    }
    for (const double v : {l.fallback[0], l.fallback[1], s.rate_filter_s, s.integral_limit_deg_s}) {
      worst = std::fmax(worst, std::fabs(v));
    }
    if (!(worst < 32768.0)) {
      return fail("--scalar q16_16 holds values up to 32767.99998 in magnitude; the model has " +
                  std::to_string(worst));
    }
  }
  // The literal of one value in the header's scalar.
  auto f = [fixed_point](double x) { return fixed_point ? q16(x) : float_literal(x); };
  const std::string& guard = options.guard;
  std::ostringstream out;
  out << "// " << options.source << "\n//\n// Generated from the model '"
      << output::one_line(m.name) << "'; edit the design file and regenerate, not this file.\n"
      << "#ifndef " << guard << "\n#define " << guard << "\n\n#include \"core/tsk_model.hpp\"\n\n"
      << "namespace fw {\n\n// {offset %, % per deg, % per deg/s, % per deg·s} for rotor 1, rotor "
         "2.\n"
      << "// clang-format off\n"
      << "inline constexpr " << (fixed_point ? "BasicTskModel<tsk::q16_16>" : "TskModel") << " "
      << options.symbol << " = {\n    " << f(l.range) << ",\n    {";
  for (std::size_t i = 0; i < kTerms; ++i) out << (i ? ", " : "") << f(l.peaks[i]);
  out << "},\n    {\n";
  for (std::size_t i = 0; i < kTerms; ++i) {
    out << "        {";
    for (std::size_t j = 0; j < kRotors; ++j) {
      const double* c = l.rule[i][j].k;
      out << (j ? ", " : "") << "{" << f(c[0]) << ", " << f(c[1]) << ", " << f(c[2]) << ", "
          << f(c[3]) << "}";
    }
    out << "},  // " << output::one_line(l.rule_name[i]) << "\n";
  }
  out << "    },\n    {" << f(l.fallback[0]) << ", " << f(l.fallback[1]) << "},\n    "
      << f(s.rate_filter_s) << ",\n    " << f(s.integral_limit_deg_s) << ",\n    "
      << f(std::fmin(s.integral_band_deg, 1e9))
      << ",\n};\n// clang-format on\n\n}  // namespace fw\n\n#endif  // " << guard << "\n";
  Expected<std::string> r;
  r.value = out.str();
  return r;
}

}  // namespace bicopter::interop
