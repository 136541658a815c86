// The instruction counter of each emulated target (QEMU with -icount shift=0 runs one
// instruction per virtual nanosecond):
//   RISC-V   minstret, read with csrr: counts retired instructions exactly.
//   ARMv6-M  SysTick on the processor clock (16 MHz on QEMU's micro:bit, so about 62.5
//            instructions per tick); the measurement calibrates it against a loop of known
//            length instead of assuming the ratio.
#ifndef TSK_TESTS_CROSS_NOFPU_COUNTER_HPP
#define TSK_TESTS_CROSS_NOFPU_COUNTER_HPP

#include <cstdint>

namespace counter {

#if defined(__riscv)

inline void start() noexcept {}
inline std::uint32_t now() noexcept {
  std::uint32_t v;
  __asm__ volatile("csrr %0, minstret" : "=r"(v));
  return v;
}
inline std::uint32_t elapsed(std::uint32_t from, std::uint32_t to) noexcept { return to - from; }
#define COUNTER_READ_SP "mv %0, sp"
// 2 instructions per iteration.
#define COUNTER_LOOP "1: addi %0, %0, -1\n   bnez %0, 1b\n"
#define COUNTER_LOOP_REG "+r"

#elif defined(__ARM_ARCH_6M__)

inline volatile std::uint32_t& reg(std::uint32_t address) noexcept {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}
inline void start() noexcept {
  reg(0xE000E014) = 0x00FFFFFFu;  // SYST_RVR
  reg(0xE000E018) = 0;            // SYST_CVR
  reg(0xE000E010) = 0x5;          // enable, processor clock, no interrupt
}
inline std::uint32_t now() noexcept { return reg(0xE000E018); }
inline std::uint32_t elapsed(std::uint32_t from, std::uint32_t to) noexcept {
  return (from - to) & 0x00FFFFFFu;  // 24-bit down-counter
}
#define COUNTER_READ_SP "mov %0, sp"
// 2 instructions per iteration.
#define COUNTER_LOOP ".syntax unified\n1: subs %0, %0, #1\n   bne 1b\n"
#define COUNTER_LOOP_REG "+l"

#else
#error "no instruction counter for this target"
#endif

inline std::uint32_t stack_pointer() noexcept {
  std::uint32_t sp;
  __asm__ volatile(COUNTER_READ_SP : "=r"(sp));
  return sp;
}

/// Runs `iterations` turns of a two-instruction loop.
__attribute__((noinline)) inline void known_loop(std::uint32_t iterations) noexcept {
  __asm__ volatile(COUNTER_LOOP : COUNTER_LOOP_REG(iterations) : : "cc");
}

#undef COUNTER_READ_SP
#undef COUNTER_LOOP
#undef COUNTER_LOOP_REG

}  // namespace counter

#endif  // TSK_TESTS_CROSS_NOFPU_COUNTER_HPP
