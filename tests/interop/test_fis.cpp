// FIS reader and writer: Octave's files, the mapping to the model, lossless round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "bicopter/interop/evaluate.hpp"
#include "bicopter/interop/fis.hpp"
#include "bicopter/interop/fll.hpp"
#include "support.hpp"

using namespace bicopter::interop;

namespace {
Model read_fis_file(const std::string& path) {
  auto m = read_fis(interop_test::slurp(path), path);
  EXPECT_TRUE(m) << m.error.format();
  return m ? *m.value : Model{};
}
const std::string kData = BICOPTER_INTEROP_DATA;
}  // namespace

TEST(Fis, ReadsTheRigModelAsTheFllReaderDoes) {
  const Model a = read_fis_file(kData + "/rig.fis");
  auto b = read_fll(interop_test::slurp(kData + "/rig.fll"), "rig.fll");
  ASSERT_TRUE(b) << b.error.format();
  ASSERT_EQ(a.inputs.size(), 2u);
  ASSERT_EQ(a.outputs.size(), 2u);
  // gaussmf [sigma c] -> Gaussian mean sd; gbellmf [a b c] -> Bell c a b; sigmf [a c] -> c a.
  EXPECT_EQ(a.inputs[0].terms[3].params, b.value->inputs[0].terms[3].params);
  EXPECT_EQ(a.inputs[1].terms[1].params, b.value->inputs[1].terms[1].params);
  EXPECT_EQ(a.inputs[1].terms[3].params, b.value->inputs[1].terms[3].params);
  EXPECT_EQ(a.blocks[0].conjunction, "AlgebraicProduct");
  EXPECT_EQ(a.outputs[0].aggregation, "none");  // AggMethod='sum'
  ASSERT_EQ(a.blocks[0].rules.size(), 6u);
  EXPECT_TRUE(a.blocks[0].rules[1].antecedent[1].negated);  // index -1
  EXPECT_EQ(a.blocks[0].rules[3].antecedent.size(), 1u);    // index 0: don't care
  EXPECT_EQ(a.blocks[0].rules[5].consequent.size(), 1u);
  EXPECT_EQ(*a.blocks[0].rules[4].weight, 0.33333333333333331);
}

TEST(Fis, ReadsOctaveToolkitExamples) {
  const Model m = read_fis_file(std::string(OCTAVE_FLT_DIR) + "/heart_disease_risk.fis");
  EXPECT_EQ(m.name, "Heart-Disease-Risk");
  EXPECT_EQ(m.inputs[0].name, "LDL-Level");
  EXPECT_EQ(m.inputs[0].terms.size(), 5u);
  EXPECT_EQ(m.outputs[0].terms[1].params, std::vector<double>{2.5});
  EXPECT_EQ(m.outputs[0].aggregation, "Maximum");
  EXPECT_EQ(m.blocks[0].rules.size(), 15u);
  const Model c = read_fis_file(std::string(OCTAVE_FLT_DIR) + "/cubic_approximator.fis");
  EXPECT_EQ(c.outputs[0].terms[0].kind, TermKind::Linear);
  EXPECT_EQ(c.outputs[0].terms[0].params, (std::vector<double>{75, 250}));
  // sugeno_tip_calculator uses einstein_product and hedges: rejected, named.
  auto s = read_fis(interop_test::slurp(std::string(OCTAVE_FLT_DIR) + "/sugeno_tip_calculator.fis"),
                    "s.fis");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error.message.find("einstein_product"), std::string::npos);
  auto mam = read_fis(
      interop_test::slurp(std::string(OCTAVE_FLT_DIR) + "/mamdani_tip_calculator.fis"), "m.fis");
  ASSERT_FALSE(mam);
  EXPECT_NE(mam.error.message.find("Mamdani"), std::string::npos);
}

TEST(Fis, RoundTripIsAFixedPointAndLossless) {
  for (const std::string& path :
       {kData + "/rig.fis", std::string(OCTAVE_FLT_DIR) + "/heart_disease_risk.fis",
        std::string(OCTAVE_FLT_DIR) + "/linear_tip_calculator.fis"}) {
    const Model a = read_fis_file(path);
    auto t1 = write_fis(a);
    ASSERT_TRUE(t1) << t1.error.format();
    auto b = read_fis(*t1.value, "w.fis");
    ASSERT_TRUE(b) << b.error.format() << "\n" << *t1.value;
    auto t2 = write_fis(*b.value);
    ASSERT_TRUE(t2);
    EXPECT_EQ(*t1.value, *t2.value) << path;
    EXPECT_EQ(b.value->inputs[0].terms[0].params, a.inputs[0].terms[0].params);
  }
}

TEST(Fis, FllToFisToFllEvaluatesIdentically) {
  auto a = read_fll(interop_test::slurp(kData + "/rig.fll"), "rig.fll");
  ASSERT_TRUE(a);
  auto fis = write_fis(*a.value);
  ASSERT_TRUE(fis) << fis.error.format();
  auto b = read_fis(*fis.value, "rig2.fis");
  ASSERT_TRUE(b) << b.error.format();
  auto fll = write_fll(*b.value);
  ASSERT_TRUE(fll);
  auto c = read_fll(*fll.value, "rig3.fll");
  ASSERT_TRUE(c) << c.error.format();
  auto ea = Evaluator::create(*a.value);
  auto ec = Evaluator::create(*c.value);
  ASSERT_TRUE(ea && ec);
  for (double e = -35; e <= 35; e += 0.37) {
    for (double r = -210; r <= 210; r += 3.1) {
      const auto ya = ea.value->evaluate({e, r});
      const auto yc = ec.value->evaluate({e, r});
      ASSERT_EQ(std::memcmp(ya.data(), yc.data(), ya.size() * sizeof(double)), 0) << e << " " << r;
    }
  }
}

TEST(Fis, WriterRejectsWhatFisCannotHold) {
  auto m = read_fll(interop_test::slurp(kData + "/features.fll"), "features.fll");
  ASSERT_TRUE(m);
  auto t = write_fis(*m.value);
  ASSERT_FALSE(t);
  EXPECT_NE(t.error.message.find("cannot write FIS"), std::string::npos);
}

// fuzzylite's FIS extension keys (Enabled, Default, LockPrevious, LockRange) are read, and
// written only when a model needs them, so such models round-trip through FIS too.
TEST(Fis, FuzzyliteExtensionKeys) {
  const std::string path =
      std::string(FUZZYLITE_EXAMPLES_DIR) + "/original/takagi-sugeno/SimpleDimmer.fis";
  const Model m = read_fis_file(path);
  ASSERT_EQ(m.outputs.size(), 1u);
  EXPECT_TRUE(std::isnan(m.outputs[0].default_value));
  EXPECT_FALSE(m.outputs[0].lock_previous);
  auto plain = write_fis(m);
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain.value->find("Default="), std::string::npos);  // Octave-readable
  Model n = m;
  n.inputs[0].lock_range = true;
  n.outputs[0].lock_range = true;
  n.outputs[0].lock_previous = true;
  n.outputs[0].default_value = 0.25;
  auto text = write_fis(n);
  ASSERT_TRUE(text) << text.error.format();
  auto back = read_fis(*text.value, "x.fis");
  ASSERT_TRUE(back) << back.error.format();
  EXPECT_TRUE(back.value->inputs[0].lock_range);
  EXPECT_TRUE(back.value->outputs[0].lock_range);
  EXPECT_TRUE(back.value->outputs[0].lock_previous);
  EXPECT_EQ(back.value->outputs[0].default_value, 0.25);
  EXPECT_EQ(*write_fis(*back.value).value, *text.value);
}
