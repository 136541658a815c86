// core_instance.cpp — the control core's only state, in static storage (see core_api.hpp).
#include "core/control_cycle.hpp"
#include "core/default_model.hpp"
#include "core_api.hpp"

namespace {
fw::ControlCycle g_cycle;
constexpr float kTs = 0.02f;
}  // namespace

extern "C" int core_init() {
  return g_cycle.configure(fw::kDefaultModel) == tsk::Status::Ok ? 0 : 1;
}

extern "C" void core_start_move() {
  g_cycle.start_move(control::deg_to_rad(-10.0f), control::deg_to_rad(10.0f), 1.7f);
}

extern "C" void core_step(const fw::ImuSample* sample, float* pulses_us) {
  const fw::CycleOutput out = g_cycle.run(*sample, kTs);
  pulses_us[0] = out.pulse_us[0];
  pulses_us[1] = out.pulse_us[1];
}
