// measure_main.cpp — instruction count, stack depth and timer checks of the control core
// under qemu-system-arm -M mps2-an386 -icount shift=0 (one instruction per virtual ns).
//
// SysTick counts the processor clock (25 MHz on this board): with -icount shift=0 that is one
// tick per 40 instructions. The harness measures the ratio instead of assuming it (a loop of a
// known instruction count), times each control cycle between two SysTick reads, subtracts the
// same loop with an empty step, and paints the stack to find the deepest word a cycle touches.
// It also probes the DWT cycle counter (QEMU does not model it: it reads 0). Output is integers
// only (no float printf), parsed by measure.sh.
#include <cstdint>
#include <cstdio>

#include "control/units.hpp"
#include "core_api.hpp"
#include "measured_flight.hpp"

extern "C" void initialise_monitor_handles();

namespace {

volatile std::uint32_t& reg(std::uint32_t address) {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}
volatile std::uint32_t& kSystCsr = reg(0xE000E010);
volatile std::uint32_t& kSystRvr = reg(0xE000E014);
volatile std::uint32_t& kSystCvr = reg(0xE000E018);

fw::ImuSample g_samples[kSamples];
volatile float g_sink;

inline std::uint32_t systick() { return kSystCvr; }
inline std::uint32_t elapsed(std::uint32_t from, std::uint32_t to) {
  return (from - to) & 0x00FFFFFFu;  // 24-bit down-counter
}

__attribute__((noinline)) void empty_step(const fw::ImuSample* sample, float* pulses_us) {
  pulses_us[0] = sample->accel_m_s2[0];
  pulses_us[1] = sample->gyro_rad_s[1];
}

struct Timing {
  std::uint64_t total_ticks = 0;
  std::uint32_t max_ticks = 0;
};

template <typename Step>
Timing time_cycles(Step step) {
  Timing t;
  float pulses[2];
  for (int k = 0; k < kCycles; ++k) {
    if (k % kMoveCycles == 0) core_start_move();
    const fw::ImuSample* s = &g_samples[k % kSamples];
    const std::uint32_t t0 = systick();
    step(s, pulses);
    const std::uint32_t d = elapsed(t0, systick());
    g_sink = pulses[0];
    t.total_ticks += d;
    if (d > t.max_ticks) t.max_ticks = d;
  }
  return t;
}

// 2 instructions per iteration (subs, bne) plus a few around: the instructions per tick.
__attribute__((noinline)) std::uint32_t ticks_for_known_loop(std::uint32_t iterations) {
  const std::uint32_t t0 = systick();
  __asm__ volatile(
      "1: subs %0, %0, #1\n"
      "   bne 1b\n"
      : "+r"(iterations)
      :
      : "cc");
  return elapsed(t0, systick());
}

// Fills the stack below the current frame with a pattern, runs one cycle, and returns how
// many bytes below the caller's stack pointer were written.
__attribute__((noinline)) std::uint32_t stack_bytes_of_one_cycle() {
  constexpr std::uint32_t kPattern = 0xA5C3E1F7u, kWords = 2048;
  std::uint32_t sp;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  volatile std::uint32_t* low = reinterpret_cast<volatile std::uint32_t*>(sp - 4 * kWords);
  for (std::uint32_t i = 0; i < kWords - 16; ++i) low[i] = kPattern;
  float pulses[2];
  for (int k = 0; k < kMoveCycles; ++k) core_step(&g_samples[k * 3 % kSamples], pulses);
  g_sink = pulses[1];
  std::uint32_t i = 0;
  while (i < kWords - 16 && low[i] == kPattern) ++i;
  return 4 * (kWords - i);
}

bool dwt_counts() {
  reg(0xE000EDFC) |= 1u << 24;  // DEMCR.TRCENA
  reg(0xE0001000) |= 1u;        // DWT_CTRL.CYCCNTENA
  const std::uint32_t a = reg(0xE0001004);
  ticks_for_known_loop(1000);
  return reg(0xE0001004) != a;
}

}  // namespace

int main() {
  initialise_monitor_handles();
  kSystRvr = 0x00FFFFFFu;
  kSystCvr = 0;
  kSystCsr = 0x5;  // enable, processor clock, no interrupt
  if (core_init() != 0) {
    std::printf("error: core_init failed\n");
    return 1;
  }
  make_swing_samples(g_samples);

  const std::uint32_t loop_iterations = 1000000;
  const std::uint32_t loop_ticks = ticks_for_known_loop(loop_iterations);
  const Timing base = time_cycles(empty_step);
  const Timing core = time_cycles(core_step);
  const Timing ident = time_cycles(core_ident_step);
  const std::uint32_t tsk_stack = stack_bytes_of_one_cycle();
  core_select(5);  // the adaptive TSK over the same model
  const Timing adaptive = time_cycles(core_step);
  const std::uint32_t adaptive_stack = stack_bytes_of_one_cycle();
  core_select(4);  // the two-input TSK (core/models/tsk2_model.hpp)
  const Timing tsk2 = time_cycles(core_step);
  const std::uint32_t tsk2_stack = stack_bytes_of_one_cycle();
  core_select(6);  // the TSK of state-feedback laws (core/models/pdc_tsk_model.hpp)
  const Timing pdc = time_cycles(core_step);
  const std::uint32_t pdc_stack = stack_bytes_of_one_cycle();
  // The same law behind the reference shaper, its acceleration bound (1 °/s²) far below the
  // move's 27.7 °/s², so that every cycle runs the filter rather than the pass-through.
  core_set_shaper(47.1f, 1.0f);
  const Timing shaped = time_cycles(core_step);
  const std::uint32_t shaped_stack = stack_bytes_of_one_cycle();
  core_set_shaper(0.0f, 0.0f);
  core_select(0);
  const std::uint32_t stack = adaptive_stack > tsk_stack ? adaptive_stack : tsk_stack;

  std::printf("known_loop_instructions=%lu known_loop_ticks=%lu\n",
              static_cast<unsigned long>(2 * loop_iterations),
              static_cast<unsigned long>(loop_ticks));
  // newlib-nano's printf has no %llu; the totals fit in 32 bits (~50 ticks x 10200 cycles).
  std::printf(
      "cycles=%d core_ticks=%lu base_ticks=%lu core_max_ticks=%lu base_max_ticks=%lu\n", kCycles,
      static_cast<unsigned long>(core.total_ticks), static_cast<unsigned long>(base.total_ticks),
      static_cast<unsigned long>(core.max_ticks), static_cast<unsigned long>(base.max_ticks));
  std::printf("ident_ticks=%lu ident_max_ticks=%lu\n",
              static_cast<unsigned long>(ident.total_ticks),
              static_cast<unsigned long>(ident.max_ticks));
  std::printf("adaptive_ticks=%lu adaptive_max_ticks=%lu\n",
              static_cast<unsigned long>(adaptive.total_ticks),
              static_cast<unsigned long>(adaptive.max_ticks));
  std::printf("tsk2_ticks=%lu tsk2_max_ticks=%lu tsk2_stack_bytes=%lu\n",
              static_cast<unsigned long>(tsk2.total_ticks),
              static_cast<unsigned long>(tsk2.max_ticks), static_cast<unsigned long>(tsk2_stack));
  std::printf("pdc_ticks=%lu pdc_max_ticks=%lu pdc_stack_bytes=%lu\n",
              static_cast<unsigned long>(pdc.total_ticks),
              static_cast<unsigned long>(pdc.max_ticks), static_cast<unsigned long>(pdc_stack));
  std::printf("shaped_ticks=%lu shaped_stack_bytes=%lu\n",
              static_cast<unsigned long>(shaped.total_ticks),
              static_cast<unsigned long>(shaped_stack));
  std::printf("stack_bytes=%lu dwt_cyccnt=%s\n", static_cast<unsigned long>(stack),
              dwt_counts() ? "counts" : "absent");
  return 0;
}
