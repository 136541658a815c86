// The inputs every benchmark and the instruction-count driver evaluate: 4096 errors in
// [-30, 30] degrees from a fixed 64-bit LCG (the same numbers on every platform and compiler,
// unlike std::uniform_real_distribution), cycled.
#ifndef BICOPTER_BENCH_PAPER_INPUTS_HPP
#define BICOPTER_BENCH_PAPER_INPUTS_HPP

#include <array>
#include <cstddef>
#include <cstdint>

namespace paper_inputs {

constexpr std::size_t kCount = 4096;  // a power of two: the index wraps with a mask
constexpr std::size_t kMask = kCount - 1;
static_assert((kCount & kMask) == 0, "kCount must be a power of two");

inline std::array<double, kCount> make(double range = 30.0) {
  std::array<double, kCount> x{};
  std::uint64_t state = 0x2545F4914F6CDD1DULL;
  for (double& v : x) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;   // Knuth's MMIX LCG
    const double unit = static_cast<double>(state >> 11) * 0x1.0p-53;  // [0, 1)
    v = (2.0 * unit - 1.0) * range;
  }
  return x;
}

template <typename T>
std::array<T, kCount> as(const std::array<double, kCount>& x) {
  std::array<T, kCount> y{};
  for (std::size_t i = 0; i < kCount; ++i) y[i] = static_cast<T>(x[i]);
  return y;
}

}  // namespace paper_inputs

#endif  // BICOPTER_BENCH_PAPER_INPUTS_HPP
