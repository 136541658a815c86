// check_outputs < measure_<scalar>.out — compares the outputs an emulated target printed
// (measure_main.cpp: "scalar=..." then "y <k> <hex u1> <hex u2>") with the paper-shaped model
// evaluated in double on the same inputs, e_k = (-30·2^16 + 960 k) / 2^16 degrees.
//   q16_16: every output must be within the derived bound (tests/support/fixed_error_bound.hpp)
//           and the bound within 0.01 duty-%;
//   float:  within 1e-3 duty-% (a sanity check: single precision rounds near 1e-5 here).
// Prints "max_error=<duty-%> max_bound=<duty-%> outputs=<n>"; exits 1 on a violation or on
// output it cannot read.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "fixed_error_bound.hpp"
#include "paper_shaped.hpp"

int main() {
  paper_shaped::Fast<double> exact;
  if (paper_shaped::build(exact) != tsk::Status::Ok) return 1;
  char line[256];
  std::string scalar;
  double max_error = 0.0, max_bound = 0.0;
  int outputs = 0, violations = 0;
  while (std::fgets(line, sizeof line, stdin)) {
    char name[32];
    if (std::sscanf(line, "scalar=%31s", name) == 1) scalar = name;
    long k = 0;
    unsigned long bits[2] = {};
    if (std::sscanf(line, "y %ld %lx %lx", &k, &bits[0], &bits[1]) != 3) continue;
    if (scalar != "float" && scalar != "q16_16") {
      std::fprintf(stderr, "check_outputs: no scalar=float|q16_16 line before the outputs\n");
      return 1;
    }
    const double x = static_cast<double>(-30 * 65536 + 960 * k) / 65536.0;
    double y[paper_shaped::kOutputs] = {};
    (void)exact.evaluate(x, y);
    for (tsk::Index o = 0; o < paper_shaped::kOutputs; ++o) {
      const auto b = static_cast<std::uint32_t>(bits[o]);
      double got = 0.0, bound = 1e-3;
      if (scalar == "float") {
        float f = 0.0f;
        std::memcpy(&f, &b, sizeof f);
        got = static_cast<double>(f);
      } else {
        got = tsk::q16_16::from_raw(static_cast<std::int32_t>(b)).to_double();
        bound = fixed_error_bound::partition(exact, x, o);
        if (!(bound <= 0.01)) ++violations;
      }
      const double error = std::fabs(got - y[o]);
      if (!(error <= bound)) {
        std::fprintf(stderr, "e=%.6f deg u%u: %s %.6f, double %.6f, error %.3g > bound %.3g\n", x,
                     o + 1, scalar.c_str(), got, y[o], error, bound);
        ++violations;
      }
      max_error = std::fmax(max_error, error);
      max_bound = std::fmax(max_bound, bound);
      ++outputs;
    }
  }
  std::printf("%s max_error=%.3g max_bound=%.3g outputs=%d\n", scalar.c_str(), max_error, max_bound,
              outputs);
  if (outputs == 0) {
    std::fprintf(stderr, "check_outputs: no outputs read\n");
    return 1;
  }
  return violations == 0 ? 0 : 1;
}
