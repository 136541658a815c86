// core/supervisor.hpp — arming state machine and failsafes.
//
//   Disarmed --arm (level, idle, IMU ok)--> Armed --any fault--> Failsafe --disarm--> Disarmed
//   Armed --disarm--> Disarmed;  Disarmed <--> Calibrating (gyro, level, ESC)
//
// The motors run only in Armed. Boot state is Disarmed. A fault latches: the motors stay at
// idle in Failsafe until an explicit disarm, so a glitch that clears by itself cannot restart
// the rotors. Faults seen while disarmed are remembered (telemetry) but change no state.
#ifndef FW_CORE_SUPERVISOR_HPP
#define FW_CORE_SUPERVISOR_HPP

#include <cstdint>

#include "core/result.hpp"

namespace fw {

enum class State : std::uint8_t { Disarmed = 0, Armed = 1, Failsafe = 2, Calibrating = 3 };

enum class Fault : std::uint8_t {
  None = 0,
  AngleLimit = 1,      // |theta| beyond the limit
  ImuRead = 2,         // I²C transfer failed
  ImuImplausible = 3,  // NaN, stuck, saturated or |a| far from 1 g
  LoopOverrun = 4,     // a cycle took longer than the period or started a period late
  LinkTimeout = 5,     // no valid command for link_timeout_s while a trajectory runs
  Controller = 6,      // the control law reported an unusable result
  Estimate = 7,        // the angle estimate would have been non-finite
  LinkLost = 8,        // no valid command for link_loss_s while armed: landed and disarmed
};

constexpr const char* to_string(Fault f) noexcept {
  switch (f) {
    case Fault::None: return "none";
    case Fault::AngleLimit: return "angle limit";
    case Fault::ImuRead: return "imu read error";
    case Fault::ImuImplausible: return "imu implausible";
    case Fault::LoopOverrun: return "loop overrun";
    case Fault::LinkTimeout: return "link timeout";
    case Fault::Controller: return "controller fault";
    case Fault::Estimate: return "estimate not finite";
    case Fault::LinkLost: return "link lost (landed)";
  }
  return "unknown";
}

/// What arming looks at.
struct ArmCheck {
  float theta_deg;      // current estimate
  bool estimate_valid;  // the estimator has started and the IMU is healthy
  bool outputs_idle;    // both ESC outputs at the idle pulse
  bool controller_valid;
};

class Supervisor {
 public:
  State state() const noexcept { return state_; }
  Fault fault() const noexcept { return fault_; }
  bool motors_enabled() const noexcept { return state_ == State::Armed; }

  void set_arm_level_deg(float deg) noexcept { arm_level_deg_ = deg; }

  Result request_arm(const ArmCheck& c) noexcept;
  /// Always allowed; clears a latched failsafe and aborts a calibration.
  void disarm() noexcept {
    state_ = State::Disarmed;
    fault_ = Fault::None;
  }
  Result begin_calibration() noexcept;
  void end_calibration() noexcept {
    if (state_ == State::Calibrating) state_ = State::Disarmed;
  }
  /// Reports a fault: latches Failsafe when armed, only records it otherwise.
  void trip(Fault f) noexcept;

 private:
  State state_ = State::Disarmed;
  Fault fault_ = Fault::None;
  float arm_level_deg_ = 5.0f;
};

}  // namespace fw

#endif  // FW_CORE_SUPERVISOR_HPP
