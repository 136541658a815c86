// bench_tsk — the paper-shaped controller (tests/support/paper_shaped.hpp), both outputs per
// evaluation, in tsk (fast path, general engine, float, q16_16) and in fuzzylite 6.0.
//
// Every case cycles through the same 4096 precomputed errors in [-30, 30] degrees; engines are
// built once, outside the timed loop. Run on demand, e.g.
//   build/bench/bench/bench_tsk --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>

#include "fuzzylite_paper.hpp"
#include "paper_inputs.hpp"
#include "paper_shaped.hpp"
#include "tsk.hpp"

namespace {

const std::array<double, paper_inputs::kCount>& inputs() {
  static const std::array<double, paper_inputs::kCount> x = paper_inputs::make();
  return x;
}

const std::array<float, paper_inputs::kCount>& inputs_float() {
  static const std::array<float, paper_inputs::kCount> x = paper_inputs::as<float>(inputs());
  return x;
}

template <typename EngineType>
const EngineType& built() {
  static const EngineType engine = [] {
    EngineType e;
    if (paper_shaped::build(e) != tsk::Status::Ok) {
      std::fprintf(stderr, "paper-shaped tsk engine did not validate\n");
      std::abort();
    }
    return e;
  }();
  return engine;
}

template <typename T>
tsk::Status evaluate(const paper_shaped::Fast<T>& e, const T& x, T* out) {
  return e.evaluate(x, out);
}
template <typename T>
tsk::Status evaluate(const paper_shaped::General<T>& e, const T& x, T* out) {
  return e.evaluate(&x, out);
}

// Times one tsk engine type on the shared inputs, both outputs per evaluation.
template <typename EngineType, typename T>
void time_tsk(benchmark::State& state, const std::array<T, paper_inputs::kCount>& x) {
  const auto& engine = built<EngineType>();
  std::size_t i = 0;
  T out[paper_shaped::kOutputs] = {};
  for (auto _ : state) {
    const tsk::Status s = evaluate(engine, x[i++ & paper_inputs::kMask], out);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(out[0]);
    benchmark::DoNotOptimize(out[1]);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Tsk_PaperController(benchmark::State& state) {
  time_tsk<paper_shaped::Fast<double>>(state, inputs());
}
BENCHMARK(BM_Tsk_PaperController);

void BM_Tsk_PaperController_Float(benchmark::State& state) {
  time_tsk<paper_shaped::Fast<float>>(state, inputs_float());
}
BENCHMARK(BM_Tsk_PaperController_Float);

const std::array<tsk::q16_16, paper_inputs::kCount>& inputs_q16() {
  static const std::array<tsk::q16_16, paper_inputs::kCount> x =
      paper_inputs::as<tsk::q16_16>(inputs());
  return x;
}

// The fixed-point scalar on the host (its target is a microcontroller without an FPU, where
// tests/cross/nofpu/measure.sh counts instructions; on a desktop FPU float is the faster one).
void BM_Tsk_PaperController_Q16_16(benchmark::State& state) {
  time_tsk<paper_shaped::Fast<tsk::q16_16>>(state, inputs_q16());
}
BENCHMARK(BM_Tsk_PaperController_Q16_16);

void BM_TskGeneral_PaperController(benchmark::State& state) {
  time_tsk<paper_shaped::General<double>>(state, inputs());
}
BENCHMARK(BM_TskGeneral_PaperController);

void BM_Fuzzylite_PaperController(benchmark::State& state) {
  fuzzylite_paper::System fl = fuzzylite_paper::make();
  const auto& x = inputs();
  double out[paper_shaped::kOutputs] = {};
  // Same system: fuzzylite must agree with tsk on every input before it is timed.
  const auto& engine = built<paper_shaped::Fast<double>>();
  for (const double e : x) {
    double ref[paper_shaped::kOutputs] = {};
    (void)engine.evaluate(e, ref);
    fl.evaluate(e, out);
    for (std::size_t o = 0; o < paper_shaped::kOutputs; ++o) {
      if (!(std::fabs(out[o] - ref[o]) <= 1e-9 * (1.0 + std::fabs(ref[o])))) {
        state.SkipWithError("fuzzylite and tsk disagree on the paper-shaped system");
        return;
      }
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    fl.evaluate(x[i++ & paper_inputs::kMask], out);
    benchmark::DoNotOptimize(out[0]);
    benchmark::DoNotOptimize(out[1]);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Fuzzylite_PaperController);

}  // namespace

BENCHMARK_MAIN();
