// bench_tsk2 — the shipped two-input TSK (models/tsk2.fll, 7 × 5 rules on e and ė, as the
// firmware builds it in float from core/models/tsk2_model.hpp): the general engine against the
// grid fast path compiled from it, both outputs per evaluation.
//
// Both cycle through the same 4096 precomputed (e, ė, ∫e) triples, e in [-35, 35] deg, ė in
// [-100, 100] deg/s; engines are built once, outside the timed loop. Run on demand with
// bench_tsk (this file is part of it), e.g. --benchmark_filter=Tsk2.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "control/tsk2_law.hpp"
#include "models/tsk2_model.hpp"
#include "tsk.hpp"

namespace {

using General = control::Tsk2RuleBase<float>;
using Grid = control::Tsk2Engine<float>;
constexpr std::size_t kCount = 4096;

const std::array<std::array<float, 3>, kCount>& triples() {
  static const auto x = [] {
    std::array<std::array<float, 3>, kCount> r{};
    std::uint32_t lcg = 2024;
    auto uniform = [&lcg](float lo, float hi) {
      lcg = lcg * 1664525u + 1013904223u;
      return lo + (hi - lo) * static_cast<float>(lcg >> 8) / 16777216.0f;
    };
    for (auto& t : r) t = {uniform(-35.0f, 35.0f), uniform(-100.0f, 100.0f), uniform(-5.0f, 5.0f)};
    return r;
  }();
  return x;
}

const General& general() {
  static const General e = [] {
    General g;
    if (control::build_tsk2(fw::kTsk2Model, g) != tsk::Status::Ok) {
      std::fprintf(stderr, "the tsk2 model did not validate\n");
      std::abort();
    }
    return g;
  }();
  return e;
}

const Grid& grid() {
  static const Grid e = [] {
    Grid g;
    if (g.compile(general()) != tsk::Status::Ok) {
      std::fprintf(stderr, "the tsk2 model is not a grid\n");
      std::abort();
    }
    return g;
  }();
  return e;
}

template <typename E>
void run(benchmark::State& state, const E& engine) {
  const auto& x = triples();
  std::size_t i = 0;
  float out[2];
  for (auto _ : state) {
    engine.evaluate(x[i].data(), out);
    benchmark::DoNotOptimize(out);
    i = (i + 1) % kCount;
  }
}

void BM_Tsk2_General_Float(benchmark::State& state) { run(state, general()); }
BENCHMARK(BM_Tsk2_General_Float);

void BM_Tsk2_Grid_Float(benchmark::State& state) { run(state, grid()); }
BENCHMARK(BM_Tsk2_Grid_Float);

}  // namespace
