// Conformance with GNU Octave's fuzzy-logic-toolkit: its Sugeno .fis examples (and our rig.fis)
// evaluated here and by Octave's evalfis in one Octave process, within 1e-9.
//
// Known differences (interop/README.md, Octave's fuzzy-logic-toolkit) and the choices made here:
//  * AggMethod: the toolkit merges fired rules whose consequents have EQUAL values with
//    AggMethod (e.g. max) before wtaver; fuzzylite 6.0 sums every fired rule. We follow
//    fuzzylite (AggMethod is kept for round trips only). The test compares each file twice:
//    with AggMethod='sum' (same semantics: must agree within 1e-9), and as shipped, where the
//    difference is named and shown to occur exactly for the files with shared consequents.
//  * Firing threshold: fuzzylite (and our eval) drop rules of degree <= 1e-6; Octave fires
//    every rule. The Octave comparison evaluates with threshold 0.
//  * Octave cannot evaluate points where no rule fires or outside Range: points are inside.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <map>

#include "bicopter/interop/evaluate.hpp"
#include "bicopter/interop/fis.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace interop_test;
using namespace bicopter::interop;

namespace {

const std::string kToolkit = OCTAVE_FLT_DIR;
const std::string kOctave = OCTAVE_EXE;

const std::map<std::string, std::string> kExcluded = {
    {"sugeno_tip_calculator", "einstein_product"},  // also hedges in rules (1.3, 1.2, ...)
    {"investment_portfolio", "Mamdani"},
    {"mamdani_tip_calculator", "Mamdani"},
};

struct Case {
  std::string name, path;
  Model model;
  std::vector<std::vector<double>> points;
};

std::vector<std::vector<double>> points_for(const Model& m) {
  // A grid strictly inside each Range (Octave rejects points outside): 41 values for one
  // input, 9 per input otherwise.
  const int n = m.inputs.size() == 1 ? 41 : 9;
  std::vector<std::vector<double>> pts{{}};
  for (const auto& in : m.inputs) {
    std::vector<std::vector<double>> next;
    for (const auto& p : pts) {
      for (int k = 0; k < n; ++k) {
        auto q = p;
        q.push_back(in.min + (in.max - in.min) * (0.013 + 0.974 * k / (n - 1.0)));
        next.push_back(q);
      }
    }
    pts = next;
  }
  return pts;
}

std::string matrix(const std::vector<std::vector<double>>& pts) {
  std::string s = "[";
  char buf[64];
  for (const auto& p : pts) {
    for (double x : p) {
      std::snprintf(buf, sizeof buf, "%.17g ", x);
      s += buf;
    }
    s += ";";
  }
  return s + "]";
}

}  // namespace

TEST(OctaveConformance, SugenoExamplesAgreeWithEvalfis) {
  ASSERT_FALSE(kOctave.empty())
      << "octave not found: install octave and octave-fuzzy-logic-toolkit";
  ASSERT_TRUE(fs::exists(kToolkit)) << kToolkit << " missing: install octave-fuzzy-logic-toolkit";
  std::vector<Case> cases;
  std::size_t excluded = 0;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kToolkit)) {
    if (e.path().extension() == ".fis") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  files.push_back(fs::path(BICOPTER_INTEROP_DATA) / "rig.fis");
  for (const auto& f : files) {
    const std::string name = f.stem().string();
    auto m = read_fis(slurp(f.string()), f.string());
    const auto ex = kExcluded.find(name);
    if (!m) {
      ASSERT_NE(ex, kExcluded.end()) << name << ": " << m.error.format();
      EXPECT_NE(m.error.message.find(ex->second), std::string::npos) << m.error.format();
      std::cout << "  EXCLUDED " << name << ": " << m.error.format() << "\n";
      ++excluded;
      continue;
    }
    ASSERT_EQ(ex, kExcluded.end()) << name << " loads but is listed as excluded";
    Case c{name, f.string(), *m.value, {}};
    c.points = points_for(c.model);
    cases.push_back(std::move(c));
  }
  ASSERT_EQ(cases.size(), 4u);  // cubic_approximator, heart_disease_risk, linear_tip, rig
  EXPECT_EQ(excluded, kExcluded.size());

  // The 'sum' variants: the same file with AggMethod='sum'.
  const std::string dir = temp_dir("octave");
  std::string script = "pkg load fuzzy-logic-toolkit;\n";
  for (const auto& c : cases) {
    std::string text = slurp(c.path);
    const auto at = text.find("AggMethod");
    ASSERT_NE(at, std::string::npos);
    const auto end = text.find('\n', at);
    text.replace(at, end - at, "AggMethod='sum'");
    const std::string sum_path = dir + "/" + c.name + "_sum.fis";
    std::ofstream(sum_path) << text;
    for (const std::string& p : {c.path, sum_path}) {
      script += "fis = readfis('" + p + "'); y = evalfis(" + matrix(c.points) +
                ", fis); printf('BEGIN %s\\n', '" + p +
                "'); printf('%.17g\\n', y.'); "
                "printf('END\\n');\n";
    }
  }
  const std::string script_path = dir + "/run.m";
  std::ofstream(script_path) << script;
  const Proc r = run(quote(kOctave) + " --no-gui --quiet --no-init-file " + quote(script_path));
  // Octave 7 may print "ignoring const execution_exception" at exit; the values decide.
  std::map<std::string, std::vector<double>> results;
  {
    std::istringstream in(r.out);
    std::string line, current;
    while (std::getline(in, line)) {
      if (line.rfind("BEGIN ", 0) == 0)
        current = line.substr(6);
      else if (line == "END")
        current.clear();
      else if (!current.empty())
        results[current].push_back(std::strtod(line.c_str(), nullptr));
    }
  }
  for (const auto& c : cases) {
    auto ev = Evaluator::create(c.model, 0.0);  // Octave has no firing threshold
    ASSERT_TRUE(ev) << ev.error.format();
    std::vector<double> ours;
    for (const auto& p : c.points) {
      for (double y : ev.value->evaluate(p)) ours.push_back(y);
    }
    const auto& shipped = results[c.path];
    const auto& summed = results[dir + "/" + c.name + "_sum.fis"];
    ASSERT_EQ(summed.size(), ours.size()) << c.name << ": Octave failed:\n" << r.err;
    ASSERT_EQ(shipped.size(), ours.size()) << c.name;
    double max_sum = 0, max_shipped = 0;
    for (std::size_t i = 0; i < ours.size(); ++i) {
      max_sum = std::max(max_sum, std::fabs(ours[i] - summed[i]));
      max_shipped = std::max(max_shipped, std::fabs(ours[i] - shipped[i]));
    }
    EXPECT_LE(max_sum, 1e-9) << c.name;
    // Difference named: AggMethod='max' merges equal consequent values in the toolkit. It
    // changes results only where >= 3 rules fire with two equal consequents (heart_disease_risk,
    // linear_tip_calculator); cubic_approximator fires 2 rules with distinct lines.
    const bool agg_max = c.model.outputs[0].aggregation == "Maximum";
    const bool shared = c.name == "heart_disease_risk" || c.name == "linear_tip_calculator";
    if (agg_max && shared) {
      EXPECT_GT(max_shipped, 1e-3) << c.name << ": expected Octave's equal-value merging to show";
    } else {
      EXPECT_LE(max_shipped, 1e-9) << c.name;
    }
    std::cout << "  " << c.name << ": " << ours.size() << " values, max |diff| vs evalfis "
              << "(AggMethod='sum') " << max_sum << ", as shipped (AggMethod='"
              << (agg_max ? "max" : "sum") << "') " << max_shipped << "\n";
  }
}
