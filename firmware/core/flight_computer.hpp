// core/flight_computer.hpp — the firmware's loop logic, wired to its ports and drivers.
//
// Every period: read the MPU6050, judge the sample, run the control cycle, apply the
// failsafes, drive the ESCs (flight pulses only when armed; idle otherwise; the ESC
// calibration's pulses while it runs), and emit one telemetry frame. Command lines arrive
// byte by byte through on_byte() and act at once; each gets an acknowledgement frame.
// The same object runs on the ESP32 (esp32/src/main.cpp) and on the host, where the I²C bus is
// a simulated MPU6050 register file and the PWM channels are simulated ESCs.
#ifndef FW_CORE_FLIGHT_COMPUTER_HPP
#define FW_CORE_FLIGHT_COMPUTER_HPP

#include <cstdint>

#include "control/calibrator.hpp"
#include "core/control_cycle.hpp"
#include "core/ident_mode.hpp"
#include "core/imu_monitor.hpp"
#include "core/loop_timer.hpp"
#include "core/motor_test.hpp"
#include "core/params.hpp"
#include "core/ports.hpp"
#include "core/profile.hpp"
#include "core/supervisor.hpp"
#include "core/watchdog.hpp"
#include "drivers/calibration_store.hpp"
#include "drivers/esc.hpp"
#include "drivers/esc_calibration.hpp"
#include "drivers/mpu6050.hpp"
#include "link/command.hpp"
#include "link/telemetry.hpp"

namespace fw {

using Calibrator = control::Calibrator<float>;

struct FlightConfig {
  std::uint32_t period_us = 20000;  // Ts
  Mpu6050Config imu{};
  ImuMounting mounting{};
  EscLimits esc{};
  control::CalibrationProcedure calibration{};  // sample counts; refuse if the bar moved
  std::uint32_t esc_cal_high_ms = 8000, esc_cal_low_ms = 4000;
  float max_move_deg = 30.0f;  // |theta0|, |thetaf| of a trajectory
  float max_move_time_s = 20.0f;
  std::uint32_t land_ramp_ms = 2000;           // link-loss landing: pulses ramp to idle
  std::uint32_t watchdog_timeout_us = 100000;  // 5 periods without a cycle start
  MotorTestLimits motor_test{};
};

struct Ports {
  Mpu6050& imu;
  Esc& esc1;
  Esc& esc2;
  Storage& storage;
  ByteSink& link;
  Clock& clock;
};

class FlightComputer {
 public:
  explicit FlightComputer(const Ports& ports) noexcept;

  /// Starts the ESCs at idle, the IMU and the laws of a controller profile, then sets its
  /// parameter values (each through set_param(); a refused one makes begin() return false and
  /// leaves that parameter at its default), loads the calibration. Returns false if a part
  /// failed; the loop still runs (disarmed, reporting the fault) so the link stays up.
  /// `engines` must be build_engines(profile); the laws read them in place, so they must
  /// outlive the flight computer: kDefaultEngines, built by the compiler, lie in flash (the
  /// target carries no builder); a profile given at run time needs its builder's storage.
  bool begin(const FlightConfig& config, const FirmwareProfile& profile,
             const ProfileEngines& engines) noexcept;
  bool begin(const FlightConfig&, const FirmwareProfile&,
             const ProfileEngines&&) noexcept = delete;  // would dangle

  /// Runs a cycle if one is due (call as often as possible); true if it ran.
  bool poll() noexcept;
  /// Runs one cycle now.
  void run_cycle() noexcept;
  /// One received command byte.
  void on_byte(std::uint8_t byte) noexcept;

  // ---- inspection (telemetry, tests) ----------------------------------------------------------
  State state() const noexcept { return supervisor_.state(); }
  Fault fault() const noexcept { return supervisor_.fault(); }
  ImuHealth imu_health() const noexcept { return health_; }
  const Telemetry& last_telemetry() const noexcept { return telemetry_; }
  const Params& params() const noexcept { return params_; }
  const Calibration& calibration() const noexcept { return calibration_; }
  const CommandStats& command_stats() const noexcept { return reader_.stats(); }
  Result last_result() const noexcept { return last_result_; }
  const ControlCycle& cycle() const noexcept { return cycle_; }
  /// Fed at the start of every cycle; whoever can reset the processor checks it.
  const Watchdog& watchdog() const noexcept { return watchdog_; }
  bool landing() const noexcept { return landing_; }
  const MotorTest& motor_test() const noexcept { return motor_test_; }
  const IdentMode& ident() const noexcept { return ident_; }

 private:
  Result execute(const Command& c) noexcept;
  Result arm() noexcept;
  Result start_move(const Command& c) noexcept;
  Result start_calibration(Calibrator::Kind kind) noexcept;
  Result start_esc_calibration(const char* token) noexcept;
  Result start_motor_test(const Command& c) noexcept;
  Result start_ident(const Command& c) noexcept;
  void ident_step(CycleOutput& out) noexcept;
  Result read_param(const char* name) noexcept;
  void disarm() noexcept;
  void apply_params() noexcept;
  void calibration_step(const ImuSample& s) noexcept;
  void finish_calibration(CommandCode code, Result r) noexcept;
  void check_faults(const CycleOutput& out, bool late, std::uint32_t now_us) noexcept;
  void drive_outputs(const CycleOutput& out, std::uint32_t now_us) noexcept;
  void land_step(std::uint32_t now_us) noexcept;
  void idle_outputs() noexcept;
  void send_telemetry(const CycleOutput& out) noexcept;
  void send_rule_degrees(const CycleOutput& out) noexcept;
  void send_ack(CommandCode code, std::uint8_t result) noexcept;
  std::uint32_t now_ms() const noexcept { return static_cast<std::uint32_t>(elapsed_us_ / 1000u); }

  Ports ports_;
  FlightConfig config_{};
  Params params_{};
  ControlCycle cycle_{};
  Supervisor supervisor_{};
  ImuMonitor monitor_{};
  LoopTimer timer_{};
  Calibrator calibrator_{};
  EscCalibration esc_calibration_;
  MotorTest motor_test_{};
  IdentMode ident_{};
  // The flight map; the motor test's pulses go through it too.
  control::PulseMap<float> pulse_map_{};
  control::MamdaniParams<float> mamdani_built_from_{};
  bool mamdani_built_ = false;
  control::TskSettings<float> tsk2_applied_from_{};
  bool tsk2_applied_ = false;
  CommandReader reader_{};
  Calibration calibration_{};
  Telemetry telemetry_{};
  CycleOutput last_out_{};
  Watchdog watchdog_{};
  ImuHealth health_ = ImuHealth::ReadError;
  Result last_result_ = Result::Ok;
  std::uint64_t elapsed_us_ = 0;
  std::uint32_t last_start_us_ = 0;
  std::uint32_t last_command_us_ = 0;
  std::uint32_t land_start_us_ = 0;
  std::uint16_t land_from_us_[2] = {0, 0};
  bool landing_ = false;
  std::uint16_t seq_ = 0;
  std::uint16_t cycle_us_ = 0;
  bool imu_ready_ = false;
  bool calibration_loaded_ = false;
  bool started_ = false;
};

}  // namespace fw

#endif  // FW_CORE_FLIGHT_COMPUTER_HPP
