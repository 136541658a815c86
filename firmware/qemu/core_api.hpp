// core_api.hpp — the measured control core as two C-linkage calls.
//
// core_init() configures one ControlCycle with the default TSK model (static storage, no heap);
// core_step() is one control cycle: estimator + reference + TSK + pulse mapping, exactly the
// ControlCycle::run() the firmware calls every 20 ms. core_start_move() starts the paper's
// −10° → 10° move so the reference is a running trajectory, not a constant. core_ident_step()
// is core_step() with the identification manoeuvre's chirp added (core/ident_mode.hpp), as
// the flight computer adds it while `ident` runs. core_select() picks the law the cycle flies
// (fw::ControllerKind: 0 the TSK, 4 the two-input TSK, whose engine core_init() built too, 5 the
// adaptive TSK over the TSK's model). core_set_shaper() sets the reference shaper's bounds
// [°/s, °/s²] (0 acceleration: off, the default).
#ifndef FW_QEMU_CORE_API_HPP
#define FW_QEMU_CORE_API_HPP

#include "drivers/imu_sample.hpp"

extern "C" {
int core_init();
void core_start_move();
void core_step(const fw::ImuSample* sample, float* pulses_us);
void core_ident_step(const fw::ImuSample* sample, float* pulses_us);
void core_select(int kind);
void core_set_shaper(float max_rate_deg_s, float max_accel_deg_s2);
}

#endif  // FW_QEMU_CORE_API_HPP
