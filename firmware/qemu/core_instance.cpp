// core_instance.cpp — the control core's only state, in static storage (see core_api.hpp).
#include "core/control_cycle.hpp"
#include "core/default_model.hpp"
#include "core/ident_mode.hpp"
#include "core/models/pdc_tsk_model.hpp"
#include "core_api.hpp"
#include "measured_flight.hpp"

namespace {
fw::ControlCycle g_cycle;
fw::IdentMode g_ident;
constexpr float kTs = 0.02f;
}  // namespace

// As the firmware's begin() with the default profile: the engines the compiler built.
extern "C" int core_init() {
  const fw::ProfileEngines& e = fw::kDefaultEngines;
  g_cycle.configure(e.tsk, fw::tsk_settings<float>(*fw::kDefaultProfile.tsk));
  g_cycle.configure_tsk2(e.tsk2, {});
  g_cycle.set_pdc(fw::kPdcTskObserver, kPdcEngine);
  const bool ok = e.tsk_status == tsk::Status::Ok && e.tsk2_status == tsk::Status::Ok;
  return ok && g_cycle.pdc_law().valid() ? 0 : 1;
}

// The adaptive law starts with its default settings, the firmware's `ad_` defaults (tested).
extern "C" void core_select(int kind) {
  g_cycle.select(static_cast<fw::ControllerKind>(kind));
  g_cycle.reset_law();
}

extern "C" void core_set_shaper(float max_rate_deg_s, float max_accel_deg_s2) {
  g_cycle.set_reference_shaper(control::deg_to_rad(max_rate_deg_s),
                               control::deg_to_rad(max_accel_deg_s2));
  g_cycle.reset_law();
}

extern "C" void core_start_move() {
  g_cycle.start_move(control::deg_to_rad(-10.0f), control::deg_to_rad(10.0f), 1.7f);
}

extern "C" void core_ident_step(const fw::ImuSample* sample, float* pulses_us) {
  fw::CycleOutput out = g_cycle.run(*sample, kTs);
  if (!g_ident.running()) g_ident.start(measured_chirp(), 0.0f, kTs);
  const float e =
      g_ident.step(control::rad_to_deg(out.theta_rad), control::rad_to_deg(out.rate_rad_s));
  fw::add_excitation(e, control::PulseMap<float>{}, out.command, out.pulse_us);
  pulses_us[0] = out.pulse_us[0];
  pulses_us[1] = out.pulse_us[1];
}

extern "C" void core_step(const fw::ImuSample* sample, float* pulses_us) {
  const fw::CycleOutput out = g_cycle.run(*sample, kTs);
  pulses_us[0] = out.pulse_us[0];
  pulses_us[1] = out.pulse_us[1];
}
