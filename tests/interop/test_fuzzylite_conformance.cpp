// Conformance with fuzzylite 6.0: every Takagi-Sugeno example Debian's `fuzzylite` package
// installs (.fll with its .fld of expected outputs) through the real `bicopter fis eval`,
// within 1e-6; and our own models through the real fuzzylite CLI.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>

#include "bicopter/interop/fll.hpp"
#include "support.hpp"

namespace fs = std::filesystem;
using namespace interop_test;

namespace {

const std::string kExamples = FUZZYLITE_EXAMPLES_DIR;
const std::string kTool = BICOPTER_FIS_EXE;
const std::string kFuzzylite = FUZZYLITE_EXE;
const std::string kData = BICOPTER_INTEROP_DATA;

// Engines excluded because they use features the engine documents as unsupported.
const std::map<std::string, std::string> kExcluded = {
    {"takagi-sugeno/approximation", "term class 'Function'"},
    {"takagi-sugeno/octave/sugeno_tip_calculator", "conjunction 'EinsteinProduct'"},
    {"hybrid/ObstacleAvoidance", "Mamdani"},
    {"hybrid/tipper", "Mamdani"},
};

std::vector<std::string> examples() {
  std::vector<std::string> out;
  for (const char* dir : {"takagi-sugeno", "hybrid"}) {
    const fs::path root = fs::path(kExamples) / dir;
    if (!fs::exists(root)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      if (e.path().extension() != ".fll") continue;
      std::string rel = fs::relative(e.path(), kExamples).replace_extension("").string();
      out.push_back(rel);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(FuzzyliteConformance, EveryTakagiSugenoExampleWithin1e6) {
  ASSERT_TRUE(fs::exists(kExamples)) << kExamples << " missing: install Debian's fuzzylite package";
  const auto all = examples();
  ASSERT_GE(all.size(), 7u) << "expected fuzzylite 6.0's examples under " << kExamples;
  std::size_t passed = 0, excluded = 0;
  for (const auto& name : all) {
    const std::string fll = kExamples + "/" + name + ".fll";
    const std::string fld = kExamples + "/" + name + ".fld";
    auto model = bicopter::interop::read_fll(slurp(fll), fll);
    const auto ex = kExcluded.find(name);
    if (!model) {
      ASSERT_NE(ex, kExcluded.end()) << name << " rejected unexpectedly: " << model.error.format();
      EXPECT_NE(model.error.message.find("unsupported feature"), std::string::npos);
      EXPECT_NE(model.error.message.find(ex->second), std::string::npos) << model.error.format();
      std::cout << "  EXCLUDED " << name << ": " << model.error.format() << "\n";
      ++excluded;
      continue;
    }
    ASSERT_EQ(ex, kExcluded.end()) << name << " is listed as excluded but loads";
    const Proc r = run(quote(kTool) + " fis eval " + quote(fll) + " --data " + quote(fld));
    ASSERT_EQ(r.code, 0) << name << ": " << r.err;
    const Table ours = parse_table(r.out);
    const Table expected = parse_table(slurp(fld));
    EXPECT_EQ(ours.header, expected.header) << name;
    ASSERT_EQ(ours.rows.size(), expected.rows.size()) << name;
    const Diff d = compare(ours, expected, 0);  // inputs echo too
    EXPECT_EQ(d.nan_mismatches, 0u) << name << " at " << d.where;
    EXPECT_LE(d.max, 1e-6) << name << " at " << d.where;
    std::cout << "  PASS " << name << ": " << d.rows << " rows, max |diff| " << d.max << "\n";
    ++passed;
  }
  EXPECT_EQ(passed, 5u);
  EXPECT_EQ(excluded, kExcluded.size());
}

namespace {
// Our models through the real fuzzylite CLI: the same FLD inputs, compared at 1e-9.
void cross_check(const std::string& model, const std::string& inputs, std::size_t min_rows = 10) {
  const Proc theirs = run(quote(kFuzzylite) + " -i " + quote(model) + " -of fld -d " +
                          quote(inputs) + " -decimals 12");
  ASSERT_EQ(theirs.code, 0) << "fuzzylite CLI failed (install Debian's fuzzylite): " << theirs.err;
  const Proc ours = run(quote(kTool) + " fis eval " + quote(model) + " --data " + quote(inputs) +
                        " --decimals 12");
  ASSERT_EQ(ours.code, 0) << ours.err;
  const Table a = parse_table(ours.out), b = parse_table(theirs.out);
  ASSERT_EQ(a.header, b.header);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  ASSERT_GE(a.rows.size(), min_rows);
  const Diff d = compare(a, b, 0);
  EXPECT_EQ(d.nan_mismatches, 0u) << model << " at " << d.where;
  EXPECT_LE(d.max, 1e-9) << model << " at " << d.where;
  std::cout << "  " << model << ": " << d.compared << " values, max |diff| " << d.max << "\n";
}
}  // namespace

// Every shape, heights, infinite shoulders, not, any, parentheses, weights, two rule blocks,
// lock-range on inputs and outputs, lock-previous (order-dependent rows), finite and nan
// defaults, WeightedSum, Automatic, and aggregation Maximum / AlgebraicSum on TS outputs.
TEST(FuzzyliteConformance, FeatureModelMatchesTheFuzzyliteCli) {
  cross_check(kData + "/features.fll", kData + "/features_inputs.fld");
}

TEST(FuzzyliteConformance, RigModelMatchesTheFuzzyliteCli) {
  cross_check(kData + "/rig.fll", kData + "/rig_inputs.fld");
}

// fuzzylite 6.0 ignores the aggregation operator for Takagi-Sugeno weighted defuzzifiers: it
// sums every activated term, including rules concluding on the same term. With max-grouping
// of equal terms the value below would be (max(A,B) + C) / (max(A,B) + 2C) = 0.714285...
TEST(FuzzyliteConformance, AggregationIsIgnoredForTakagiSugeno) {
  const std::string dir = temp_dir("agg");
  const std::string in = dir + "/in.fld";
  { std::ofstream(in) << "x\n0.4\n"; }
  const Proc r = run(quote(kFuzzylite) + " -i " + quote(kData + "/aggregation.fll") +
                     " -of fld -d " + quote(in) + " -decimals 15");
  ASSERT_EQ(r.code, 0) << r.err;
  const Table t = parse_table(r.out);
  ASSERT_EQ(t.rows.size(), 1u);
  const double a = 0.8, b = 1 - 0.1 / 0.7, c = 0.4 / 0.7;
  EXPECT_NEAR(t.rows[0][1], (a + b + c) / (a + b + 2 * c), 1e-12);  // summed
  EXPECT_GT(std::fabs(t.rows[0][1] - (std::max(a, b) + c) / (std::max(a, b) + 2 * c)), 0.05);
  cross_check(kData + "/aggregation.fll", in, 1);
}

// Without --data, `fis eval --values N` evaluates fuzzylite's `-values N -scope AllVariables`
// grid (last input fastest): same rows, same values.
TEST(FuzzyliteConformance, ValuesGridMatchesTheFuzzyliteCli) {
  for (const char* values : {"1024", "100"}) {
    const Proc theirs = run(quote(kFuzzylite) + " -i " + quote(kData + "/rig.fll") +
                            " -of fld -values " + values + " -scope AllVariables -decimals 9");
    ASSERT_EQ(theirs.code, 0) << theirs.err;
    const Proc ours =
        run(quote(kTool) + " fis eval " + quote(kData + "/rig.fll") + " --values " + values);
    ASSERT_EQ(ours.code, 0) << ours.err;
    const Table a = parse_table(ours.out), b = parse_table(theirs.out);
    ASSERT_EQ(a.rows.size(), b.rows.size()) << values;
    const Diff d = compare(a, b, 0);
    EXPECT_EQ(d.nan_mismatches, 0u);
    EXPECT_LE(d.max, 1e-6) << d.where;
  }
}
