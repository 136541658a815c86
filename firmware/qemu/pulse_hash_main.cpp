// pulse_hash_main.cpp — a fingerprint of every law's pulses on the emulated Cortex-M4F.
//
// Flies each law of the control cycle over the measurement's 10,200 cycles (the bar swinging
// ±25°, the −10 → 10° move restarted every 1.7 s; measured_flight.hpp), with the default
// profile's engines, the state-feedback TSK's design (core/models/pdc_tsk_model.hpp; the
// state-feedback law flies that observer with the middle rule's gains) and every parameter at
// its default, and prints a 64-bit FNV-1a hash of the bits of both pulses and both duties of
// every cycle, one line per law. A change meant to keep the pulses bit for bit (a new layout of
// the cycle's memory, say) must print the same lines built from the tree before it and after.
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "core/control_cycle.hpp"
#include "core/default_model.hpp"
#include "core/ident_mode.hpp"
#include "core/models/pdc_tsk_model.hpp"
#include "core/params.hpp"
#include "measured_flight.hpp"

extern "C" void initialise_monitor_handles();

namespace {

constexpr float kTs = 0.02f;
fw::ImuSample g_samples[kSamples];
fw::ControlCycle g_cycle;
fw::IdentMode g_ident;

struct Fnv1a {
  std::uint64_t h = 14695981039346656037ull;
  void add(float x) {
    std::uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    for (int i = 0; i < 4; ++i) {
      h ^= (b >> (8 * i)) & 0xFFu;
      h *= 1099511628211ull;
    }
  }
};

std::uint64_t fly(fw::ControllerKind kind, bool chirp) {
  g_cycle.select(kind);
  g_cycle.reset_law();
  g_cycle.reset_estimator();
  Fnv1a hash;
  for (int k = 0; k < kCycles; ++k) {
    if (k % kMoveCycles == 0)
      g_cycle.start_move(control::deg_to_rad(-10.0f), control::deg_to_rad(10.0f), 1.7f);
    fw::CycleOutput out = g_cycle.run(g_samples[k % kSamples], kTs);
    if (chirp) {
      if (!g_ident.running()) g_ident.start(measured_chirp(), 0.0f, kTs);
      const float e =
          g_ident.step(control::rad_to_deg(out.theta_rad), control::rad_to_deg(out.rate_rad_s));
      fw::add_excitation(e, control::PulseMap<float>{}, out.command, out.pulse_us);
    }
    for (int j = 0; j < 2; ++j) {
      hash.add(out.pulse_us[j]);
      hash.add(out.command.duty_pct[j]);
    }
  }
  return hash.h;
}

void print(const char* law, std::uint64_t h) {
  std::printf("pulse_hash %-14s %08lx%08lx\n", law, static_cast<unsigned long>(h >> 32),
              static_cast<unsigned long>(h & 0xFFFFFFFFu));
}

}  // namespace

int main() {
  initialise_monitor_handles();
  make_swing_samples(g_samples);
  const fw::ProfileEngines& e = fw::kDefaultEngines;
  g_cycle.configure(e.tsk, fw::tsk_settings<float>(*fw::kDefaultProfile.tsk));
  g_cycle.configure_tsk2(e.tsk2, {});
  g_cycle.set_pdc(fw::kPdcTskObserver, kPdcEngine);
  control::StateFeedbackParams<float> sf = fw::kPdcTskObserver;
  for (int g = 0; g < 4; ++g) sf.gains.k[g] = fw::kPdcTskRules.gain[1][g];
  g_cycle.set_state_feedback(sf);
  if (g_cycle.set_mamdani(fw::mamdani_params(fw::Params{})) != tsk::Status::Ok) {
    std::printf("error: the Mamdani rule base did not build\n");
    return 1;
  }
  using K = fw::ControllerKind;
  print("tsk", fly(K::Tsk, false));
  print("tsk+chirp", fly(K::Tsk, true));
  print("pid", fly(K::Pid, false));
  print("state_feedback", fly(K::StateFeedback, false));
  print("mamdani", fly(K::Mamdani, false));
  print("adaptive_tsk", fly(K::AdaptiveTsk, false));
  print("tsk2", fly(K::Tsk2, false));
  print("pdc_tsk", fly(K::PdcTsk, false));
  g_cycle.set_reference_shaper(control::deg_to_rad(47.1f), control::deg_to_rad(1.0f));
  print("pdc_tsk+shaper", fly(K::PdcTsk, false));
  return 0;
}
