// identify/bench_model.hpp — the simulator's bench driven by a log's pulses: the grey box.
//
// The model is the simulator's own control period (sim::BenchStepper: plant, rotors, ESC frame
// latches, IMU delay) and its complementary filter, with the sensor noise, bias walk and
// vibration switched off: fed the pulses the firmware wrote, it predicts the estimate and the
// gyro rate the firmware logged. Each ESC's transport delay, from the pulse write to its latch,
// is its frame phase: with frames at the control rate the latch comes that long after the write.
// The log begins in flight, not at rest: the model starts from the bar's and rotors' state at the
// first row (FlightStart), which the identification fits with the bench (the rotors' speeds at
// the first row decide most of the model's first seconds).
#ifndef IDENTIFY_BENCH_MODEL_HPP
#define IDENTIFY_BENCH_MODEL_HPP

#include <cstddef>
#include <vector>

#include "identify/flight_log.hpp"
#include "sim/config.hpp"

namespace identify {

/// The state at the log's first row: the flight's, not the bench's (no bench keys).
struct FlightStart {
  double theta_deg = 0.0;   ///< the bar's angle as the estimate sees it (accel offset included)
  double rate_deg_s = 0.0;  ///< the bar's rate
  /// Each rotor turns at this pulse's steady speed, and its ESC holds it until its first latch.
  double held_pulse_us[2] = {1000.0, 1000.0};
};

/// The start a log's own first row suggests: the logged estimate and gyro rate (less the
/// bench's gyro bias), the rotors at the first pulses' speeds.
FlightStart flight_start_of(const FlightLog& log, double gyro_bias_dps);

struct ModelBench {
  sim::SimConfig config;                     ///< plant, rotors, ESC, IMU, estimator, loop step
  double transport_delay_s[2] = {0.0, 0.0};  ///< per ESC, [0, 1/frame rate)
  FlightStart start;                         ///< the model's state at the log's first row
};

struct Prediction {
  std::vector<double> theta_deg;       ///< the estimate the firmware would have logged
  std::vector<double> rate_deg_s;      ///< the gyro rate it would have logged
  std::vector<double> true_theta_deg;  ///< the bar's angle itself
};

/// The bench as the grey box runs it: noise, bias walk and vibration off, fixed frame phase,
/// the log's control period. Throws std::invalid_argument if sim::validate() refuses it.
sim::SimConfig model_config(const ModelBench& bench, double period_s);

/// Samples [0, count) of the log simulated on `config` (model_config() of `bench`) with the
/// bench's ESC delays and start.
Prediction simulate(const sim::SimConfig& config, const ModelBench& bench, const FlightLog& log,
                    std::size_t count);

}  // namespace identify

#endif  // IDENTIFY_BENCH_MODEL_HPP
