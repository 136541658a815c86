// core/motor_test.hpp — a bounded, time-limited spin of one motor on a disarmed rig.
//
// `motor MOTOR PCT DURATION_S` checks an ESC, the wiring and the spin direction without
// arming: one rotor gets the pulse of PCT through the flight pulse map (so never above
// pulse_max_us), the other stays at idle. This class holds the request's own bounds and its
// clock; the flight computer adds the state rules (disarmed, no failsafe remembered, IMU
// healthy, nothing else driving the ESCs) and the aborts (stop, disarm, any failsafe, no valid
// command for link_timeout_s).
#ifndef FW_CORE_MOTOR_TEST_HPP
#define FW_CORE_MOTOR_TEST_HPP

#include <cstdint>

#include "result.hpp"

namespace fw {

struct MotorTestLimits {
  float max_pct = 30.0f;        // of the flight command window
  float max_duration_s = 3.0f;  // a test longer than this is a flight, and needs arming
};

class MotorTest {
 public:
  /// Starts the test if motor is 1 or 2, 0 <= pct <= max_pct and 0 < duration_s <=
  /// max_duration_s (NaN fails); OutOfRange otherwise, nothing changed. Its time counts from
  /// the next tick().
  Result start(float motor, float pct, float duration_s, const MotorTestLimits& limits) noexcept {
    if (!(motor == 1.0f || motor == 2.0f)) return Result::OutOfRange;
    if (!(pct >= 0.0f && pct <= limits.max_pct)) return Result::OutOfRange;
    if (!(duration_s > 0.0f && duration_s <= limits.max_duration_s)) return Result::OutOfRange;
    motor_ = motor == 1.0f ? 0 : 1;
    pct_ = pct;
    started_ = false;
    duration_ms_ = static_cast<std::uint32_t>(duration_s * 1000.0f + 0.5f);
    active_ = true;
    return Result::Ok;
  }
  /// Ends the test once its duration has passed; true while it still runs at now_ms.
  bool tick(std::uint32_t now_ms) noexcept {
    if (active_ && !started_) {
      start_ms_ = now_ms;
      started_ = true;
    }
    if (active_ && now_ms - start_ms_ >= duration_ms_) active_ = false;
    return active_;
  }
  void abort() noexcept { active_ = false; }

  bool active() const noexcept { return active_; }
  int motor_index() const noexcept { return motor_; }  // 0 or 1
  float pct() const noexcept { return pct_; }

 private:
  bool active_ = false, started_ = false;
  int motor_ = 0;
  float pct_ = 0.0f;
  std::uint32_t start_ms_ = 0, duration_ms_ = 0;
};

}  // namespace fw

#endif  // FW_CORE_MOTOR_TEST_HPP
