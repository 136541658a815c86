// sil/trial.hpp — a scenario flown by the firmware in SIL, and the same scenario in the pure
// simulation with the same controller, so the two can be compared.
//
// The SIL trial is flown the way a user flies the bench, through link command lines: the
// firmware boots with the bar hanging level and the rotors stopped, `cal gyro` and `cal level`
// (on the calibration samples of the pure simulation's calibration phase), `arm`, `traj 0 θ0 2`
// brings the bar to the scenario's initial angle, it holds there for the scenario's settle
// time, then each move of the scenario is one `traj` line sent at its start time, with a `ping`
// heartbeat every 0.2 s while armed (the link-timeout failsafe wants one), and `disarm` at the
// end. The settle phase uses the scenario's IMU noise stream and ESC phases (trial_draws), so
// from then on the sensor noise is the pure simulation's, sample for sample.
#ifndef FW_SIL_TRIAL_HPP
#define FW_SIL_TRIAL_HPP

#include <string>
#include <vector>

#include "core/params.hpp"
#include "core/profile.hpp"
#include "core/tsk_model.hpp"
#include "sil/bench.hpp"
#include "sim/loop.hpp"
#include "sim/tsk_controller.hpp"

namespace fw::sil {

/// The firmware's TSK model in the simulator's form (same terms and consequents, in double).
::sim::TskModel to_sim_model(const TskModel& m);

/// `config` with the settings the firmware fixes made equal to the firmware's: command window
/// (pulse map), complementary filter weight, control period, ESC frame rate, IMU DLPF and
/// ranges. Everything else (plant, rotors, sensor noise, trajectory, seed) is the scenario's.
::sim::SimConfig firmware_matched(::sim::SimConfig config, const Params& params = {},
                                  const FlightConfig& firmware = {});

/// Reasons a scenario cannot be flown in SIL (empty when it can): a Kalman estimator (the
/// firmware has the complementary filter), cubic moves, forced-rotor and dropout disturbances
/// (they override the controller or the bus inside the simulator's loop). The controller is the
/// firmware's, not the scenario's.
std::vector<std::string> sil_unsupported(const ::sim::SimConfig& config);

struct SilTrial {
  std::vector<CycleRecord> records;   ///< t ≥ 0, one per control period
  ::sim::Metrics truth;               ///< on the true angle
  ::sim::Metrics estimate;            ///< on the firmware's estimate
  std::vector<std::string> problems;  ///< anything that went wrong (refused command, fault, ...)
  bool idle_after_disarm = false;     ///< both ESC outputs at idle after the final disarm
  std::size_t telemetry_frames = 0;   ///< decoded from the firmware's link output
  std::size_t rejected_frames = 0;
};

/// Flies `config` (firmware_matched() is applied) with the firmware running `model` (a problem
/// when the scenario's controller is not a TSK: the pure simulation would fly another).
SilTrial run_sil_trial(const ::sim::SimConfig& config, const TskModel& model);
/// The same with the firmware built for a controller profile (`bicopter firmware`): the law and
/// its settings are the profile's, whatever config.controller says.
SilTrial run_sil_trial(const ::sim::SimConfig& config, const FirmwareProfile& profile);

/// The pure simulation of the same scenario: firmware_matched(config), sim::TskController on
/// to_sim_model(model).
::sim::TrialResult run_pure_sim(const ::sim::SimConfig& config, const TskModel& model);

}  // namespace fw::sil

#endif  // FW_SIL_TRIAL_HPP
