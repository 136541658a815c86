// sim/loop.hpp — one closed-loop trial: RK4 plant + rotors at 1 ms under a ZOH controller.
//
// First the calibration phase (sim/calibration.hpp): the firmware's gyro and level
// calibrations on the bar at rest, motors off; every sample after it reaches the estimator
// corrected by what they measured.
// Per control period k (t_k = k·Ts): sample the IMU (truth delayed by the DLPF), fuse it into
// θ̂, call the controller with r(t_k) and θ̂, let a forced-rotor disturbance override it, turn the
// duties into quantised pulses and hand them to the ESCs after the computation delay. Each ESC
// latches the requested pulse at its own frame instants; between latches the pulse is held.
// The state (θ, θ', ω1, ω2) is integrated with inputs held over each plant step: the rotor lags
// exactly, the bar by RK4 (sim/rig.hpp); the control period is sim::BenchStepper.
#ifndef SIM_LOOP_HPP
#define SIM_LOOP_HPP

#include "sim/bench_stepper.hpp"
#include "sim/config.hpp"
#include "sim/controller.hpp"
#include "sim/metrics.hpp"
#include "sim/trace.hpp"

namespace sim {

/// What a trial keeps of its signals. The metrics are the same bit for bit either way.
enum class Recording {
  Trace,        ///< every column of the trace (plots, trace.csv)
  MetricsOnly,  ///< only t, r, θ, θ̂, the duties and the forced flag: what the metrics read
};

struct TrialResult {
  CalibrationResult calibration;  ///< the calibration phase before the trial
  Trace trace;
  Metrics truth;     ///< metrics on the true angle
  Metrics estimate;  ///< metrics on the estimate (what the paper could measure)
};

/// Runs one trial; the config must have passed validate(). The controller is reset first.
/// Deterministic: the same config (seed included) gives bit-identical results.
TrialResult run_trial(const SimConfig& config, Controller& controller);

/// The same trial into `out`, reusing its trace's buffers: run back to back (a Monte Carlo
/// worker, the tuner), trials allocate nothing for their trace once it has grown to full length.
void run_trial(const SimConfig& config, Controller& controller, Recording recording,
               TrialResult& out);

/// The same trial with the plant integrated by `integrator`: the RK4 references the plant step
/// is checked against (trials use the default).
void run_trial(const SimConfig& config, Controller& controller, Recording recording,
               TrialResult& out, const PlantIntegrator& integrator);

/// Two trials (distinct controllers) on one thread in lockstep, each into its result as
/// run_trial() would leave it, bit for bit. When they have the same periods, their plant steps
/// run in the lanes of one instruction stream (sim/rig_pair.hpp), which costs little more than
/// one trial's; otherwise they run one after the other.
void run_trial_pair(const SimConfig* const configs[2], Controller* const controllers[2],
                    const Recording recordings[2], TrialResult* const results[2]);

/// The metrics window of a config (t0, θ0, θf from the last move of its trajectory).
MetricsWindow metrics_window(const SimConfig& config);

}  // namespace sim

#endif  // SIM_LOOP_HPP
