// Compiles the fixed-point Arduino example on the host and checks what it prints.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "FixedPointController.ino"

namespace {

TEST(FixedPointControllerSketch, PrintsTheControlCurveFromRawQ16) {
  setup();
  loop();
  std::istringstream lines(Serial.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "build: ok");
  std::getline(lines, line);
  EXPECT_EQ(line, "e_deg u1_pct u2_pct");
  std::vector<double> e, u1, u2;
  for (int k = 0; k < 13 && std::getline(lines, line); ++k) {
    std::istringstream row(line);
    double a = NAN, b = NAN, c = NAN;
    row >> a >> b >> c;
    e.push_back(a);
    u1.push_back(b);
    u2.push_back(c);
  }
  ASSERT_EQ(e.size(), 13u);
  for (std::size_t i = 0; i < e.size(); ++i) {
    EXPECT_DOUBLE_EQ(e[i], -30.0 + 5.0 * static_cast<double>(i));
    EXPECT_TRUE(u1[i] >= 0.0 && u1[i] <= 100.0) << line;
    EXPECT_NEAR(u1[i] + u2[i], 100.0, 2e-4);  // mirrored rotors, four printed decimals
    if (i > 0) {
      EXPECT_GT(u1[i], u1[i - 1]);
    }
  }
  EXPECT_EQ(u1[6], 50.0);  // e = 0: rule Z alone, offset 50 exactly
  // Far out only the shoulder fires: u1 = 50 + gain(10°) · 30 with gain = 3 / (1 + 0.3 · 10).
  EXPECT_NEAR(u1[12], 50.0 + 0.75 * 30.0, 1e-4);
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("eval_us ", 0), 0u) << line;
  EXPECT_NE(line.find(" ok"), std::string::npos) << line;
}

}  // namespace
