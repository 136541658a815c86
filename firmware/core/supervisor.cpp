#include "supervisor.hpp"

namespace fw {

Result Supervisor::request_arm(const ArmCheck& c) noexcept {
  if (state_ != State::Disarmed) return Result::WrongState;  // includes a latched failsafe
  if (!c.estimate_valid) return Result::ImuUnhealthy;
  if (!c.controller_valid) return Result::ControllerInvalid;
  if (!c.outputs_idle) return Result::NotIdle;
  if (!(c.theta_deg <= arm_level_deg_ && c.theta_deg >= -arm_level_deg_)) return Result::NotLevel;
  state_ = State::Armed;
  fault_ = Fault::None;
  return Result::Ok;
}

Result Supervisor::begin_calibration() noexcept {
  if (state_ == State::Calibrating) return Result::Busy;
  if (state_ != State::Disarmed) return Result::WrongState;
  state_ = State::Calibrating;
  return Result::Ok;
}

void Supervisor::trip(Fault f) noexcept {
  if (f == Fault::None) return;
  if (state_ == State::Armed) {
    state_ = State::Failsafe;
    fault_ = f;
  } else if (state_ != State::Failsafe) {
    fault_ = f;  // keep the fault that latched the failsafe, not later consequences
  }
}

}  // namespace fw
