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
  sketch_output::expect_mirrored_curve(lines, 1e-3);  // the two rotors mirror each other here
}

}  // namespace
