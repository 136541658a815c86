// No heap work per step: with a reused result, a trial allocates the same (small) number of
// times whatever its length, in both recording modes. Counted by replacing operator new for
// this test binary (the count is all that changes; allocation itself is the standard one).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "sim/loop.hpp"
#include "sim/scenario.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n > 0 ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's buffer): every new of this binary then pairs with
// the free below, as the sanitizers require.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n > 0 ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace {

long allocations_of_trial(sim::Scenario& s, double duration_s, sim::Recording recording,
                          sim::TrialResult& reused) {
  s.config.loop.duration_s = duration_s;
  const std::unique_ptr<sim::Controller> controller = sim::make_controller(s);
  const long before = g_allocations;
  sim::run_trial(s.config, *controller, recording, reused);
  return g_allocations - before;
}

TEST(Allocations, DoNotGrowWithTheTrialLength) {
  sim::Scenario s = sim::load_scenario(std::string(BICOPTER_SOURCE_DIR) +
                                       "/scenarios/robust_rotor2_high.toml");  // 26 s, forced
  for (const sim::Recording r : {sim::Recording::MetricsOnly, sim::Recording::Trace}) {
    sim::TrialResult reused;
    allocations_of_trial(s, 26.0, r, reused);  // the buffers grow to full length once
    const long short_trial = allocations_of_trial(s, 1.0, r, reused);
    const long long_trial = allocations_of_trial(s, 26.0, r, reused);
    EXPECT_EQ(long_trial, short_trial);
    EXPECT_LE(long_trial, 10);  // per trial: the IMU delay line and the trajectory's tables
  }
}

}  // namespace
