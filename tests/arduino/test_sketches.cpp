// Compiles the Arduino example on the host and checks what it prints.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "PaperController.ino"
#include "sketch_output.hpp"

namespace {

TEST(PaperControllerSketch, PrintsAFiniteMonotoneControlCurve) {
  setup();
  loop();
  std::istringstream lines(Serial.out);
  const sketch_output::Curve c = sketch_output::read_curve(lines, 13);
  EXPECT_EQ(c.build, "build: ok");
  EXPECT_EQ(c.header, "e_deg u1_pct u2_pct");
  const std::vector<double>&e = c.e, &u1 = c.u1, &u2 = c.u2;
  ASSERT_EQ(e.size(), 13u);
  for (std::size_t i = 0; i < e.size(); ++i) {
    EXPECT_DOUBLE_EQ(e[i], -30.0 + 5.0 * static_cast<double>(i));
    EXPECT_TRUE(u1[i] >= 0.0 && u1[i] <= 100.0) << "row " << i;
    EXPECT_NEAR(u1[i] + u2[i], 100.0, 1e-3);  // the two rotors mirror each other here
    if (i > 0) {
      EXPECT_GT(u1[i], u1[i - 1]);
    }
  }
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("eval_us ", 0), 0u) << line;
  EXPECT_NE(line.find(" ok"), std::string::npos) << line;
}

}  // namespace
