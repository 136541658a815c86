// core/control_cycle.hpp — the portable control cycle: estimator, reference, law, pulses.
//
// One call of run() per loop period: IMU sample in, the angle estimate, the reference, the
// selected law's rotor commands and the two ESC pulses out. It does no I/O, reads no clock and
// allocates nothing, so the same object runs on the ESP32, on the host against the simulator
// and under QEMU for the instruction count. Whether the pulses reach the motors is the
// supervisor's decision, not this class's.
#ifndef FW_CORE_CONTROL_CYCLE_HPP
#define FW_CORE_CONTROL_CYCLE_HPP

#include <cmath>

#include "complementary_filter.hpp"
#include "imu_sample.hpp"
#include "pid_law.hpp"
#include "pulse_map.hpp"
#include "rotor_command.hpp"
#include "trajectory.hpp"
#include "tsk_law.hpp"

namespace fw {

struct CycleOutput {
  float ref_rad = 0.0f;
  float theta_rad = 0.0f;
  bool estimate_valid = true;  // false: the estimator refused a non-finite update
  float rate_rad_s = 0.0f;
  RotorCommand command{};
  float pulse_us[2] = {0.0f, 0.0f};
};

template <typename S>
class BasicControlCycle {
 public:
  /// Configures the TSK law; the PID needs no model. Returns the TSK build status.
  tsk::Status configure(const BasicTskModel<S>& model) noexcept { return tsk_.configure(model); }

  void set_mounting(const ImuMounting& m) noexcept { mounting_ = m; }
  void set_level_offset_rad(float offset) noexcept { level_offset_rad_ = offset; }
  float level_offset_rad() const noexcept { return level_offset_rad_; }
  void set_alpha(float alpha) noexcept { filter_.set_alpha(alpha); }
  void set_pulse_map(const PulseMap& map) noexcept { map_ = map; }
  void set_pid_gains(const PidGains& g) noexcept { pid_.set_gains(g); }
  void select(ControllerKind kind) noexcept { kind_ = kind; }
  ControllerKind controller() const noexcept { return kind_; }
  bool controller_valid() const noexcept { return kind_ == ControllerKind::Pid || tsk_.valid(); }
  const BasicTskLaw<S>& tsk_law() const noexcept { return tsk_; }

  /// Forgets the laws' memory (integrals, previous error); done at arming.
  void reset_law() noexcept {
    pid_.reset();
    tsk_.reset();
  }
  /// Forgets the estimate; the next sample restarts it from the accelerometer.
  void reset_estimator() noexcept { filter_.reset(); }

  /// Holds a constant reference (stops any move).
  void hold(float theta_rad) noexcept { trajectory_.hold(theta_rad); }
  /// Starts the parabolic move; its time counts from the next run().
  void start_move(float theta0_rad, float thetaf_rad, float tf_s) noexcept {
    trajectory_.start(theta0_rad, thetaf_rad, tf_s);
    move_elapsed_s_ = 0.0f;
  }
  bool move_running() const noexcept { return trajectory_.running(); }
  float last_ref_rad() const noexcept { return last_ref_rad_; }

  /// Tilt from gravity with the level offset removed (used by calibration and run()).
  float accel_angle_rad(const ImuSample& s) const noexcept {
    const float along = mounting_.along_sign * s.accel_m_s2[mounting_.along_axis];
    return std::atan2(along, s.accel_m_s2[mounting_.up_axis]) - level_offset_rad_;
  }

  CycleOutput run(const ImuSample& s, float dt_s) noexcept {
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

 private:
  ComplementaryFilter filter_{};
  Trajectory trajectory_{};
  BasicTskLaw<S> tsk_{};
  PidLaw pid_{};
  PulseMap map_{};
  ImuMounting mounting_{};
  ControllerKind kind_ = ControllerKind::Tsk;
  float level_offset_rad_ = 0.0f;
  float move_elapsed_s_ = 0.0f;
  float last_ref_rad_ = 0.0f;
};

// Compiled once, in control_cycle.cpp, for the firmware's two engine scalars.
extern template class BasicControlCycle<float>;
extern template class BasicControlCycle<tsk::q16_16>;

using ControlCycle = BasicControlCycle<float>;

}  // namespace fw

#endif  // FW_CORE_CONTROL_CYCLE_HPP
