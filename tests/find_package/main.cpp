// main.cpp — a two-rule engine from an installed tsk; exits 0 only when it gives the hand-worked
// number and the package version matches the header's.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <tsk.hpp>

int main() {
  tsk::Engine<double, 1, 1, 2, 2> e;
  const tsk::Index x = e.add_input();
  const tsk::Index y = e.add_output();
  const tsk::Index low = e.add_term(x, tsk::triangle(-10.0, 0.0, 10.0));
  const tsk::Index high = e.add_term(x, tsk::triangle(0.0, 10.0, 20.0));
  const tsk::Index r1 = e.add_rule();
  e.add_condition(r1, low);
  e.set_linear(r1, y, {2.0}, 1.0);  // y = 1 + 2x
  const tsk::Index r2 = e.add_rule();
  e.add_condition(r2, high);
  e.set_constant(r2, y, 100.0);
  if (e.validate() != tsk::Status::Ok) {
    std::fprintf(stderr, "validate: %s\n", tsk::to_string(e.validate()));
    return 1;
  }

  // x = 2.5: low 0.75, high 0.25, so y = 0.75·(1 + 5) + 0.25·100 = 29.5.
  const double in[1] = {2.5};
  double out[1] = {0.0};
  const tsk::Status s = e.evaluate(in, out);
  if (s != tsk::Status::Ok || std::fabs(out[0] - 29.5) > 1e-12) {
    std::fprintf(stderr, "evaluate: %s, y = %.17g (expected 29.5)\n", tsk::to_string(s), out[0]);
    return 1;
  }
  if (std::strcmp(TSK_PACKAGE_VERSION, TSK_VERSION_STRING) != 0) {
    std::fprintf(stderr, "package version %s, header version %s\n", TSK_PACKAGE_VERSION,
                 TSK_VERSION_STRING);
    return 1;
  }
  std::printf("tsk %s from the installed package: y(2.5) = %g\n", TSK_VERSION_STRING, out[0]);
  return 0;
}
