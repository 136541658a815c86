// core/tsk_law.hpp — the TSK controller in the loop.
//
// e = r − θ̂ in degrees; the engine gives each rotor's weighted offset + a_e·e and the weighted
// a_d, a_i, which multiply ė and ∫e (see tsk_model.hpp). Outputs are clamped to the command
// window [0, 100] %; while one saturates, ∫e is frozen (anti-windup). Same arithmetic as the
// simulator's TskController, in float.
#ifndef FW_CORE_TSK_LAW_HPP
#define FW_CORE_TSK_LAW_HPP

#include "error_signals.hpp"
#include "rotor_command.hpp"
#include "tsk_model.hpp"
#include "units.hpp"

namespace fw {

class TskLaw {
 public:
  /// Builds the engine from `model`; anything but Ok leaves the law unusable (fallback outputs).
  tsk::Status configure(const TskModel& model) noexcept {
    model_ = model;
    reset();
    return build_engine(model, engine_);
  }
  bool valid() const noexcept { return engine_.valid(); }
  void reset() noexcept {
    signals_.reset();
    saturated_ = false;
  }
  const ErrorSignals& signals() const noexcept { return signals_; }

  RotorCommand update(float ref_rad, float theta_rad, float dt_s) noexcept {
    const float e = rad_to_deg(ref_rad - theta_rad);
    RotorCommand c;
    float out[kTskOutputs];
    if (!finite(e)) {  // keep the signals clean; the engine reports the fallback
      const tsk::Status s = engine_.evaluate(e, out);
      c.u1_pct = out[0];
      c.u2_pct = out[1];
      c.status = static_cast<std::uint8_t>(s);
      return c;
    }
    const bool integrate =
        !saturated_ && e < model_.integral_band_deg && e > -model_.integral_band_deg;
    signals_.update(e, dt_s, model_.rate_filter_s, model_.integral_limit_deg_s, integrate);
    const tsk::Status s = engine_.evaluate(e, out);
    float u[kTskRotors];
    saturated_ = false;
    for (std::size_t j = 0; j < kTskRotors; ++j) {
      u[j] = out[j] + out[kTskRotors + j] * signals_.rate +
             out[2 * kTskRotors + j] * signals_.integral;
      if (u[j] < 0.0f || u[j] > 100.0f) saturated_ = true;
      u[j] = clampf(u[j], 0.0f, 100.0f);
    }
    c.status = static_cast<std::uint8_t>(s);
    for (std::size_t j = 0; j < kTskRotors; ++j) {
      if (!finite(u[j])) {  // ė or ∫e products overflowed: fall back, and say so
        u[j] = model_.fallback_pct[j];
        c.status = static_cast<std::uint8_t>(tsk::Status::NonFiniteOutput);
      }
    }
    c.u1_pct = u[0];
    c.u2_pct = u[1];
    return c;
  }

 private:
  TskEngine engine_{};
  TskModel model_{};
  ErrorSignals signals_{};
  bool saturated_ = false;
};

}  // namespace fw

#endif  // FW_CORE_TSK_LAW_HPP
