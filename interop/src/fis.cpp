// fis.cpp — MATLAB/Octave FIS (Sugeno) reader and writer (interop/README.md).
#include "bicopter/interop/fis.hpp"

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>

#include "convert.hpp"
#include "text.hpp"

namespace bicopter::interop {

namespace {

struct ParseError {
  Diagnostic d;
};

struct Value {
  std::string raw;
  int line = 0, column = 0;
};

struct Section {
  std::string name;  // System, Input, Output, Rules
  int index = 0;     // N of InputN / OutputN
  int line = 0;
  std::map<std::string, Value> keys;
  std::vector<std::pair<int, Value>> mfs;  // (k, value)
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Octave/MATLAB method names <-> fuzzylite norm names.
const std::map<std::string, std::string>& tnorm_names() {
  static const std::map<std::string, std::string> m = {{"min", "Minimum"},
                                                       {"prod", "AlgebraicProduct"},
                                                       {"algebraic_product", "AlgebraicProduct"},
                                                       {"bounded_difference", "BoundedDifference"},
                                                       {"drastic_product", "DrasticProduct"},
                                                       {"einstein_product", "EinsteinProduct"},
                                                       {"hamacher_product", "HamacherProduct"}};
  return m;
}
const std::map<std::string, std::string>& snorm_names() {
  static const std::map<std::string, std::string> m = {{"max", "Maximum"},
                                                       {"probor", "AlgebraicSum"},
                                                       {"algebraic_sum", "AlgebraicSum"},
                                                       {"bounded_sum", "BoundedSum"},
                                                       {"drastic_sum", "DrasticSum"},
                                                       {"einstein_sum", "EinsteinSum"},
                                                       {"hamacher_sum", "HamacherSum"},
                                                       {"sum", "UnboundedSum"}};
  return m;
}

class FisReader {
 public:
  FisReader(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  Model read() {
    if (auto bad = detail::check_text(text_, file_)) throw ParseError{*bad};
    const auto lines = detail::split_lines(text_);
    end_line_ = static_cast<int>(lines.size()) + 1;
    for (const auto& l : lines) line(l);
    return build();
  }

 private:
  [[noreturn]] void fail(int line, int column, const std::string& msg) const {
    throw ParseError{Diagnostic{{file_, line, column}, msg}};
  }
  [[noreturn]] void fail(const Value& v, const std::string& msg) const {
    fail(v.line, v.column, msg);
  }

  void line(const detail::Line& l) {
    const std::string t = detail::trim(l.text);
    if (t.empty() || t[0] == '%' || t[0] == '#') return;
    const int col = detail::column_of_first(l.text);
    if (t[0] == '[') {
      if (t.back() != ']') fail(l.number, col, "expected ']' to close the section header");
      const std::string name = t.substr(1, t.size() - 2);
      Section s;
      s.line = l.number;
      if (name == "System" || name == "Rules") {
        s.name = name;
      } else if (name.rfind("Input", 0) == 0 || name.rfind("Output", 0) == 0) {
        s.name = name[0] == 'I' ? "Input" : "Output";
        const std::string num = name.substr(s.name.size());
        if (num.empty() || num.size() > 4 ||
            num.find_first_not_of("0123456789") != std::string::npos) {
          fail(l.number, col, "invalid section '[" + name + "]'");
        }
        s.index = std::stoi(num);
      } else {
        fail(l.number, col,
             "unknown section '[" + name +
                 "]' (expected [System], [InputN], "
                 "[OutputN] or [Rules])");
      }
      if (!section_index_.emplace(std::make_pair(s.name, s.index), sections_.size()).second) {
        fail(l.number, col, "duplicate section '[" + name + "]'");
      }
      sections_.push_back(s);
      return;
    }
    if (sections_.empty()) fail(l.number, col, "expected '[System]' before this line");
    Section& s = sections_.back();
    if (s.name == "Rules") {
      rules_.push_back({{l.text, l.number}, col});
      return;
    }
    const auto eq = l.text.find('=');
    if (eq == std::string::npos) fail(l.number, col, "expected 'Key=Value'");
    const std::string key = detail::trim(l.text.substr(0, eq));
    Value v{detail::trim(l.text.substr(eq + 1)), l.number, detail::column_of_first(l.text, eq + 1)};
    if (v.raw.empty()) fail(l.number, static_cast<int>(eq) + 2, "missing value for '" + key + "'");
    static const char* const system_keys[] = {"Name",       "Type",      "Version",     "NumInputs",
                                              "NumOutputs", "NumRules",  "AndMethod",   "OrMethod",
                                              "ImpMethod",  "AggMethod", "DefuzzMethod"};
    bool known = false;
    if (s.name == "System") {
      for (const char* k : system_keys) known = known || key == k;
    } else {
      // fuzzylite's FIS extensions: Enabled, LockRange (inputs, outputs), Default, LockPrevious.
      known = key == "Name" || key == "Range" || key == "NumMFs" || key == "Enabled" ||
              key == "LockRange" ||
              (s.name == "Output" && (key == "Default" || key == "LockPrevious"));
      if (!known && key.size() > 2 && key.rfind("MF", 0) == 0 &&
          key.find_first_not_of("0123456789", 2) == std::string::npos && key.size() <= 6) {
        const int k = std::stoi(key.substr(2));
        for (const auto& mf : s.mfs) {
          if (mf.first == k) fail(l.number, col, "duplicate key '" + key + "'");
        }
        s.mfs.push_back({k, v});
        return;
      }
    }
    if (!known)
      fail(l.number, col,
           "unknown key '" + key + "' in [" + s.name + (s.index ? std::to_string(s.index) : "") +
               "]");
    if (!s.keys.emplace(key, v).second) fail(l.number, col, "duplicate key '" + key + "'");
  }

  const Value& need(const Section& s, const std::string& key) const {
    const auto it = s.keys.find(key);
    if (it == s.keys.end()) {
      fail(s.line, 1,
           "missing '" + key + "' in [" + s.name + (s.index ? std::to_string(s.index) : "") + "]");
    }
    return it->second;
  }

  std::string str(const Value& v) const {
    if (v.raw.size() < 2 || v.raw.front() != '\'' || v.raw.back() != '\'') {
      fail(v, "expected a quoted string like 'name'");
    }
    const std::string s = v.raw.substr(1, v.raw.size() - 2);
    if (s.find('\'') != std::string::npos) fail(v, "unexpected quote inside a string");
    return s;
  }

  double num(const Value& v) const {
    double x = 0;
    if (!parse_number(v.raw, x)) fail(v, "invalid number '" + v.raw + "'");
    return x;
  }

  int count(const Value& v, int max) const {
    const double x = num(v);
    if (!(x >= 0 && x <= max) || x != std::floor(x)) {
      fail(v, "expected a whole number in [0, " + std::to_string(max) + "], found '" + v.raw + "'");
    }
    return static_cast<int>(x);
  }

  std::vector<double> vec(const std::string& raw, int line, int column) const {
    const auto b = raw.find('[');
    const auto e = raw.rfind(']');
    if (b != 0 || e == std::string::npos || e != raw.size() - 1) {
      fail(line, column, "expected a vector like [1 2 3]");
    }
    std::string inner = raw.substr(1, e - 1);
    for (char& c : inner) {
      if (c == ',') c = ' ';
    }
    std::vector<double> out;
    for (const auto& t : detail::tokenize(inner, column + 1)) {
      double x = 0;
      if (!parse_number(t.text, x)) fail(line, t.column, "invalid number '" + t.text + "'");
      out.push_back(x);
    }
    return out;
  }

  std::string method(const Section& sys, const char* key, bool tnorm, bool required) const {
    const auto it = sys.keys.find(key);
    if (it == sys.keys.end()) {
      if (required) need(sys, key);
      return "none";
    }
    const std::string v = lower(str(it->second));
    const auto& names = tnorm ? tnorm_names() : snorm_names();
    const auto n = names.find(v);
    if (n == names.end()) fail(it->second, std::string("unknown ") + key + " '" + v + "'");
    return n->second;
  }

  void range(const Section& s, double& lo, double& hi) const {
    const Value& v = need(s, "Range");
    const auto r = vec(v.raw, v.line, v.column);
    if (r.size() != 2) fail(v, "Range needs 2 numbers [min max]");
    if (std::isnan(r[0]) || std::isnan(r[1])) fail(v, "Range must not be nan");
    if (r[0] > r[1]) fail(v, "Range minimum is greater than its maximum");
    lo = r[0];
    hi = r[1];
  }

  Term mf(const Value& v, bool output, std::size_t num_inputs) const {
    // 'name' : 'type' , [params]
    const std::string& s = v.raw;
    const auto q1 = s.find('\'');
    const auto q2 = q1 == 0 ? s.find('\'', 1) : std::string::npos;
    if (q2 == std::string::npos) fail(v, "expected 'name':'type',[params]");
    Term t;
    t.name = s.substr(1, q2 - 1);
    if (t.name.empty()) fail(v, "empty MF name");
    std::size_t p = s.find_first_not_of(" \t", q2 + 1);
    if (p == std::string::npos || s[p] != ':')
      fail(v.line, v.column + static_cast<int>(q2) + 1, "expected ':' after the MF name");
    p = s.find_first_not_of(" \t", p + 1);
    if (p == std::string::npos || s[p] != '\'')
      fail(v.line, v.column + static_cast<int>(q2) + 1, "expected the quoted MF type");
    const auto q4 = s.find('\'', p + 1);
    if (q4 == std::string::npos)
      fail(v.line, v.column + static_cast<int>(p), "unterminated MF type");
    const std::string type = s.substr(p + 1, q4 - p - 1);
    const int type_col = v.column + static_cast<int>(p) + 1;
    std::size_t c = s.find_first_not_of(" \t", q4 + 1);
    if (c == std::string::npos || s[c] != ',')
      fail(v.line, v.column + static_cast<int>(q4) + 1, "expected ',' and the parameters");
    c = s.find_first_not_of(" \t", c + 1);
    if (c == std::string::npos)
      fail(v.line, v.column + static_cast<int>(s.size()), "missing MF parameters");
    const int params_col = v.column + static_cast<int>(c);
    const std::string lt = lower(type);
    if (lt == "gauss2mf" || lt == "dsigmf" || lt == "psigmf" || lt == "cosinemf" ||
        lt == "spikemf" || lt == "concavemf" || lt == "binarymf" || lt == "discretemf" ||
        lt == "function") {
      fail(v.line, type_col, "unsupported feature: MF type '" + type + "'");
    }
    std::vector<double> x = vec(s.substr(c), v.line, params_col);
    auto want = [&](std::size_t n) {
      if (x.size() != n) {
        fail(v.line, params_col,
             "'" + type + "' takes " + std::to_string(n) + " parameters, found " +
                 std::to_string(x.size()));
      }
    };
    if (output) {
      if (lt == "constant") {
        want(1);
        t.kind = TermKind::Constant;
        t.params = x;
      } else if (lt == "linear") {
        want(num_inputs + 1);
        t.kind = TermKind::Linear;
        t.params = x;
      } else {
        fail(v.line, type_col,
             "unsupported feature: output MF '" + type +
                 "' (Sugeno outputs are 'constant' or 'linear')");
      }
    } else if (lt == "trimf") {
      want(3);
      t.kind = TermKind::Triangle;
      t.params = x;
    } else if (lt == "trapmf") {
      want(4);
      t.kind = TermKind::Trapezoid;
      t.params = x;
    } else if (lt == "gaussmf") {
      want(2);
      t.kind = TermKind::Gaussian;
      t.params = {x[1], x[0]};
    } else if (lt == "gbellmf") {
      want(3);
      t.kind = TermKind::Bell;
      t.params = {x[2], x[0], x[1]};
    } else if (lt == "sigmf") {
      want(2);
      t.kind = TermKind::Sigmoid;
      t.params = {x[1], x[0]};
    } else if (lt == "smf" || lt == "zmf" || lt == "rampmf" || lt == "rectmf") {
      want(2);
      t.kind = lt == "smf"      ? TermKind::SShape
               : lt == "zmf"    ? TermKind::ZShape
               : lt == "rampmf" ? TermKind::Ramp
                                : TermKind::Rectangle;
      t.params = x;
    } else if (lt == "pimf") {
      want(4);
      t.kind = TermKind::PiShape;
      t.params = x;
    } else if (lt == "constant" || lt == "linear") {
      fail(v.line, type_col, "'" + type + "' MF on an input");
    } else {
      fail(v.line, type_col, "unknown MF type '" + type + "'");
    }
    const std::string why = detail::check_term(t);
    if (!why.empty()) fail(v.line, params_col, "MF '" + t.name + "': " + why);
    return t;
  }

  bool flag(const Section& s, const char* key, bool fallback) const {
    const auto it = s.keys.find(key);
    if (it == s.keys.end()) return fallback;
    if (it->second.raw == "1") return true;
    if (it->second.raw == "0") return false;
    fail(it->second, std::string(key) + " must be 0 or 1");
  }

  template <typename V>
  void variable(const Section& s, V& var, bool output, std::size_t num_inputs) {
    var.name = str(need(s, "Name"));
    if (var.name.empty()) fail(need(s, "Name"), "empty variable name");
    if (!flag(s, "Enabled", true)) {
      fail(s.keys.at("Enabled"), "unsupported feature: disabled variables (Enabled=0)");
    }
    range(s, var.min, var.max);
    var.lock_range = flag(s, "LockRange", false);
    if constexpr (std::is_same_v<V, OutputVariable>) {
      if (s.keys.count("Default")) var.default_value = num(s.keys.at("Default"));
      var.lock_previous = flag(s, "LockPrevious", false);
    }
    const Value& nv = need(s, "NumMFs");
    const int n = count(nv, 4096);
    if (static_cast<int>(s.mfs.size()) != n) {
      fail(nv, "NumMFs=" + std::to_string(n) + " but " + std::to_string(s.mfs.size()) +
                   " MF lines follow (truncated file?)");
    }
    std::vector<const Value*> by_index(static_cast<std::size_t>(n), nullptr);
    for (const auto& m : s.mfs) {
      if (m.first < 1 || m.first > n)
        fail(m.second, "MF" + std::to_string(m.first) + " outside 1..NumMFs");
      by_index[static_cast<std::size_t>(m.first - 1)] = &m.second;
    }
    std::set<std::string> names;
    for (std::size_t k = 0; k < by_index.size(); ++k) {
      Term t = mf(*by_index[k], output, num_inputs);
      if (!names.insert(t.name).second) fail(*by_index[k], "duplicate MF name '" + t.name + "'");
      var.terms.push_back(std::move(t));
    }
  }

  void rule(Model& m, RuleBlock& b, const detail::Line& l, int col) const {
    const std::string& s = l.text;
    const auto comma = s.find(',');
    const auto open = s.find('(');
    const auto close = s.find(')');
    const auto colon = s.find(':');
    if (comma == std::string::npos || open == std::string::npos || close == std::string::npos ||
        colon == std::string::npos || !(comma < open && open < close && close < colon)) {
      fail(l.number, col, "expected a rule like '1 2, 1 (1) : 1'");
    }
    auto indices = [&](std::size_t from, std::size_t to, std::size_t n, const char* what) {
      std::vector<std::pair<double, int>> out;
      std::string part = s.substr(from, to - from);
      for (const auto& t : detail::tokenize(part, static_cast<int>(from) + 1)) {
        double x = 0;
        if (!parse_number(t.text, x) || !std::isfinite(x)) {
          fail(l.number, t.column, "invalid MF index '" + t.text + "'");
        }
        out.push_back({x, t.column});
      }
      if (out.size() != n) {
        fail(l.number, static_cast<int>(from) + 1,
             std::string("expected ") + std::to_string(n) + " " + what + " MF indices, found " +
                 std::to_string(out.size()));
      }
      return out;
    };
    const auto ante = indices(0, comma, m.inputs.size(), "input");
    const auto cons = indices(comma + 1, open, m.outputs.size(), "output");
    Rule r;
    for (std::size_t i = 0; i < ante.size(); ++i) {
      const double x = ante[i].first;
      if (x == 0) continue;
      if (x != std::trunc(x)) {
        fail(l.number, ante[i].second,
             "unsupported feature: hedge (MF index " + format_number(x) +
                 ": very/extremely/somewhat)");
      }
      const double k = std::fabs(x);
      if (k > static_cast<double>(m.inputs[i].terms.size())) {
        fail(l.number, ante[i].second,
             "undefined MF " + format_number(k) + " of input " + std::to_string(i + 1) + " '" +
                 m.inputs[i].name + "'");
      }
      r.antecedent.push_back({i, static_cast<std::size_t>(k) - 1, x < 0, false});
    }
    for (std::size_t o = 0; o < cons.size(); ++o) {
      const double x = cons[o].first;
      if (x == 0) continue;
      if (x != std::trunc(x)) {
        fail(l.number, cons[o].second,
             "unsupported feature: hedge in a consequent (MF index " + format_number(x) + ")");
      }
      if (x < 0) fail(l.number, cons[o].second, "unsupported feature: 'not' in a consequent");
      if (x > static_cast<double>(m.outputs[o].terms.size())) {
        fail(l.number, cons[o].second,
             "undefined MF " + format_number(x) + " of output " + std::to_string(o + 1) + " '" +
                 m.outputs[o].name + "'");
      }
      r.consequent.push_back({o, static_cast<std::size_t>(x) - 1});
    }
    const std::string w = detail::trim(s.substr(open + 1, close - open - 1));
    double wv = 0;
    if (!parse_number(w, wv))
      fail(l.number, static_cast<int>(open) + 2, "invalid rule weight '" + w + "'");
    if (!(wv >= 0 && wv <= 1))
      fail(l.number, static_cast<int>(open) + 2, "rule weight must be in [0, 1]");
    r.weight = wv;
    const std::string conn = detail::trim(s.substr(colon + 1));
    const int conn_col = detail::column_of_first(s, colon + 1);
    if (conn != "1" && conn != "2")
      fail(l.number, conn_col, "expected connection 1 (AND) or 2 (OR)");
    if (conn == "2" && r.antecedent.size() > 1) {
      fail(l.number, conn_col,
           "unsupported feature: OR rules (connection 2; the tsk engine has "
           "conjunctions only)");
    }
    if (r.antecedent.empty()) fail(l.number, col, "rule has no condition (every input index is 0)");
    if (r.consequent.empty()) fail(l.number, col, "rule concludes on no output (every index is 0)");
    b.rules.push_back(std::move(r));
  }

  Model build() {
    const Section* sys = nullptr;
    for (const auto& s : sections_) {
      if (s.name == "System") sys = &s;
    }
    if (!sys) fail(1, 1, "missing [System] section (not a FIS file?)");
    Model m;
    m.name = str(need(*sys, "Name"));
    const Value& type = need(*sys, "Type");
    const std::string t = lower(str(type));
    if (t == "hybrid") {
      fail(type, "unsupported feature: hybrid systems (their Mamdani outputs)");
    }
    if (t == "mamdani") {
      fail(type, "unsupported feature: Mamdani systems (the tsk engine evaluates Sugeno systems)");
    }
    if (t != "sugeno") fail(type, "unknown system Type '" + t + "' (expected 'sugeno')");
    const int ni = count(need(*sys, "NumInputs"), 4096);
    const int no = count(need(*sys, "NumOutputs"), 4096);
    RuleBlock b;
    b.conjunction = method(*sys, "AndMethod", true, false);
    if (b.conjunction == "none") b.conjunction = "Minimum";
    if (b.conjunction != "Minimum" && b.conjunction != "AlgebraicProduct") {
      fail(sys->keys.at("AndMethod"), "unsupported feature: AndMethod " +
                                          str(sys->keys.at("AndMethod")) +
                                          " (the tsk engine has 'min' and 'prod')");
    }
    b.disjunction = method(*sys, "OrMethod", false, false);
    b.implication = method(*sys, "ImpMethod", true, false);
    std::string agg = method(*sys, "AggMethod", false, false);
    if (agg == "UnboundedSum") agg = "none";  // 'sum': every rule summed, as fuzzylite does
    Defuzzifier defuzz = Defuzzifier::WeightedAverage;
    if (sys->keys.count("DefuzzMethod")) {
      const Value& d = sys->keys.at("DefuzzMethod");
      const std::string dm = lower(str(d));
      if (dm == "wtsum")
        defuzz = Defuzzifier::WeightedSum;
      else if (dm != "wtaver")
        fail(d, "unsupported feature: DefuzzMethod '" + dm + "' (wtaver, wtsum)");
    }
    for (int i = 1; i <= ni; ++i) {
      const Section* s = find("Input", i);
      if (!s)
        fail(end_line_, 1, "missing section [Input" + std::to_string(i) + "] (truncated file?)");
      InputVariable v;
      variable(*s, v, false, 0);
      m.inputs.push_back(std::move(v));
    }
    for (int i = 1; i <= no; ++i) {
      const Section* s = find("Output", i);
      if (!s)
        fail(end_line_, 1, "missing section [Output" + std::to_string(i) + "] (truncated file?)");
      OutputVariable v;
      variable(*s, v, true, m.inputs.size());
      v.aggregation = agg;
      v.defuzzifier = defuzz;
      v.defuzzifier_type = "TakagiSugeno";
      m.outputs.push_back(std::move(v));
    }
    for (const auto& s : sections_) {
      if ((s.name == "Input" && (s.index < 1 || s.index > ni)) ||
          (s.name == "Output" && (s.index < 1 || s.index > no))) {
        fail(s.line, 1,
             "section [" + s.name + std::to_string(s.index) + "] beyond Num" + s.name + "s");
      }
    }
    std::map<std::string, int> names;
    for (const auto& v : m.inputs) names[v.name]++;
    for (const auto& v : m.outputs) names[v.name]++;
    for (const auto& [n, c] : names) {
      if (c > 1) fail(sys->line, 1, "duplicate variable name '" + n + "'");
    }
    bool have_rules = false;
    for (const auto& s : sections_) have_rules = have_rules || s.name == "Rules";
    for (const auto& r : rules_) rule(m, b, r.line, r.column);
    if (sys->keys.count("NumRules")) {
      const int nr = count(sys->keys.at("NumRules"), 1 << 20);
      if (nr != static_cast<int>(b.rules.size())) {
        fail(have_rules ? end_line_ : sys->keys.at("NumRules").line, 1,
             "NumRules=" + std::to_string(nr) + " but " + std::to_string(b.rules.size()) +
                 " rules found (truncated file?)");
      }
    }
    m.blocks.push_back(std::move(b));
    return m;
  }

  const Section* find(const char* name, int index) const {
    const auto it = section_index_.find(std::make_pair(std::string(name), index));
    return it == section_index_.end() ? nullptr : &sections_[it->second];
  }

  struct PendingRule {
    detail::Line line;
    int column;
  };

  const std::string& text_;
  const std::string& file_;
  std::vector<Section> sections_;
  std::map<std::pair<std::string, int>, std::size_t> section_index_;  // (name, index) -> position
  std::vector<PendingRule> rules_;
  int end_line_ = 1;
};

std::string fis_method(const std::string& fl, bool tnorm, const char* fallback) {
  if (fl.empty() || fl == "none") return fallback;
  const auto& names = tnorm ? tnorm_names() : snorm_names();
  // Prefer MATLAB's short names.
  for (const char* pref : {"min", "prod", "max", "probor", "sum"}) {
    const auto it = names.find(pref);
    if (it != names.end() && it->second == fl) return pref;
  }
  for (const auto& [k, v] : names) {
    if (v == fl) return k;
  }
  return "";
}

// Octave's trapmf needs finite a < b <= c < d, so an open shoulder is written closed one range
// width beyond the Range: the same membership everywhere inside the Range (where Octave
// evaluates, and where a locked input stays).
std::vector<double> closed_shoulders(std::vector<double> p, double min, double max) {
  const double w = max - min;
  if (p.size() != 4 || !std::isfinite(w) || !(w > 0)) return p;
  if (std::isinf(p[0]) && std::isinf(p[1]) && std::isfinite(p[2])) {
    p[1] = std::fmin(min, p[2]) - w;
    p[0] = p[1] - w;
  }
  if (std::isinf(p[2]) && std::isinf(p[3]) && std::isfinite(p[1])) {
    p[2] = std::fmax(max, p[1]) + w;
    p[3] = p[2] + w;
  }
  return p;
}

}  // namespace

Expected<Model> read_fis(const std::string& text, const std::string& file) {
  try {
    FisReader r(text, file);
    Expected<Model> out;
    out.value = r.read();
    return out;
  } catch (const ParseError& e) {
    return Expected<Model>::fail(e.d);
  }
}

Expected<std::string> write_fis(const Model& m) {
  auto bad = [](const std::string& why) {
    return Expected<std::string>::fail({{"", 0, 0}, "cannot write FIS: " + why});
  };
  auto name_ok = [](const std::string& s) { return s.find_first_of("'\r\n") == std::string::npos; };
  if (!name_ok(m.name)) return bad("the engine name contains a quote or a line break");
  // One rule block (several only if they share their methods).
  std::string conj = "Minimum", disj = "none", imp = "none";
  bool first = true;
  std::size_t num_rules = 0;
  for (const auto& b : m.blocks) {
    num_rules += b.rules.size();
    const std::string c = b.conjunction == "none" ? std::string() : b.conjunction;
    if (first) {
      if (!c.empty()) conj = c;
      disj = b.disjunction;
      imp = b.implication;
      first = false;
    } else if ((!c.empty() && c != conj) || b.disjunction != disj || b.implication != imp) {
      return bad("rule blocks with different methods (FIS has one rule base)");
    }
  }
  if (m.outputs.empty()) return bad("a FIS needs at least one output");
  const Defuzzifier d = m.outputs[0].defuzzifier;
  const std::string agg = m.outputs[0].aggregation;
  for (const auto& o : m.outputs) {
    if (o.defuzzifier != d) return bad("outputs with different defuzzifiers (FIS has one)");
    if (o.aggregation != agg) return bad("outputs with different aggregations (FIS has one)");
  }
  const std::string and_m = fis_method(conj, true, "min");
  const std::string or_m = fis_method(disj, false, "max");
  const std::string imp_m = fis_method(imp, true, "prod");
  const std::string agg_m = agg == "none" ? "sum" : fis_method(agg, false, "sum");
  if (and_m.empty() || or_m.empty() || imp_m.empty() || agg_m.empty()) {
    return bad("a norm without an Octave name");
  }
  std::ostringstream o;
  auto vec = [](const std::vector<double>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string x = format_number(v[i]);
      s += (i ? " " : "") + (x == "inf"    ? std::string("Inf")
                             : x == "-inf" ? "-Inf"
                             : x == "nan"  ? "NaN"
                                           : x);
    }
    return s + "]";
  };
  o << "[System]\nName='" << m.name
    << "'\nType='sugeno'\nVersion=2.0\nNumInputs=" << m.inputs.size()
    << "\nNumOutputs=" << m.outputs.size() << "\nNumRules=" << num_rules << "\nAndMethod='" << and_m
    << "'\nOrMethod='" << or_m << "'\nImpMethod='" << imp_m << "'\nAggMethod='" << agg_m
    << "'\nDefuzzMethod='" << (d == Defuzzifier::WeightedSum ? "wtsum" : "wtaver") << "'\n";
  for (std::size_t i = 0; i < m.inputs.size(); ++i) {
    const auto& v = m.inputs[i];
    if (!name_ok(v.name)) return bad("variable name '" + v.name + "' contains a quote");
    o << "\n[Input" << i + 1 << "]\nName='" << v.name << "'\nRange=" << vec({v.min, v.max}) << "\n";
    // fuzzylite's extension keys, only when needed (Octave's readfis does not know them).
    if (v.lock_range) o << "LockRange=1\n";
    o << "NumMFs=" << v.terms.size() << "\n";
    for (std::size_t k = 0; k < v.terms.size(); ++k) {
      const Term& t = v.terms[k];
      if (!name_ok(t.name)) return bad("term name '" + t.name + "' contains a quote");
      if (t.height && *t.height != 1.0) {
        return bad("term '" + t.name + "' has height " + format_number(*t.height) +
                   " (FIS MFs have none)");
      }
      const auto& p = t.params;
      std::string type;
      std::vector<double> q = p;
      switch (t.kind) {
        case TermKind::Triangle: type = "trimf"; break;
        case TermKind::Trapezoid:
          type = "trapmf";
          q = closed_shoulders(p, v.min, v.max);
          break;
        case TermKind::Rectangle: type = "rectmf"; break;
        case TermKind::Gaussian:
          type = "gaussmf";
          q = {p[1], p[0]};
          break;
        case TermKind::Bell:
          type = "gbellmf";
          q = {p[1], p[2], p[0]};
          break;
        case TermKind::Sigmoid:
          type = "sigmf";
          q = {p[1], p[0]};
          break;
        case TermKind::SShape: type = "smf"; break;
        case TermKind::ZShape: type = "zmf"; break;
        case TermKind::PiShape: type = "pimf"; break;
        case TermKind::Ramp: type = "rampmf"; break;
        case TermKind::Constant:
        case TermKind::Linear: return bad("output term on input '" + v.name + "'");
      }
      o << "MF" << k + 1 << "='" << t.name << "':'" << type << "'," << vec(q) << "\n";
    }
  }
  for (std::size_t i = 0; i < m.outputs.size(); ++i) {
    const auto& v = m.outputs[i];
    if (!name_ok(v.name)) return bad("variable name '" + v.name + "' contains a quote");
    o << "\n[Output" << i + 1 << "]\nName='" << v.name << "'\nRange=" << vec({v.min, v.max})
      << "\n";
    if (!std::isnan(v.default_value)) {
      const std::string dv = vec({v.default_value});
      o << "Default=" << dv.substr(1, dv.size() - 2) << "\n";
    }
    if (v.lock_previous) o << "LockPrevious=1\n";
    if (v.lock_range) o << "LockRange=1\n";
    o << "NumMFs=" << v.terms.size() << "\n";
    for (std::size_t k = 0; k < v.terms.size(); ++k) {
      const Term& t = v.terms[k];
      if (!name_ok(t.name)) return bad("term name '" + t.name + "' contains a quote");
      if (t.kind == TermKind::Constant) {
        o << "MF" << k + 1 << "='" << t.name << "':'constant'," << vec(t.params) << "\n";
      } else if (t.kind == TermKind::Linear) {
        std::vector<double> q = t.params;
        if (q.size() == m.inputs.size()) q.push_back(0.0);
        o << "MF" << k + 1 << "='" << t.name << "':'linear'," << vec(q) << "\n";
      } else {
        return bad("output term '" + t.name + "' is not constant or linear");
      }
    }
  }
  o << "\n[Rules]\n";
  for (const auto& b : m.blocks) {
    for (const auto& r : b.rules) {
      std::vector<long> ante(m.inputs.size(), 0), cons(m.outputs.size(), 0);
      bool has_condition = false;
      for (const auto& p : r.antecedent) {
        if (p.input >= ante.size()) return bad("rule names a missing input");
        if (p.any) continue;  // "any" = don't care
        if (ante[p.input] != 0) {
          return bad("a rule with two conditions on input '" + m.inputs[p.input].name + "'");
        }
        const long k = static_cast<long>(p.term) + 1;
        ante[p.input] = p.negated ? -k : k;
        has_condition = true;
      }
      if (!has_condition) return bad("a rule whose conditions are all 'any'");
      for (const auto& c : r.consequent) {
        if (c.output >= cons.size()) return bad("rule names a missing output");
        if (cons[c.output] != 0) {
          return bad("a rule concluding twice on output '" + m.outputs[c.output].name + "'");
        }
        cons[c.output] = static_cast<long>(c.term) + 1;
      }
      for (std::size_t i = 0; i < ante.size(); ++i) o << (i ? " " : "") << ante[i];
      o << ",";
      for (long c : cons) o << " " << c;
      o << " (" << format_number(r.effective_weight()) << ") : 1\n";
    }
  }
  Expected<std::string> out;
  out.value = o.str();
  return out;
}

}  // namespace bicopter::interop
