// Reading back what the example sketches print: "build: <status>", a header line, one
// "e_deg u1_pct u2_pct" row per line, then "eval_us <n> <status>" (one evaluation), or
// "eval_ns <n> <status>" (the fixed-point sketch's mean over 100).
#ifndef TSK_TESTS_ARDUINO_SKETCH_OUTPUT_HPP
#define TSK_TESTS_ARDUINO_SKETCH_OUTPUT_HPP

#include <gtest/gtest.h>

#include <cmath>
#include <istream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace sketch_output {

struct Curve {
  std::string build, header;
  std::vector<double> e, u1, u2;
};

/// The build line, the header and up to `rows` rows of the control curve.
inline Curve read_curve(std::istream& lines, int rows) {
  Curve c;
  std::getline(lines, c.build);
  std::getline(lines, c.header);
  std::string line;
  for (int k = 0; k < rows && std::getline(lines, line); ++k) {
    std::istringstream row(line);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double a = nan, b = nan, d = nan;
    row >> a >> b >> d;
    c.e.push_back(a);
    c.u1.push_back(b);
    c.u2.push_back(d);
  }
  return c;
}

/// What both example sketches print: build ok, 13 rows e = -30, -25, ..., 30 of a monotone
/// curve inside the command window whose rotors mirror each other (u1 + u2 = 100 within
/// `mirror_tolerance`), then a timed evaluation that reports ok ("<timing> <n> ok").
inline Curve expect_mirrored_curve(std::istream& lines, double mirror_tolerance,
                                   const std::string& timing = "eval_us") {
  const Curve c = read_curve(lines, 13);
  EXPECT_EQ(c.build, "build: ok");
  EXPECT_EQ(c.header, "e_deg u1_pct u2_pct");
  EXPECT_EQ(c.e.size(), 13u);
  for (std::size_t i = 0; i < c.e.size(); ++i) {
    EXPECT_DOUBLE_EQ(c.e[i], -30.0 + 5.0 * static_cast<double>(i));
    EXPECT_TRUE(c.u1[i] >= 0.0 && c.u1[i] <= 100.0) << "row " << i;
    EXPECT_NEAR(c.u1[i] + c.u2[i], 100.0, mirror_tolerance) << "row " << i;
    if (i > 0) {
      EXPECT_GT(c.u1[i], c.u1[i - 1]) << "row " << i;
    }
  }
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.rfind(timing + " ", 0), 0u) << line;
  EXPECT_NE(line.find(" ok"), std::string::npos) << line;
  return c;
}

}  // namespace sketch_output

#endif  // TSK_TESTS_ARDUINO_SKETCH_OUTPUT_HPP
