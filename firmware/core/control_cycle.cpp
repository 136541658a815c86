#include "control_cycle.hpp"

#include <cmath>

namespace fw {

float ControlCycle::accel_angle_rad(const ImuSample& s) const noexcept {
  const float along = mounting_.along_sign * s.accel_m_s2[mounting_.along_axis];
  return std::atan2(along, s.accel_m_s2[mounting_.up_axis]) - level_offset_rad_;
}

CycleOutput ControlCycle::run(const ImuSample& s, float dt_s) noexcept {
  CycleOutput out;
  out.rate_rad_s = mounting_.gyro_sign * s.gyro_rad_s[mounting_.gyro_axis];
  out.theta_rad = filter_.update(out.rate_rad_s, accel_angle_rad(s), dt_s);
  out.estimate_valid = filter_.valid();

  out.ref_rad = trajectory_.at(move_elapsed_s_);
  if (trajectory_.running()) move_elapsed_s_ += dt_s;
  last_ref_rad_ = out.ref_rad;

  out.command = kind_ == ControllerKind::Pid
                    ? pid_.update(out.ref_rad, out.theta_rad, out.rate_rad_s, dt_s)
                    : tsk_.update(out.ref_rad, out.theta_rad, dt_s);
  out.pulse_us[0] = map_.pulse_us(out.command.u1_pct);
  out.pulse_us[1] = map_.pulse_us(out.command.u2_pct);
  return out;
}

}  // namespace fw
