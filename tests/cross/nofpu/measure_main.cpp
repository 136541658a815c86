// The measurement image: instructions per evaluation, stack depth and the outputs of the
// paper-shaped controller on an emulated FPU-less target (see counter.hpp, measure.sh).
//
// Inputs: e_k = -30 + k · 60/4096 degrees, k = 0..4095, given as Q16.16 integers (exact in
// float and in Q16.16, so the host recomputes the same inputs in double). The count is that of
// evaluating all of them through step() minus the same loop (input conversion and output
// keeping included) through an empty step, over 4096.
// Output is integers only: counts, and every 16th evaluation's outputs as bit patterns,
//   y <k> <hex u1> <hex u2>
// which tests/cross/nofpu/check_outputs.cpp compares with double.
#include <cstdio>

#include "controller.hpp"
#include "counter.hpp"

namespace {

using paper_controller::Scalar;
constexpr std::int32_t kCount = 4096;
constexpr std::int32_t kFirstRaw = -30 * 65536;
constexpr std::int32_t kStepRaw = 60 * 65536 / kCount;  // 960: exact

constexpr std::int32_t kKeepEvery = 16;
Scalar g_outputs[kCount / kKeepEvery][paper_controller::kOutputs];
volatile std::uint32_t g_sink;

__attribute__((noinline)) tsk::Status empty_step(Scalar e, Scalar* u) noexcept {
  u[0] = e;
  u[1] = e;
  return tsk::Status::Ok;
}

template <typename Step>
std::uint32_t count_all(Step step) {
  std::uint32_t worst = 0;  // statuses, or-ed: any non-Ok shows
  const std::uint32_t t0 = counter::now();
  Scalar u[paper_controller::kOutputs];
  for (std::int32_t k = 0; k < kCount; ++k) {
    worst |= static_cast<std::uint32_t>(
        step(paper_controller::input_from_q16(kFirstRaw + k * kStepRaw), u));
    if (k % kKeepEvery == 0) {
      g_outputs[k / kKeepEvery][0] = u[0];
      g_outputs[k / kKeepEvery][1] = u[1];
    }
  }
  const std::uint32_t t1 = counter::now();
  g_sink = worst;
  return counter::elapsed(t0, t1);
}

std::uint32_t ticks_of_known_loop(std::uint32_t iterations) {
  const std::uint32_t t0 = counter::now();
  counter::known_loop(iterations);
  return counter::elapsed(t0, counter::now());
}

// Paints the stack below the caller's frame, runs one evaluation, returns the bytes written.
__attribute__((noinline)) std::uint32_t stack_bytes_of_one_step() {
  constexpr std::uint32_t kPattern = 0xA5C3E1F7u, kWords = 512;
  volatile std::uint32_t* low =
      reinterpret_cast<volatile std::uint32_t*>(counter::stack_pointer() - 4 * kWords);
  for (std::uint32_t i = 0; i < kWords - 16; ++i) low[i] = kPattern;
  Scalar u[paper_controller::kOutputs];
  const Scalar e = paper_controller::input_from_q16(kFirstRaw + kCount / 3 * kStepRaw);
  g_sink = static_cast<std::uint32_t>(paper_controller::step(e, u));
  std::uint32_t i = 0;
  while (i < kWords - 16 && low[i] == kPattern) ++i;
  return 4 * (kWords - i);
}

}  // namespace

int main() {
  counter::start();
  if (paper_controller::init() != tsk::Status::Ok) {
    std::printf("error: init failed\n");
    return 1;
  }
  const std::uint32_t loop_iterations = 1000000;
  const std::uint32_t loop_ticks = ticks_of_known_loop(loop_iterations);
  const std::uint32_t base_ticks = count_all(empty_step);
  const std::uint32_t step_ticks = count_all(paper_controller::step);
  const std::uint32_t status = g_sink;
  const std::uint32_t stack = stack_bytes_of_one_step();

  std::printf("scalar=%s evaluations=%ld status_bits=%lu\n", paper_controller::kScalarName,
              static_cast<long>(kCount), static_cast<unsigned long>(status));
  std::printf("known_loop_instructions=%lu known_loop_ticks=%lu\n",
              static_cast<unsigned long>(2 * loop_iterations),
              static_cast<unsigned long>(loop_ticks));
  std::printf("step_ticks=%lu base_ticks=%lu stack_bytes=%lu\n",
              static_cast<unsigned long>(step_ticks), static_cast<unsigned long>(base_ticks),
              static_cast<unsigned long>(stack));
  for (std::int32_t k = 0; k < kCount; k += kKeepEvery) {
    const Scalar* u = g_outputs[k / kKeepEvery];
    std::printf("y %ld %08lx %08lx\n", static_cast<long>(k),
                static_cast<unsigned long>(paper_controller::bits(u[0])),
                static_cast<unsigned long>(paper_controller::bits(u[1])));
  }
  return 0;
}
