// core/loop_timer.hpp — fixed-rate scheduling without drift, and lateness for the failsafe.
//
// Deadlines advance by exactly one period (not "now + period"), so the average rate is exact
// whatever the jitter. A cycle that starts more than one whole period late has missed a frame:
// the schedule restarts from now and the caller is told (loop-overrun failsafe).
#ifndef FW_CORE_LOOP_TIMER_HPP
#define FW_CORE_LOOP_TIMER_HPP

#include <cstdint>

namespace fw {

class LoopTimer {
 public:
  explicit LoopTimer(std::uint32_t period_us = 20000) noexcept : period_us_(period_us) {}
  std::uint32_t period_us() const noexcept { return period_us_; }

  bool due(std::uint32_t now_us) const noexcept {
    return !started_ || static_cast<std::int32_t>(now_us - next_us_) >= 0;
  }

  /// Marks a cycle starting at now_us; returns false if it started over a period late.
  bool start_cycle(std::uint32_t now_us) noexcept {
    if (!started_) {
      started_ = true;
      next_us_ = now_us + period_us_;
      return true;
    }
    const auto late = static_cast<std::int32_t>(now_us - next_us_);
    if (late > static_cast<std::int32_t>(period_us_)) {
      next_us_ = now_us + period_us_;
      return false;
    }
    next_us_ += period_us_;
    return true;
  }

 private:
  std::uint32_t period_us_;
  std::uint32_t next_us_ = 0;
  bool started_ = false;
};

}  // namespace fw

#endif  // FW_CORE_LOOP_TIMER_HPP
