// instructions_driver {tsk|fuzzylite} N — builds the paper-shaped engine, then evaluates N of the
// precomputed inputs (cycled), both outputs each time. Meant to run under callgrind, see
// bench/instructions.sh: each evaluation goes through one of the noinline extern "C" functions
// below, so `--toggle-collect=instr_eval_*` counts exactly the evaluations (not the engine
// construction, the input table or the driver loop).
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fuzzylite_paper.hpp"
#include "paper_inputs.hpp"
#include "paper_shaped.hpp"
#include "tsk.hpp"

namespace {

paper_shaped::Fast<double> g_tsk;
fuzzylite_paper::System g_fl;
volatile double g_sink;

}  // namespace

extern "C" {

// One evaluation of both outputs with tsk::PartitionEngine<double> (the evaluation is inlined
// here, as it would be in a caller).
__attribute__((noinline)) void instr_eval_tsk(double x, double* out) {
  (void)g_tsk.evaluate(x, out);
}

// One evaluation of both outputs with fuzzylite: setValue + process + getValue.
__attribute__((noinline)) void instr_eval_fuzzylite(double x, double* out) {
  g_fl.evaluate(x, out);
}

}  // extern "C"

int main(int argc, char** argv) {
  if (argc != 3 || (std::strcmp(argv[1], "tsk") != 0 && std::strcmp(argv[1], "fuzzylite") != 0)) {
    std::fprintf(stderr, "usage: %s tsk|fuzzylite N\n", argv[0]);
    return 2;
  }
  const bool tsk_engine = std::strcmp(argv[1], "tsk") == 0;
  const long n = std::strtol(argv[2], nullptr, 10);
  if (n < 0) return 2;

  const auto x = paper_inputs::make();
  void (*eval)(double, double*) = instr_eval_tsk;
  if (tsk_engine) {
    if (paper_shaped::build(g_tsk) != tsk::Status::Ok) return 1;
  } else {
    g_fl = fuzzylite_paper::make();
    eval = instr_eval_fuzzylite;
  }

  double out[paper_shaped::kOutputs] = {};
  for (long i = 0; i < n; ++i) {
    eval(x[static_cast<std::size_t>(i) & paper_inputs::kMask], out);
    g_sink = out[0];
    g_sink = out[1];
  }
  std::printf("%s: %ld evaluations, last u1=%.6f u2=%.6f\n", argv[1], n, out[0], out[1]);
  return 0;
}
