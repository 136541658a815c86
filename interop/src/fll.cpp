// fll.cpp — FLL reader and writer (fuzzylite 6.0's FuzzyLite Language; interop/README.md).
#include "bicopter/interop/fll.hpp"

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "convert.hpp"
#include "text.hpp"

namespace bicopter::interop {

namespace {

using detail::Token;

const char* const kTNorms[] = {"Minimum",         "AlgebraicProduct", "BoundedDifference",
                               "DrasticProduct",  "EinsteinProduct",  "HamacherProduct",
                               "NilpotentMinimum"};
const char* const kSNorms[] = {"Maximum",          "AlgebraicSum",  "BoundedSum",
                               "DrasticSum",       "EinsteinSum",   "HamacherSum",
                               "NilpotentMaximum", "NormalizedSum", "UnboundedSum"};
const char* const kUnsupportedTerms[] = {"Discrete",          "Cosine",         "Spike",
                                         "Concave",           "Binary",         "GaussianProduct",
                                         "SigmoidDifference", "SigmoidProduct", "Function"};
const char* const kMamdaniDefuzzifiers[] = {"Centroid", "Bisector", "MeanOfMaximum",
                                            "SmallestOfMaximum", "LargestOfMaximum"};
const char* const kActivations[] = {"Proportional", "First",  "Last",
                                    "Highest",      "Lowest", "Threshold"};

template <std::size_t N>
bool one_of(const std::string& s, const char* const (&list)[N]) {
  for (const char* x : list) {
    if (s == x) return true;
  }
  return false;
}

struct ParseError {
  Diagnostic d;
};

struct PendingRule {
  std::string text;
  int line, column;
  std::size_t block;
};

struct PendingLinear {
  std::size_t output, term;
  int line, column;
};

class FllReader {
 public:
  FllReader(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  Model read() {
    if (auto bad = detail::check_text(text_, file_)) throw ParseError{*bad};
    const auto lines = detail::split_lines(text_);
    for (const auto& l : lines) line(l);
    if (!have_engine_)
      fail(static_cast<int>(lines.size()) + 1, 1,
           "missing 'Engine: <name>' (empty or truncated file?)");
    for (const auto& p : linears_) check_linear(p);
    if (!rules_.empty()) index_names();
    for (const auto& r : rules_) parse_rule(r);
    return std::move(m_);
  }

 private:
  enum class Section { None, Engine, Input, Output, Block };

  [[noreturn]] void fail(int line, int column, const std::string& message) const {
    throw ParseError{Diagnostic{{file_, line, column}, message}};
  }

  void line(const detail::Line& l) {
    std::string s = l.text;
    const auto hash = s.find('#');
    if (hash != std::string::npos) s.erase(hash);
    if (detail::trim(s).empty()) return;
    const auto colon = s.find(':');
    const int key_col = detail::column_of_first(s);
    if (colon == std::string::npos) {
      fail(l.number, key_col, "expected 'key: value', found '" + detail::trim(s) + "'");
    }
    const std::string key = detail::trim(s.substr(0, colon));
    const std::string value = detail::trim(s.substr(colon + 1));
    const int value_col = detail::column_of_first(s, colon + 1);
    line_ = l.number;
    key_col_ = key_col;
    value_col_ = value_col;
    raw_value_ = s.substr(colon + 1);
    raw_value_offset_ = static_cast<int>(colon + 2);
    handle(key, value);
  }

  void once(const std::string& key) {
    if (!seen_.insert(key).second) fail(line_, key_col_, "duplicate key '" + key + "'");
  }

  std::string name_value(const std::string& value, const char* what) {
    const auto toks = detail::tokenize(value);
    if (toks.size() != 1) {
      fail(line_, value_col_, std::string("expected one ") + what + " name without spaces");
    }
    if (detail::is_reserved_word(value)) {
      fail(line_, value_col_, std::string(what) + " name '" + value + "' is a rule keyword");
    }
    if (value.find_first_of("()") != std::string::npos) {
      fail(line_, value_col_,
           std::string(what) + " name '" + value +
               "' contains a parenthesis (rules could not name it)");
    }
    return value;
  }

  void check_unique_variable(const std::string& name) {
    if (!variables_.insert(name).second) {
      fail(line_, value_col_, "duplicate variable name '" + name + "'");
    }
  }

  void handle(const std::string& key, const std::string& value) {
    if (key == "Engine") {
      if (have_engine_) fail(line_, key_col_, "duplicate key 'Engine'");
      if (section_ != Section::None) fail(line_, key_col_, "'Engine' must come first");
      have_engine_ = true;
      m_.name = value;
      section_ = Section::Engine;
      seen_.clear();
      return;
    }
    if (!have_engine_) fail(line_, key_col_, "expected 'Engine: <name>' before '" + key + "'");
    if (key == "InputVariable") {
      const std::string name = name_value(value, "variable");
      check_unique_variable(name);
      m_.inputs.push_back({});
      m_.inputs.back().name = name;
      section_ = Section::Input;
      seen_.clear();
      term_names_.clear();
      return;
    }
    if (key == "OutputVariable") {
      const std::string name = name_value(value, "variable");
      check_unique_variable(name);
      m_.outputs.push_back({});
      m_.outputs.back().name = name;
      section_ = Section::Output;
      seen_.clear();
      term_names_.clear();
      return;
    }
    if (key == "RuleBlock") {
      m_.blocks.push_back({});
      m_.blocks.back().name = value;
      section_ = Section::Block;
      seen_.clear();
      return;
    }
    switch (section_) {
      case Section::None: break;
      case Section::Engine:
        if (key == "description") {
          once(key);
          m_.description = value;
          return;
        }
        fail(line_, key_col_,
             "unknown key '" + key +
                 "' (expected description, InputVariable, "
                 "OutputVariable or RuleBlock)");
      case Section::Input: input_key(m_.inputs.back(), key, value); return;
      case Section::Output: output_key(m_.outputs.back(), key, value); return;
      case Section::Block: block_key(m_.blocks.back(), key, value); return;
    }
  }

  bool boolean(const std::string& value) {
    if (value == "true") return true;
    if (value == "false") return false;
    fail(line_, value_col_, "expected 'true' or 'false', found '" + value + "'");
  }

  double number(const Token& t) {
    double v = 0;
    if (!parse_number(t.text, v)) fail(line_, t.column, "invalid number '" + t.text + "'");
    return v;
  }

  std::vector<Token> value_tokens() { return detail::tokenize(raw_value_, raw_value_offset_); }

  template <typename V>
  void range(V& v) {
    const auto toks = value_tokens();
    if (toks.size() != 2) {
      fail(line_, value_col_,
           "range needs 2 numbers (min max), found " + std::to_string(toks.size()));
    }
    const double lo = number(toks[0]), hi = number(toks[1]);
    if (std::isnan(lo) || std::isnan(hi)) fail(line_, value_col_, "range must not be nan");
    if (lo > hi) fail(line_, value_col_, "range minimum is greater than its maximum");
    v.min = lo;
    v.max = hi;
  }

  void enabled(const std::string& value) {
    if (!boolean(value)) {
      fail(line_, value_col_,
           "unsupported feature: disabled variables and rule blocks "
           "('enabled: false')");
    }
  }

  template <typename V>
  bool common_key(V& v, const std::string& key, const std::string& value, bool output) {
    if (key == "description") {
      once(key);
      v.description = value;
    } else if (key == "enabled") {
      once(key);
      enabled(value);
    } else if (key == "range") {
      once(key);
      range(v);
    } else if (key == "lock-range") {
      once(key);
      v.lock_range = boolean(value);
    } else if (key == "term") {
      term(v.terms, output);
    } else {
      return false;
    }
    return true;
  }

  void term(std::vector<Term>& terms, bool output) {
    const auto toks = value_tokens();
    if (toks.empty()) fail(line_, value_col_, "term needs a name and a class");
    if (toks.size() < 2)
      fail(line_, toks[0].column + static_cast<int>(toks[0].text.size()),
           "term '" + toks[0].text + "' needs a class");
    Term t;
    t.name = toks[0].text;
    if (detail::is_reserved_word(t.name)) {
      fail(line_, toks[0].column, "term name '" + t.name + "' is a rule keyword");
    }
    if (t.name.find_first_of("()") != std::string::npos) {
      fail(line_, toks[0].column,
           "term name '" + t.name + "' contains a parenthesis (rules could not name it)");
    }
    if (!term_names_.insert(t.name).second) {
      fail(line_, toks[0].column, "duplicate term name '" + t.name + "'");
    }
    const std::string& cls = toks[1].text;
    static const std::map<std::string, TermKind> kinds = {
        {"Triangle", TermKind::Triangle},   {"Trapezoid", TermKind::Trapezoid},
        {"Rectangle", TermKind::Rectangle}, {"Gaussian", TermKind::Gaussian},
        {"Bell", TermKind::Bell},           {"Sigmoid", TermKind::Sigmoid},
        {"SShape", TermKind::SShape},       {"ZShape", TermKind::ZShape},
        {"PiShape", TermKind::PiShape},     {"Ramp", TermKind::Ramp},
        {"Constant", TermKind::Constant},   {"Linear", TermKind::Linear}};
    const auto it = kinds.find(cls);
    if (it == kinds.end()) {
      if (one_of(cls, kUnsupportedTerms)) {
        fail(line_, toks[1].column,
             "unsupported feature: term class '" + cls +
                 "' (the tsk engine has Triangle, Trapezoid, Rectangle, "
                 "Gaussian, Bell, Sigmoid, SShape, ZShape, PiShape, Ramp, "
                 "Constant, Linear)");
      }
      fail(line_, toks[1].column, "unknown term class '" + cls + "'");
    }
    t.kind = it->second;
    if (output && !is_output_kind(t.kind)) {
      fail(line_, toks[1].column,
           "unsupported feature: " + cls +
               " term on an output variable "
               "(Mamdani outputs; Takagi-Sugeno outputs are Constant or Linear)");
    }
    if (!output && is_output_kind(t.kind)) {
      fail(line_, toks[1].column, cls + " term on an input variable");
    }
    for (std::size_t i = 2; i < toks.size(); ++i) t.params.push_back(number(toks[i]));
    const int n = parameter_count(t.kind);
    const int given = static_cast<int>(t.params.size());
    const int end_col = toks.back().column + static_cast<int>(toks.back().text.size());
    if (t.kind == TermKind::Linear) {
      linears_.push_back({m_.outputs.size() - 1, terms.size(), line_, toks[1].column});
    } else if (t.kind == TermKind::Constant) {
      if (given != 1) {
        fail(line_, given > 1 ? toks[3].column : end_col,
             "Constant takes 1 parameter, found " + std::to_string(given));
      }
    } else {
      if (given != n && given != n + 1) {
        fail(line_, given > n + 1 ? toks[static_cast<std::size_t>(n) + 3].column : end_col,
             cls + " takes " + std::to_string(n) + " parameters (and an optional height), found " +
                 std::to_string(given));
      }
      if (given == n + 1) {
        t.height = t.params.back();
        t.params.pop_back();
      }
    }
    const std::string why = detail::check_term(t);
    if (!why.empty()) fail(line_, toks[1].column, "term '" + t.name + "': " + why);
    terms.push_back(std::move(t));
  }

  void input_key(InputVariable& v, const std::string& key, const std::string& value) {
    if (common_key(v, key, value, false)) return;
    static const std::set<std::string> output_keys = {"aggregation", "accumulation",  "defuzzifier",
                                                      "default",     "lock-previous", "lock-valid"};
    if (output_keys.count(key)) {
      fail(line_, key_col_, "key '" + key + "' is only valid in an OutputVariable");
    }
    fail(line_, key_col_, "unknown key '" + key + "' in InputVariable");
  }

  void output_key(OutputVariable& v, const std::string& key, const std::string& value) {
    if (common_key(v, key, value, true)) return;
    if (key == "aggregation" || key == "accumulation") {
      once("aggregation");
      if (value != "none" && !one_of(value, kSNorms)) {
        fail(line_, value_col_, "unknown aggregation '" + value + "' (expected none or an SNorm)");
      }
      v.aggregation = value;
    } else if (key == "defuzzifier") {
      once(key);
      const auto toks = value_tokens();
      if (toks.empty()) fail(line_, value_col_, "defuzzifier needs a class");
      const std::string& cls = toks[0].text;
      if (cls == "WeightedAverage" || cls == "WeightedSum") {
        v.defuzzifier =
            cls == "WeightedSum" ? Defuzzifier::WeightedSum : Defuzzifier::WeightedAverage;
        v.defuzzifier_type = "Automatic";
        if (toks.size() > 2) fail(line_, toks[2].column, "unexpected '" + toks[2].text + "'");
        if (toks.size() == 2) {
          const std::string& type = toks[1].text;
          if (type == "Tsukamoto") {
            fail(line_, toks[1].column, "unsupported feature: Tsukamoto defuzzification");
          }
          if (type != "TakagiSugeno" && type != "Automatic") {
            fail(line_, toks[1].column,
                 "unknown weighted defuzzifier type '" + type +
                     "' (expected TakagiSugeno, Automatic or Tsukamoto)");
          }
          v.defuzzifier_type = type;
        }
      } else if (one_of(cls, kMamdaniDefuzzifiers)) {
        fail(line_, toks[0].column,
             "unsupported feature: defuzzifier '" + cls +
                 "' (Mamdani systems are not supported by the tsk engine)");
      } else {
        fail(line_, toks[0].column, "unknown defuzzifier '" + cls + "'");
      }
    } else if (key == "default") {
      once(key);
      const auto toks = value_tokens();
      if (toks.size() != 1) fail(line_, value_col_, "default needs one number");
      v.default_value = number(toks[0]);
    } else if (key == "lock-previous" || key == "lock-valid") {
      once("lock-previous");
      v.lock_previous = boolean(value);
    } else {
      fail(line_, key_col_, "unknown key '" + key + "' in OutputVariable");
    }
  }

  void norm(std::string& out, const std::string& value, bool tnorm, const char* what) {
    if (value == "none" || (tnorm ? one_of(value, kTNorms) : one_of(value, kSNorms))) {
      out = value;
      return;
    }
    fail(line_, value_col_,
         std::string("unknown ") + what + " '" + value + "' (expected none or a" +
             (tnorm ? " TNorm" : "n SNorm") + ")");
  }

  void block_key(RuleBlock& b, const std::string& key, const std::string& value) {
    if (key == "description") {
      once(key);
      b.description = value;
    } else if (key == "enabled") {
      once(key);
      enabled(value);
    } else if (key == "conjunction") {
      once(key);
      norm(b.conjunction, value, true, "conjunction");
      if (b.conjunction != "none" && b.conjunction != "Minimum" &&
          b.conjunction != "AlgebraicProduct") {
        fail(line_, value_col_,
             "unsupported feature: conjunction '" + value +
                 "' (the tsk engine has Minimum and AlgebraicProduct)");
      }
    } else if (key == "disjunction") {
      once(key);
      norm(b.disjunction, value, false, "disjunction");
    } else if (key == "implication") {
      once(key);
      norm(b.implication, value, true, "implication");
    } else if (key == "activation") {
      once(key);
      const auto toks = value_tokens();
      if (toks.empty()) fail(line_, value_col_, "activation needs a class");
      if (toks[0].text == "General") {
        if (toks.size() > 1) fail(line_, toks[1].column, "General activation takes no parameters");
        b.activation = "General";
      } else if (one_of(toks[0].text, kActivations)) {
        fail(line_, toks[0].column,
             "unsupported feature: activation '" + toks[0].text + "' (only General)");
      } else {
        fail(line_, toks[0].column, "unknown activation '" + toks[0].text + "'");
      }
    } else if (key == "rule") {
      rules_.push_back({raw_value_, line_, raw_value_offset_, m_.blocks.size() - 1});
      m_.blocks.back().rules.emplace_back();
    } else {
      fail(line_, key_col_, "unknown key '" + key + "' in RuleBlock");
    }
  }

  void check_linear(const PendingLinear& p) {
    const Term& t = m_.outputs[p.output].terms[p.term];
    const std::size_t n = m_.inputs.size();
    if (t.params.size() != n && t.params.size() != n + 1) {
      fail(p.line, p.column,
           "Linear term '" + t.name + "' takes " + std::to_string(n) +
               " coefficients (one per input) and an optional constant, found " +
               std::to_string(t.params.size()) + " numbers");
    }
  }

  // ---- rules ------------------------------------------------------------------------------

  // Rules name variables and terms; hashed indexes keep each lookup O(1) on average, so a file
  // with n terms and m rules reads in O(n + m) rather than O(n m).
  using NameIndex = std::unordered_map<std::string, std::size_t>;

  template <typename Named>
  static NameIndex index_by_name(const std::vector<Named>& items) {
    NameIndex index;
    index.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) index.emplace(items[i].name, i);
    return index;
  }
  static std::size_t index_of(const NameIndex& index, const std::string& name,
                              std::size_t missing) {
    const auto it = index.find(name);
    return it == index.end() ? missing : it->second;
  }
  void index_names() {
    inputs_ = index_by_name(m_.inputs);
    outputs_ = index_by_name(m_.outputs);
    for (const auto& v : m_.inputs) input_terms_.push_back(index_by_name(v.terms));
    for (const auto& v : m_.outputs) output_terms_.push_back(index_by_name(v.terms));
  }

  struct RuleParser {
    const FllReader& r;
    const Model& m;
    std::vector<Token> toks;
    std::size_t pos = 0;
    int line;
    int end_column;

    [[noreturn]] void fail_at(std::size_t i, const std::string& msg) const {
      r.fail(line, i < toks.size() ? toks[i].column : end_column, msg);
    }
    bool at(const char* s) const { return pos < toks.size() && toks[pos].text == s; }
    const Token& next(const char* expected) {
      if (pos >= toks.size())
        fail_at(pos, std::string("unexpected end of rule, expected ") + expected);
      return toks[pos++];
    }

    // and-expression of propositions, possibly parenthesised; "or" is rejected.
    void expression(std::vector<Proposition>& out, int depth) {
      primary(out, depth);
      while (pos < toks.size()) {
        if (at("and")) {
          ++pos;
          primary(out, depth);
        } else if (at("or")) {
          fail_at(pos,
                  "unsupported feature: disjunction 'or' in rules (the tsk engine has "
                  "conjunctions only)");
        } else {
          break;
        }
      }
    }

    void primary(std::vector<Proposition>& out, int depth) {
      if (at("(")) {
        if (depth > 64) fail_at(pos, "parentheses nested too deeply");
        ++pos;
        expression(out, depth + 1);
        if (!at(")")) fail_at(pos, "expected ')'");
        ++pos;
        return;
      }
      const std::size_t vi = pos;
      const Token& var = next("a variable");
      const std::size_t input = index_of(r.inputs_, var.text, m.inputs.size());
      if (input == m.inputs.size()) {
        if (r.outputs_.count(var.text) != 0) {
          fail_at(vi, "unsupported feature: output variable '" + var.text +
                          "' in an antecedent (chained engines)");
        }
        fail_at(vi, "undefined input variable '" + var.text + "'");
      }
      if (!at("is")) fail_at(pos, "expected 'is' after '" + var.text + "'");
      ++pos;
      Proposition p;
      p.input = input;
      if (at("any")) {
        ++pos;
        p.any = true;
        out.push_back(p);
        return;
      }
      if (at("not")) {
        ++pos;
        p.negated = true;
      }
      hedge_check();
      const std::size_t ti = pos;
      const Token& term = next("a term");
      const std::size_t missing = m.inputs[input].terms.size();
      p.term = index_of(r.input_terms_[input], term.text, missing);
      if (p.term == missing) {
        fail_at(ti, "undefined term '" + term.text + "' of variable '" + var.text + "'");
      }
      out.push_back(p);
    }

    void hedge_check() {
      if (at("not")) fail_at(pos, "unsupported feature: repeated hedge 'not'");
      if (at("any")) fail_at(pos, "unsupported feature: hedge 'any' after 'not'");
      for (const char* h : {"very", "somewhat", "extremely", "seldom"}) {
        if (at(h)) {
          fail_at(pos, std::string("unsupported feature: hedge '") + h +
                           "' (the tsk engine has 'not' and 'any' only)");
        }
      }
    }
  };

  void parse_rule(const PendingRule& pr) {
    // Parentheses are tokens of their own.
    std::string spaced;
    std::vector<int> map;  // column of each character of `spaced` in the line
    for (std::size_t i = 0; i < pr.text.size(); ++i) {
      const char c = pr.text[i];
      const int col = pr.column + static_cast<int>(i);
      if (c == '(' || c == ')') {
        spaced += ' ';
        map.push_back(col);
        spaced += c;
        map.push_back(col);
        spaced += ' ';
        map.push_back(col);
      } else {
        spaced += c;
        map.push_back(col);
      }
    }
    RuleParser p{*this, m_,      detail::tokenize(spaced, 0),
                 0,     pr.line, pr.column + static_cast<int>(pr.text.size())};
    for (auto& t : p.toks) t.column = map[static_cast<std::size_t>(t.column)];
    Rule rule;
    if (p.toks.empty()) p.fail_at(0, "empty rule");
    if (!p.at("if")) p.fail_at(0, "a rule starts with 'if'");
    ++p.pos;
    p.expression(rule.antecedent, 0);
    if (!p.at("then")) {
      p.fail_at(p.pos, p.pos < p.toks.size()
                           ? "expected 'then', 'and' or 'or', found '" + p.toks[p.pos].text + "'"
                           : std::string("unexpected end of rule, expected 'then'"));
    }
    ++p.pos;
    for (;;) {
      const std::size_t vi = p.pos;
      const Token& var = p.next("an output variable");
      const std::size_t output = index_of(outputs_, var.text, m_.outputs.size());
      if (output == m_.outputs.size()) {
        if (inputs_.count(var.text) != 0) {
          p.fail_at(vi, "input variable '" + var.text + "' in a consequent");
        }
        p.fail_at(vi, "undefined output variable '" + var.text + "'");
      }
      if (!p.at("is")) p.fail_at(p.pos, "expected 'is' after '" + var.text + "'");
      ++p.pos;
      for (const char* h : {"not", "very", "somewhat", "extremely", "seldom", "any"}) {
        if (p.at(h)) {
          p.fail_at(p.pos, std::string("unsupported feature: hedge '") + h + "' in a consequent");
        }
      }
      const std::size_t ti = p.pos;
      const Token& term = p.next("a term");
      const std::size_t missing = m_.outputs[output].terms.size();
      Conclusion c{output, index_of(output_terms_[output], term.text, missing)};
      if (c.term == missing) {
        p.fail_at(ti, "undefined term '" + term.text + "' of variable '" + var.text + "'");
      }
      rule.consequent.push_back(c);
      if (p.at("and")) {
        ++p.pos;
        continue;
      }
      break;
    }
    if (p.at("with")) {
      ++p.pos;
      const std::size_t wi = p.pos;
      const Token& w = p.next("a weight");
      double v = 0;
      if (!parse_number(w.text, v)) p.fail_at(wi, "invalid number '" + w.text + "'");
      if (!(v >= 0 && v <= 1)) {
        p.fail_at(wi, "rule weight must be in [0, 1] (the tsk engine's range), found " + w.text);
      }
      rule.weight = v;
    }
    if (p.pos < p.toks.size()) p.fail_at(p.pos, "unexpected '" + p.toks[p.pos].text + "'");
    const RuleBlock& b = m_.blocks[pr.block];
    if (rule.antecedent.size() > 1 && b.conjunction == "none") {
      p.fail_at(1, "rule uses 'and' but its rule block has 'conjunction: none'");
    }
    // Store in place (blocks hold a placeholder per rule line, in order).
    auto& slot = m_.blocks[pr.block].rules[rule_index_[pr.block]++];
    slot = std::move(rule);
  }

  const std::string& text_;
  const std::string& file_;
  Model m_;
  Section section_ = Section::None;
  bool have_engine_ = false;
  std::set<std::string> seen_, variables_;
  std::unordered_set<std::string> term_names_;  // of the variable being read
  NameIndex inputs_, outputs_;
  std::vector<NameIndex> input_terms_, output_terms_;
  int line_ = 0, key_col_ = 0, value_col_ = 0, raw_value_offset_ = 0;
  std::string raw_value_;
  std::vector<PendingRule> rules_;
  std::vector<PendingLinear> linears_;
  std::map<std::size_t, std::size_t> rule_index_;
};

std::string norm_or_none(const std::string& s) { return s.empty() ? "none" : s; }

}  // namespace

Expected<Model> read_fll(const std::string& text, const std::string& file) {
  try {
    FllReader r(text, file);
    Expected<Model> out;
    out.value = r.read();
    return out;
  } catch (const ParseError& e) {
    return Expected<Model>::fail(e.d);
  }
}

namespace {
bool fll_name_ok(const std::string& s) {
  return !s.empty() && s.find_first_of(" \t\r\n#()") == std::string::npos &&
         !detail::is_reserved_word(s);
}
bool fll_text_ok(const std::string& s) { return s.find_first_of("\r\n#") == std::string::npos; }
}  // namespace

Expected<std::string> write_fll(const Model& m) {
  auto bad = [](const std::string& what) {
    return Expected<std::string>::fail({{"", 0, 0}, "cannot write FLL: " + what});
  };
  if (!fll_text_ok(m.name) || !fll_text_ok(m.description)) {
    return bad("engine name or description contains '#' or a line break");
  }
  std::ostringstream o;
  o << "Engine: " << detail::trim(m.name) << "\n";
  if (!detail::trim(m.description).empty())
    o << "description: " << detail::trim(m.description) << "\n";
  auto terms = [&](const std::vector<Term>& ts) -> std::string {
    std::string s;
    for (const auto& t : ts) {
      if (!fll_name_ok(t.name)) return "\x01" + t.name;
      s += "  term: " + t.name + " " + to_string(t.kind);
      for (double p : t.params) s += " " + format_number(p);
      if (t.height) s += " " + format_number(*t.height);
      s += "\n";
    }
    return s;
  };
  for (const auto& v : m.inputs) {
    if (!fll_name_ok(v.name)) return bad("variable name '" + v.name + "' is not an FLL name");
    if (!fll_text_ok(v.description)) return bad("description of '" + v.name + "'");
    o << "InputVariable: " << v.name << "\n";
    if (!detail::trim(v.description).empty())
      o << "  description: " << detail::trim(v.description) << "\n";
    o << "  enabled: true\n";
    o << "  range: " << format_number(v.min) << " " << format_number(v.max) << "\n";
    o << "  lock-range: " << (v.lock_range ? "true" : "false") << "\n";
    const std::string ts = terms(v.terms);
    if (!ts.empty() && ts[0] == '\x01')
      return bad("term name '" + ts.substr(1) + "' is not an FLL name");
    o << ts;
  }
  for (const auto& v : m.outputs) {
    if (!fll_name_ok(v.name)) return bad("variable name '" + v.name + "' is not an FLL name");
    if (!fll_text_ok(v.description)) return bad("description of '" + v.name + "'");
    o << "OutputVariable: " << v.name << "\n";
    if (!detail::trim(v.description).empty())
      o << "  description: " << detail::trim(v.description) << "\n";
    o << "  enabled: true\n";
    o << "  range: " << format_number(v.min) << " " << format_number(v.max) << "\n";
    o << "  lock-range: " << (v.lock_range ? "true" : "false") << "\n";
    o << "  aggregation: " << norm_or_none(v.aggregation) << "\n";
    o << "  defuzzifier: "
      << (v.defuzzifier == Defuzzifier::WeightedSum ? "WeightedSum" : "WeightedAverage") << " "
      << (v.defuzzifier_type.empty() ? "TakagiSugeno" : v.defuzzifier_type) << "\n";
    o << "  default: " << format_number(v.default_value) << "\n";
    o << "  lock-previous: " << (v.lock_previous ? "true" : "false") << "\n";
    const std::string ts = terms(v.terms);
    if (!ts.empty() && ts[0] == '\x01')
      return bad("term name '" + ts.substr(1) + "' is not an FLL name");
    o << ts;
  }
  for (const auto& b : m.blocks) {
    if (!fll_text_ok(b.name) || !fll_text_ok(b.description)) return bad("rule block name");
    o << "RuleBlock: " << detail::trim(b.name) << "\n";
    if (!detail::trim(b.description).empty())
      o << "  description: " << detail::trim(b.description) << "\n";
    o << "  enabled: true\n";
    o << "  conjunction: " << norm_or_none(b.conjunction) << "\n";
    o << "  disjunction: " << norm_or_none(b.disjunction) << "\n";
    o << "  implication: " << norm_or_none(b.implication) << "\n";
    o << "  activation: " << (b.activation.empty() ? "General" : b.activation) << "\n";
    for (const auto& r : b.rules) {
      o << "  rule: if";
      for (std::size_t i = 0; i < r.antecedent.size(); ++i) {
        const auto& p = r.antecedent[i];
        if (p.input >= m.inputs.size()) return bad("rule names a missing input");
        const auto& in = m.inputs[p.input];
        o << (i ? " and " : " ") << in.name << " is ";
        if (p.any) {
          o << "any";
          continue;
        }
        if (p.term >= in.terms.size()) return bad("rule names a missing term");
        o << (p.negated ? "not " : "") << in.terms[p.term].name;
      }
      o << " then";
      for (std::size_t i = 0; i < r.consequent.size(); ++i) {
        const auto& c = r.consequent[i];
        if (c.output >= m.outputs.size() || c.term >= m.outputs[c.output].terms.size()) {
          return bad("rule names a missing output term");
        }
        o << (i ? " and " : " ") << m.outputs[c.output].name << " is "
          << m.outputs[c.output].terms[c.term].name;
      }
      if (r.weight) o << " with " << format_number(*r.weight);
      o << "\n";
    }
  }
  Expected<std::string> out;
  out.value = o.str();
  return out;
}

}  // namespace bicopter::interop
