// sil/world.hpp — the simulated bench behind the firmware's ports, for software in the loop.
//
// The bar, rotors, ESC frame latches and sensor model are the simulator's own control period
// (sim::BenchStepper, the same step sim::run_trial takes); the firmware reaches them only
// through its hardware interfaces: an MPU6050 register file on the I²C bus (fw::sim::Mpu6050Model,
// filled each period from the stepper's IMU reading) and two PWM channels whose pulses the ESCs
// latch at their own frame instants, at the frame rate the firmware configured. Time is a manual
// clock the world advances by one control period. Host only.
#ifndef FW_SIL_WORLD_HPP
#define FW_SIL_WORLD_HPP

#include <cstdint>

#include "drivers/imu_sample.hpp"
#include "drivers/pwm_channel.hpp"
#include "sim/bench_stepper.hpp"
#include "sim/config.hpp"
#include "sim_hw/fakes.hpp"
#include "sim_hw/mpu6050_model.hpp"

namespace fw::sil {

/// An ESC input as the firmware sees it: it takes pulses; the world decides when the ESC
/// latches them (frame instants at the rate the firmware configured).
class SimPwmChannel final : public PwmChannel {
 public:
  bool configure(std::uint32_t frame_hz) noexcept override {
    frame_hz_ = frame_hz;
    return frame_hz > 0;
  }
  void write_pulse_us(std::uint16_t pulse_us) noexcept override {
    pending_us_ = pulse_us;
    ++writes_;
  }
  std::uint32_t frame_hz() const noexcept { return frame_hz_; }
  std::uint16_t pending_us() const noexcept { return pending_us_; }
  std::uint64_t writes() const noexcept { return writes_; }

 private:
  std::uint32_t frame_hz_ = 0;
  std::uint16_t pending_us_ = 0;  // 0 until the firmware writes: no pulse, motor stopped
  std::uint64_t writes_ = 0;
};

struct WorldStart {
  double time_s = 0.0;          ///< world time of the first step (t = 0 is the trial's start)
  double theta_rad = 0.0;       ///< bar at rest here (0: hanging level under its restoring torque)
  double rotor_pulse_us = 0.0;  ///< rotors spinning at this held pulse's speed (0: stopped)
  std::uint64_t imu_seed = 1;   ///< the sensor model's noise stream
};

class World {
 public:
  /// `config` must have passed sim::validate(); its plant, rotors, ESC frame phase, IMU and
  /// loop step are used (its controller, estimator and trajectory are the firmware's business).
  World(const ::sim::SimConfig& config, const WorldStart& start);
  World(const World&) = delete;  // the stepper refers to this world's own config
  World& operator=(const World&) = delete;

  // ---- the ports the firmware is wired to ----------------------------------------------------
  fw::sim::Mpu6050Model& mpu() noexcept { return mpu_; }
  SimPwmChannel& pwm(int i) noexcept { return pwm_[i]; }
  fw::sim::ManualClock& clock() noexcept { return clock_; }
  /// How the IMU sits on the bar (must be the firmware's FlightConfig::mounting).
  void set_mounting(const ImuMounting& m) noexcept { mounting_ = m; }

  /// Writes this instant's reading into the MPU6050's data registers (call once per control
  /// period, before the firmware's cycle: the simulator's sensor model is per period).
  void sample_sensor();
  /// Integrates one control period (ESC frames latch the pulses the firmware wrote).
  void advance_period();
  /// Restarts the sensor model's noise stream (and its bias) from `seed`.
  void restart_imu_noise(std::uint64_t seed) { bench_.restart_imu_noise(seed); }

  // ---- truth (for traces and metrics; the firmware never sees these) ------------------------
  double time_s() const noexcept { return bench_.time_s(); }
  const ::sim::RigState& state() const noexcept { return bench_.state(); }
  double latched_pulse_us(int i) const noexcept { return bench_.latched_pulse_us(i); }
  const ::sim::ImuSample& last_imu() const noexcept { return last_imu_; }

 private:
  ::sim::SimConfig c_;  // the stepper's config: declared first, it outlives the stepper
  ::sim::BenchStepper bench_;
  ::sim::ImuSample last_imu_{};
  std::uint32_t period_us_;

  fw::sim::Mpu6050Model mpu_;
  SimPwmChannel pwm_[2];
  fw::sim::ManualClock clock_;
  ImuMounting mounting_{};
};

}  // namespace fw::sil

#endif  // FW_SIL_WORLD_HPP
