// sim/config.hpp — everything one trial needs, with the defaults of docs/plant.md §10.
#ifndef SIM_CONFIG_HPP
#define SIM_CONFIG_HPP

#include <cstdint>
#include <limits>
#include <string>

#include "sim/adaptive_tsk_controller.hpp"
#include "sim/calibration.hpp"
#include "sim/disturbance.hpp"
#include "sim/esc.hpp"
#include "sim/estimator.hpp"
#include "sim/imu.hpp"
#include "sim/issue.hpp"
#include "sim/linear_params.hpp"
#include "sim/mamdani_controller.hpp"
#include "sim/pid_controller.hpp"
#include "sim/plant.hpp"
#include "sim/rotor.hpp"
#include "sim/shaped_controller.hpp"
#include "sim/trajectory.hpp"
#include "sim/tsk2_controller.hpp"
#include "sim/tsk_tuning.hpp"

namespace sim {

struct LoopParams {
  double duration_s = 9.0;         ///< trial length, [0.1, 3600]
  double plant_step_s = 0.001;     ///< RK4 step, [1e-5, 0.005]; Ts must be a multiple
  double control_period_s = 0.02;  ///< Ts (zero-order hold), [0.001, 0.1]
  double compute_delay_s = 0.0;    ///< command applied this long after sampling, [0, Ts)
  double settle_s = 5.0;           ///< closed loop runs this long before t = 0, unrecorded
  double initial_theta_rad = std::numeric_limits<double>::quiet_NaN();  ///< NaN: trajectory start
  bool start_rotors_at_base = true;        ///< rotors start spun up at the base duties' speeds
  double base_duty_pct[2] = {50.0, 50.0};  ///< duties used for that initial spin
};

enum class ControllerKind { Tsk, Pid, Mamdani, Lqr, StateFeedback, AdaptiveTsk, Tsk2, PdcTsk };

struct ControllerSpec {
  ControllerKind kind = ControllerKind::Tsk;
  std::string model_path = "models/initial_tsk.toml";  ///< TSK model (relative to the scenario)
  TskTuning tsk;            ///< changes to the TSK model's design (tsk_tuning.hpp)
  AdaptiveParams adaptive;  ///< the adaptive TSK's adaptation (over the model's law)
  Tsk2Params tsk2;          ///< the two-input TSK's signals (its rules are the model's)
  Tsk2Tuning tsk2_tuning;   ///< scaling gains of the two-input TSK's model (tsk_tuning.hpp)
  PidParams pid;
  MamdaniParams mamdani;
  LqrParams lqr;
  StateFeedbackParams state_feedback;
  PdcParams pdc_tsk;         ///< the TSK of local state-feedback laws
  DesignPlantParams design;  ///< the nominal model lqr, state_feedback and pdc_tsk design on
  ReferenceShaperParams reference_shaper;  ///< shapes the reference of every kind
};

struct MetricsParams {
  double eval_start_s = 0.0;     ///< error metrics use samples from here on
  double steady_window_s = 1.0;  ///< W for the steady-state error
};

struct MonteCarloParams {
  int trials = 0;         ///< 0: a single trial
  bool randomise = true;  ///< draw each trial's parameters from docs/plant.md §10's ranges
  int threads = 0;        ///< 0: all hardware threads
};

struct SimConfig {
  std::string name = "unnamed";
  std::uint64_t seed = 1;
  PlantParams plant;
  RotorParams rotor[2] = {RotorParams{}, default_rotor2()};
  EscParams esc;
  CommandMapping mapping;
  ImuParams imu;
  CalibrationParams calibration;
  EstimatorParams estimator;
  LoopParams loop;
  TrajectorySpec trajectory;
  DisturbanceSpec disturbance;
  ControllerSpec controller;
  MetricsParams metrics;
  MonteCarloParams montecarlo;
};

/// Every range and consistency check of every part.
Issues validate(const SimConfig& c);
const char* to_string(ControllerKind k) noexcept;

}  // namespace sim

#endif  // SIM_CONFIG_HPP
