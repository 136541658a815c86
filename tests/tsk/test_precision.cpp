// float and double builds of the same system agree to float precision.
#include <gtest/gtest.h>

#include <cmath>

#include "paper_shaped.hpp"

namespace {

TEST(Precision, FloatAgreesWithDouble) {
  paper_shaped::Fast<float> f;
  paper_shaped::Fast<double> d;
  paper_shaped::General<float> gf;
  ASSERT_EQ(paper_shaped::build(f), tsk::Status::Ok);
  ASSERT_EQ(paper_shaped::build(d), tsk::Status::Ok);
  ASSERT_EQ(paper_shaped::build(gf), tsk::Status::Ok);
  double worst = 0;
  for (int k = -35000; k <= 35000; ++k) {
    const float x = static_cast<float>(k) * 1e-3f;
    float yf[2] = {}, yg[2] = {};
    double yd[2] = {};
    ASSERT_EQ(f.evaluate(x, yf), tsk::Status::Ok);
    ASSERT_EQ(gf.evaluate(&x, yg), tsk::Status::Ok);
    ASSERT_EQ(d.evaluate(static_cast<double>(x), yd), tsk::Status::Ok);
    for (int o = 0; o < 2; ++o) {
      // Outputs are O(100): float's 24-bit mantissa gives ~1e-5 absolute.
      worst = std::fmax(worst, std::fabs(static_cast<double>(yf[o]) - yd[o]));
      EXPECT_NEAR(yf[o], yg[o], 1e-4f);
    }
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(worst, 0.0);  // float really was float
}

}  // namespace
