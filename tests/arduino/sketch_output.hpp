// Reading back what the example sketches print: "build: <status>", a header line, then one
// "e_deg u1_pct u2_pct" row per line.
#ifndef TSK_TESTS_ARDUINO_SKETCH_OUTPUT_HPP
#define TSK_TESTS_ARDUINO_SKETCH_OUTPUT_HPP

#include <cmath>
#include <istream>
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
    double a = NAN, b = NAN, d = NAN;
    row >> a >> b >> d;
    c.e.push_back(a);
    c.u1.push_back(b);
    c.u2.push_back(d);
  }
  return c;
}

}  // namespace sketch_output

#endif  // TSK_TESTS_ARDUINO_SKETCH_OUTPUT_HPP
