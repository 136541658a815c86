// core/watchdog.hpp — the portable loop watchdog: the control loop feeds it at the start of
// every cycle; another context (a timer interrupt, the SIL bench, a test) asks expired() and
// resets the processor when it is. It catches a stalled loop and a bus read that blocks, which
// the loop itself cannot see while it is stuck. On the ESP32 the task watchdog (esp_task_wdt)
// does the same in hardware and firmware/esp32 feeds both (see docs/firmware.md).
#ifndef FW_CORE_WATCHDOG_HPP
#define FW_CORE_WATCHDOG_HPP

#include <atomic>
#include <cstdint>

namespace fw {

class Watchdog {
 public:
  /// Starts watching: expired() once `timeout_us` pass without feed(). 0 = off.
  void start(std::uint32_t now_us, std::uint32_t timeout_us) noexcept {
    timeout_us_.store(timeout_us, std::memory_order_relaxed);
    feed(now_us);
  }
  void feed(std::uint32_t now_us) noexcept { fed_us_.store(now_us, std::memory_order_release); }
  /// True when the loop has not fed it for longer than the timeout (wrap-safe).
  bool expired(std::uint32_t now_us) const noexcept {
    const std::uint32_t timeout = timeout_us_.load(std::memory_order_relaxed);
    return timeout != 0 && now_us - fed_us_.load(std::memory_order_acquire) > timeout;
  }
  std::uint32_t timeout_us() const noexcept { return timeout_us_.load(std::memory_order_relaxed); }

 private:
  std::atomic<std::uint32_t> fed_us_{0};
  std::atomic<std::uint32_t> timeout_us_{0};
};

}  // namespace fw

#endif  // FW_CORE_WATCHDOG_HPP
