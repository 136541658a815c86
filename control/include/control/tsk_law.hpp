// control/tsk_law.hpp — the TSK controller in the loop, over an engine built elsewhere.
//
// Premises on the error e = r − θ̂ [deg] only; rule i's consequent for rotor j is first order,
//   u_j = offset + a_e·e + a_d·ė + a_i·∫e        [duty-%]
// (the paper's design has a_d = a_i = 0). The engine carries the consequents in one of two
// layouts, chosen by its type:
//   tsk::Engine (3 inputs e, ė, ∫e; 2 outputs): the full linear consequent per rule;
//   tsk::PartitionEngine (1 input e; 6 outputs): per rotor offset + a_e·e, then the weighted
//     a_d and the weighted a_i, which multiply ė and ∫e here — since ė and ∫e are the same in
//     every rule, Σμ(a_d ė)/Σμ = ė·(Σμ a_d/Σμ), so the one-input fast path is exact.
// Outputs are clamped to [0, 100] %; while one saturates, or while |e| ≥ the integral band, ∫e
// is frozen (anti-windup). A non-finite e leaves the signals alone and yields the engine's
// fallback; a non-finite output (huge ė or ∫e products) falls back and says so. The loop runs
// in T; the engine may run in another scalar (tsk::q16_16 on targets without an FPU): e goes in
// and the outputs come out through one conversion each. Building the engine from a model is the
// caller's job (engine()); the law only evaluates it, so it can also show its firing degrees.
// A reference feedforward w·φ (control/reference_feedforward.hpp) adds a differential duty from
// the reference's r, ṙ, r̈ before the clamp (so the anti-windup sees it); w = 0, the default,
// leaves the output bit for bit as without it.
#ifndef CONTROL_TSK_LAW_HPP
#define CONTROL_TSK_LAW_HPP

#include <cstddef>

#include "control/error_signals.hpp"
#include "control/reference_feedforward.hpp"
#include "control/rotor_command.hpp"
#include "control/units.hpp"
#include "tsk.hpp"

namespace control {

/// The signal settings of a TSK model (the rules live in the engine).
template <typename T>
struct TskSettings {
  T rate_filter_s = T(0);
  T integral_limit_deg_s = T(20);
  T integral_band_deg = T(1e9);  ///< ∫e accumulates only while |e| < band
  T fallback_pct[kRotors] = {T(50), T(50)};
  /// The reference feedforward's weights (%/deg, %/(deg/s), %/(deg/s²)); 0 = off.
  T feedforward[3] = {T(0), T(0), T(0)};
};

/// Full consequents: an engine of inputs (e, ė, ∫e) gives each rotor's duty (tsk::Engine, and
/// the two-input TSK's tsk::GridEngine).
template <typename S, typename T, typename E>
tsk::Status evaluate_full(const E& engine, const ErrorSignals<T>& s, T e,
                          T (&u)[kRotors]) noexcept {
  static_assert(E::max_inputs >= 3 && E::max_outputs >= kRotors,
                "the engine needs inputs e, ė, ∫e and two outputs");
  const S inputs[3] = {static_cast<S>(e), static_cast<S>(s.rate), static_cast<S>(s.integral)};
  S out[E::max_outputs] = {};
  const tsk::Status status = engine.evaluate(inputs, out);
  for (int j = 0; j < kRotors; ++j) u[j] = static_cast<T>(out[j]);
  return status;
}

template <typename T, typename S, std::size_t I, std::size_t O, std::size_t N, std::size_t R>
tsk::Status evaluate_consequents(const tsk::Engine<S, I, O, N, R>& engine, const ErrorSignals<T>& s,
                                 T e, T (&u)[kRotors]) noexcept {
  return evaluate_full<S>(engine, s, e, u);
}

/// Split consequents: the one-input engine gives offset + a_e·e, the weighted a_d and a_i.
template <typename T, typename S, std::size_t N, std::size_t O>
tsk::Status evaluate_consequents(const tsk::PartitionEngine<S, N, O>& engine,
                                 const ErrorSignals<T>& s, T e, T (&u)[kRotors]) noexcept {
  static_assert(O == 3 * kRotors, "outputs: offset + a_e·e, a_d and a_i for each rotor");
  S out[O] = {};
  const tsk::Status status = engine.evaluate(static_cast<S>(e), out);
  for (int j = 0; j < kRotors; ++j) {
    u[j] = static_cast<T>(out[j]) + static_cast<T>(out[kRotors + j]) * s.rate +
           static_cast<T>(out[2 * kRotors + j]) * s.integral;
  }
  return status;
}

template <typename T, typename Engine>
class TskLaw {
 public:
  using engine_type = Engine;

  void configure(const TskSettings<T>& s) noexcept {
    settings_ = s;
    reset();
  }
  /// The engine, for whoever builds it from a model (and for its firing degrees).
  Engine& engine() noexcept { return engine_; }
  const Engine& engine() const noexcept { return engine_; }
  const TskSettings<T>& settings() const noexcept { return settings_; }
  /// New feedforward weights; the signals carry on.
  void set_feedforward(const T (&w)[3]) noexcept {
    for (int k = 0; k < 3; ++k) settings_.feedforward[k] = w[k];
  }
  bool valid() const noexcept { return engine_.valid(); }

  void reset() noexcept {
    signals_.reset();
    reference_.reset();
    saturated_ = false;
  }
  const ErrorSignals<T>& signals() const noexcept { return signals_; }
  /// φ = (r, ṙ, r̈) of the last update (the adaptive TSK's regressor too).
  const ReferenceRegressor<T>& reference() const noexcept { return reference_; }

  LawOutput<T> update(T reference_rad, T measurement_rad, T dt_s) noexcept {
    const T e = rad_to_deg(reference_rad - measurement_rad);
    reference_.update(rad_to_deg(reference_rad), dt_s);
    LawOutput<T> c;
    if (!finite(e)) {  // keep the signals clean; the engine reports the fallback
      const tsk::Status s = evaluate_consequents(engine_, signals_, e, c.duty_pct);
      for (int j = 0; j < kRotors; ++j) c.raw_duty_pct[j] = c.duty_pct[j];
      c.status = static_cast<std::uint8_t>(s);
      c.fallback = true;
      return c;
    }
    const bool integrate =
        !saturated_ && e < settings_.integral_band_deg && e > -settings_.integral_band_deg;
    signals_.update(e, dt_s, settings_.rate_filter_s, settings_.integral_limit_deg_s, integrate);
    T u[kRotors];
    const tsk::Status s = evaluate_consequents(engine_, signals_, signals_.error, u);
    const T ff = feedforward(settings_.feedforward, reference_.regressor());
    u[0] += ff;
    u[1] -= ff;
    c.status = static_cast<std::uint8_t>(s);
    saturated_ = false;
    for (int j = 0; j < kRotors; ++j) {
      c.raw_duty_pct[j] = u[j];
      if (u[j] < T(0) || u[j] > T(100)) saturated_ = true;
      c.duty_pct[j] = clamp(u[j], T(0), T(100));
      if (!finite(c.duty_pct[j])) {  // ė or ∫e products overflowed: fall back, and say so
        c.duty_pct[j] = settings_.fallback_pct[j];
        c.status = static_cast<std::uint8_t>(tsk::Status::NonFiniteOutput);
      }
    }
    c.saturated = saturated_;
    c.fallback = c.status != static_cast<std::uint8_t>(tsk::Status::Ok);
    return c;
  }

 private:
  Engine engine_{};
  TskSettings<T> settings_{};
  ErrorSignals<T> signals_{};
  ReferenceRegressor<T> reference_{};
  bool saturated_ = false;
};

}  // namespace control

#endif  // CONTROL_TSK_LAW_HPP
