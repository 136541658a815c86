// sim/rng.hpp — seeded randomness that is bit-identical on every platform.
//
// std::normal_distribution is implementation-defined, so the normal draw is written out
// (Marsaglia's polar method) on top of std::mt19937_64, whose sequence the standard fixes.
#ifndef SIM_RNG_HPP
#define SIM_RNG_HPP

#include <cstdint>
#include <random>

namespace sim {

/// SplitMix64 step: decorrelates consecutive seeds (trial i of a batch gets mix(seed + i)).
constexpr std::uint64_t mix_seed(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(mix_seed(seed)) {}

  /// Uniform in [0, 1) with 53 random bits.
  double uniform() noexcept { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }

  /// Standard normal N(0, 1). The polar method draws two at a time; every other call returns
  /// the spare, inline (half of the sensor model's draws).
  double normal() noexcept {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    return normal_pair();
  }

 private:
  double normal_pair() noexcept;  // draws a pair, keeps one as the spare, returns the other

  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace sim

#endif  // SIM_RNG_HPP
