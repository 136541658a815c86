// core/tsk_law.hpp — the TSK controller in the loop.
//
// e = r − θ̂ in degrees; the engine gives each rotor's weighted offset + a_e·e and the weighted
// a_d, a_i, which multiply ė and ∫e (see tsk_model.hpp). Outputs are clamped to the command
// window [0, 100] %; while one saturates, ∫e is frozen (anti-windup). Same arithmetic as the
// simulator's TskController, in float; the engine runs in the model's scalar S (float, or
// tsk::q16_16 on targets without an FPU: e goes in and the engine's outputs come out through
// one conversion each, the rest of the loop stays float).
#ifndef FW_CORE_TSK_LAW_HPP
#define FW_CORE_TSK_LAW_HPP

#include "error_signals.hpp"
#include "rotor_command.hpp"
#include "tsk_model.hpp"
#include "units.hpp"

namespace fw {

template <typename S>
class BasicTskLaw {
 public:
  using Model = BasicTskModel<S>;

  /// Builds the engine from `model`; anything but Ok leaves the law unusable (fallback outputs).
  tsk::Status configure(const Model& model) noexcept {
    integral_band_deg_ = static_cast<float>(model.integral_band_deg);
    rate_filter_s_ = static_cast<float>(model.rate_filter_s);
    integral_limit_deg_s_ = static_cast<float>(model.integral_limit_deg_s);
    for (std::size_t j = 0; j < kTskRotors; ++j) {
      fallback_pct_[j] = static_cast<float>(model.fallback_pct[j]);
    }
    reset();
    return build_engine(model, engine_);
  }
  bool valid() const noexcept { return engine_.valid(); }
  void reset() noexcept {
    signals_.reset();
    saturated_ = false;
  }
  const ErrorSignals& signals() const noexcept { return signals_; }
  const BasicTskEngine<S>& engine() const noexcept { return engine_; }

  RotorCommand update(float ref_rad, float theta_rad, float dt_s) noexcept {
    const float e = rad_to_deg(ref_rad - theta_rad);
    RotorCommand c;
    S out[kTskOutputs];
    if (!finite(e)) {  // keep the signals clean; the engine reports the fallback
      const tsk::Status s = engine_.evaluate(static_cast<S>(e), out);
      c.u1_pct = static_cast<float>(out[0]);
      c.u2_pct = static_cast<float>(out[1]);
      c.status = static_cast<std::uint8_t>(s);
      return c;
    }
    const bool integrate = !saturated_ && e < integral_band_deg_ && e > -integral_band_deg_;
    signals_.update(e, dt_s, rate_filter_s_, integral_limit_deg_s_, integrate);
    const tsk::Status s = engine_.evaluate(static_cast<S>(e), out);
    float u[kTskRotors];
    saturated_ = false;
    for (std::size_t j = 0; j < kTskRotors; ++j) {
      u[j] = static_cast<float>(out[j]) + static_cast<float>(out[kTskRotors + j]) * signals_.rate +
             static_cast<float>(out[2 * kTskRotors + j]) * signals_.integral;
      if (u[j] < 0.0f || u[j] > 100.0f) saturated_ = true;
      u[j] = clampf(u[j], 0.0f, 100.0f);
    }
    c.status = static_cast<std::uint8_t>(s);
    for (std::size_t j = 0; j < kTskRotors; ++j) {
      if (!finite(u[j])) {  // ė or ∫e products overflowed: fall back, and say so
        u[j] = fallback_pct_[j];
        c.status = static_cast<std::uint8_t>(tsk::Status::NonFiniteOutput);
      }
    }
    c.u1_pct = u[0];
    c.u2_pct = u[1];
    return c;
  }

 private:
  BasicTskEngine<S> engine_{};
  float integral_band_deg_ = 0.0f;
  float rate_filter_s_ = 0.0f;
  float integral_limit_deg_s_ = 0.0f;
  float fallback_pct_[kTskRotors] = {};
  ErrorSignals signals_{};
  bool saturated_ = false;
};

using TskLaw = BasicTskLaw<float>;

}  // namespace fw

#endif  // FW_CORE_TSK_LAW_HPP
