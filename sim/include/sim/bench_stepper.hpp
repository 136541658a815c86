// sim/bench_stepper.hpp — the bench over one control period: plant, ESC frames, IMU delay.
//
// What happens between two controller updates, for the simulator's closed loop and for the
// firmware's software-in-the-loop world alike. Period k starts at t_k = k·Ts. The pulses the
// controller asks for at t_k reach the ESCs after the computation delay; each ESC latches the
// requested pulse at its own frame instants (anchor + (phase + n)/f_frame) and holds it, which
// sets its rotor's steady speed. The bar and rotors are integrated at the plant step with the
// latched pulses and the disturbance torque held over each step. The true motion after every
// plant step goes into a short history, so the IMU reads it one DLPF group delay late. A payload
// step changes the plant from the period it falls in.
#ifndef SIM_BENCH_STEPPER_HPP
#define SIM_BENCH_STEPPER_HPP

#include <cstdint>
#include <limits>
#include <vector>

#include "sim/config.hpp"
#include "sim/imu.hpp"
#include "sim/rig.hpp"

namespace sim {

/// The draws a trial makes from its seed, in this order: each ESC's frame phase (when random),
/// the IMU's noise seed, then the noise seed of the calibration phase before the trial.
/// Whoever builds a bench for a config's trial uses these.
struct TrialDraws {
  double esc_phase[2] = {0.0, 0.0};  ///< fraction of a frame, [0, 1)
  std::uint64_t imu_seed = 0;
  std::uint64_t calibration_seed = 0;
};
TrialDraws trial_draws(const SimConfig& config);

/// How the plant is integrated: RigModel::step (what every trial uses) or, as the reference it
/// is checked against, classical RK4 of the whole state (derivatives(), the rotor lags
/// included) with `substeps` RK4 steps per plant step.
struct PlantIntegrator {
  bool reference_rk4 = false;
  int substeps = 1;
};

struct BenchStart {
  std::int64_t period = 0;           ///< index k of the first period (t = k·Ts)
  double frame_anchor_s = 0.0;       ///< the ESC frame grids' origin
  double esc_phase[2] = {0.0, 0.0};  ///< fraction of a frame, [0, 1)
  double theta_rad = 0.0;            ///< the bar's angle here
  double rate_rad_s = 0.0;           ///< and its rate (0: at rest)
  double pulse_us[2] = {0.0, 0.0};   ///< the pulse each ESC holds at the start
  bool rotors_at_speed = true;       ///< rotors at their pulse's steady speed (false: stopped)
  std::uint64_t imu_seed = 1;        ///< the sensor model's noise stream
  PlantIntegrator integrator{};
};

class BenchStepper {
 public:
  /// `config` must have passed validate() and outlive the stepper; its plant, rotors,
  /// disturbances, IMU and loop timing are used. No ESC sees frames until set_frame_rate_hz().
  BenchStepper(const SimConfig& config, const BenchStart& start);

  /// The frame rate ESC `esc` runs at from now on (0: no frames, the pulse stays held). A new
  /// rate puts its frames on the grid anchor + (phase + n)/rate, first one at or after now.
  void set_frame_rate_hz(int esc, double rate_hz) noexcept;
  /// The IMU's reading at this period's start (the true motion one DLPF delay ago).
  ImuSample sample_imu() noexcept;
  /// Restarts the sensor model's noise stream (and its bias) from `seed`.
  void restart_imu_noise(std::uint64_t seed);
  /// Integrates this period with the pulses requested at its start; then the next one begins.
  void advance_period(const double requested_pulse_us[2]) noexcept;
  /// Whether two benches can advance their periods together (both step the plant with
  /// RigModel::step, the same number of plant steps per period).
  static bool can_pair(const BenchStepper& a, const BenchStepper& b) noexcept;
  /// advance_period() of two benches (can_pair) at once, their plant steps in the lanes of one
  /// instruction stream (sim/rig_pair.hpp): each ends bit for bit as advance_period() leaves it.
  static void advance_periods(BenchStepper* const benches[2],
                              const double* const requested_pulse_us[2]) noexcept;

  std::int64_t period() const noexcept { return period_; }
  double time_s() const noexcept { return static_cast<double>(period_) * control_period_s_; }
  const RigState& state() const noexcept { return x_; }
  double latched_pulse_us(int esc) const noexcept { return esc_[esc].latched_us; }
  /// The plant and rig of the current period (with its payload).
  const PlantParams& plant() const noexcept { return plant_; }
  const RigModel& model() const noexcept { return model_; }

 private:
  struct Esc {
    double frame_period_s = 0.0;  // 0: no frames
    double next_frame_s = 0.0;
    double phase = 0.0;
    double latched_us = 0.0;
    double requested_us = 0.0;
  };
  void use_payload_of(double t_s) noexcept;
  void latch(Esc& esc, int i, double t_s) noexcept;
  void update_next_latch() noexcept;  // the earliest next frame of an ESC with frames
  void step_reference() noexcept;
  // One period's plant step j at t_j: the ESCs and the disturbance before it, the IMU's delay
  // line after it; then the period's end state.
  void prepare_step(int j, double tj, const double requested_pulse_us[2]) noexcept;
  bool next_history_slot(int j) noexcept;  // true: the delay line stores step j's state
  void record_step(int j, const RigState& x) noexcept;
  void finish_period(const RigState& x) noexcept;
  ImuTruth truth() const noexcept;
  ImuTruth delayed_truth() const noexcept;

  const SimConfig& c_;
  PlantParams plant_;
  RigModel model_;
  RotorAero aero_;
  RigStep step_;
  PlantIntegrator integrator_;
  RigState x_;
  RigHold hold_;
  Esc esc_[2];
  double max_speed_[2] = {0.0, 0.0};  // each rotor's, for latching pulses
  double next_latch_s_ = std::numeric_limits<double>::infinity();
  Imu imu_;
  double control_period_s_, plant_step_s_, imu_delay_s_, frame_anchor_s_;
  int substeps_, delay_steps_;
  bool need_accel_, has_torque_;
  std::int64_t period_;
  const PayloadStep* payload_ = nullptr;
  std::vector<ImuTruth> history_;  // ring, one entry per plant step
  std::size_t head_ = 0;
};

}  // namespace sim

#endif  // SIM_BENCH_STEPPER_HPP
