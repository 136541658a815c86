// identify/identify.hpp — fits the bench model to a flight log and validates it on held-out data.
//
// The log is split in time: the first part estimates, the last part (validation_fraction of it)
// is held out. The residuals are the logged estimate and gyro rate less the grey box's
// (identify/bench_model.hpp) over the estimation part after a burn-in. The log begins in
// flight: the first fit keeps the model's start at the log's first row and begins its residuals
// after a longer burn-in, by which a wrong start has died out; the refits fit the start (the
// bar's angle and rate, the rotors' speeds) with the bench. The first fit divides each channel
// by its spread; the refits divide it by its residuals' RMS at the previous optimum, an
// estimate of its noise level (the logged gyro rate is far less noisy than the estimate, whose
// accelerometer carries the rotors' vibration).
// The free unknowns (identify/unknowns.hpp) are fitted by fit::least_squares; the fitted bench then
// simulates the whole log, and the held-out part gives the fit percentages and the residuals'
// whiteness.
#ifndef IDENTIFY_IDENTIFY_HPP
#define IDENTIFY_IDENTIFY_HPP

#include <cstddef>
#include <string>
#include <vector>

#include "fit/least_squares.hpp"
#include "identify/bench_model.hpp"
#include "identify/flight_log.hpp"
#include "identify/unknowns.hpp"
#include "identify/validation.hpp"

namespace identify {

struct Options {
  double validation_fraction = 0.3;  ///< the log's last part, held out
  double burn_in_s = 2.0;            ///< residuals start here (the estimator's time constant ×2)
  /// The first fit's residuals start here instead: it keeps the flight's start (the log's first
  /// row), whose error lasts about 7 s on the most lightly damped rigs of the round trip.
  double first_burn_in_s = 8.0;
  double min_estimation_s = 10.0;  ///< estimation data needed after the burn-in
  /// Local refits after the first fit, each weighting a channel by the RMS of its residuals at
  /// the previous optimum (its noise level) instead of its spread.
  int reweight_passes = 4;
  std::vector<std::string> free;  ///< unknowns to fit that are fixed by default
  std::vector<std::string> fix;   ///< unknowns to keep at the start bench's value
  fit::Stages stages = default_stages();
  static fit::Stages default_stages();
};

/// Samples a log needs (at its period) for these options.
std::size_t minimum_samples(const Options& options, double period_s);

struct ChannelCheck {
  double fit_percent = 0.0;
  Whiteness whiteness;
};

struct Identification {
  std::vector<Unknown> unknowns;  ///< all of them, free and fixed
  std::vector<std::size_t> free;  ///< indices of the fitted ones
  fit::LeastSquares fit;          ///< over the free unknowns
  ModelBench start, fitted;
  std::size_t burn_in = 0, split = 0;  ///< residuals over [burn_in, split); held out [split, n)
  std::size_t first_burn_in = 0;       ///< the first fit's residuals start here
  Prediction prediction;               ///< the whole log on the fitted bench
  ChannelCheck theta, rate;            ///< on the held-out part
  ChannelCheck theta_estimation;       ///< the estimate's fit over the estimation part
  double channel_scale[2] = {0, 0};    ///< the final weights' scales: estimate [°], rate [°/s]
  double trim_pulse_us = 0.0;          ///< the mean pulse over the log
  double viscous_damping = 0.0;        ///< bearing + heave at the trim [N·m·s/rad]
  double thrust_mismatch = 0.0;        ///< rotor 2 / rotor 1 − 1 at the trim pulse
};

/// Throws fit::FitError for an unknown name in free/fix, a log shorter than minimum_samples()
/// or one that does not move. The observer sees every evaluation; in the first fit, x holds
/// the free unknowns other than the start's.
Identification identify(const ModelBench& start, const FlightLog& log, const Options& options,
                        const fit::Observer& observer = {});

}  // namespace identify

#endif  // IDENTIFY_IDENTIFY_HPP
