// measured_flight.hpp — what the QEMU images fly: the sensor samples, the identification
// chirp and the state-feedback TSK's engine.
//
// The samples: the bar swinging ±25° at 0.5 Hz (kSamples samples at 50 Hz, one period), as the
// MPU6050 would report it, computed in float only (rotating by 2π/kSamples per sample). Small
// angles are enough for a realistic tilt vector (the core takes atan2).
#ifndef FW_QEMU_MEASURED_FLIGHT_HPP
#define FW_QEMU_MEASURED_FLIGHT_HPP

#include "control/pdc_law.hpp"
#include "control/units.hpp"
#include "core/ident_mode.hpp"
#include "core/models/pdc_tsk_model.hpp"
#include "drivers/imu_sample.hpp"

constexpr int kSamples = 256;
constexpr int kMoveCycles = 85;    // 1.7 s at 50 Hz: the move is restarted as it ends
constexpr int kCycles = 85 * 120;  // 10200 control cycles

inline void make_swing_samples(fw::ImuSample (&samples)[kSamples]) {
  float s = 0.0f, c = 1.0f;
  const float ds = 0.0245412285f, dc = 0.999698819f;
  for (fw::ImuSample& sample : samples) {
    const float th = control::deg_to_rad(25.0f) * s;
    const float rate = control::deg_to_rad(25.0f) * c * 3.14159265f;  // d/dt at 0.5 Hz
    sample.accel_m_s2[0] = th * control::kGravity_m_s2<float>;
    sample.accel_m_s2[2] = (1.0f - 0.5f * th * th) * control::kGravity_m_s2<float>;
    sample.gyro_rad_s[1] = -rate;  // default mounting: θ' = -g_y
    const float ns = s * dc + c * ds, nc = c * dc - s * ds;
    s = ns;
    c = nc;
  }
}

// The dearest excitation (the chirp: a floor and a sine a cycle), with bounds the measurement's
// swinging bar never reaches, so it runs on every measured cycle.
inline fw::IdentRequest measured_chirp() {
  fw::IdentRequest r;
  r.signal = fw::IdentSignal::Chirp;
  r.amplitude_pct = 5.0f;
  r.duration_s = fw::kIdentMaxDurationS;
  r.f0_hz = 0.1f;
  r.f1_hz = fw::kIdentMaxFrequencyHz;
  r.angle_band_deg = 90.0f;
  r.rate_limit_dps = 1000.0f;
  return r;
}

// The TSK of state-feedback laws' engine, built by the compiler as the profile's are.
constexpr control::PdcEngine<float> measured_pdc_engine() {
  control::PdcEngine<float> e{};
  control::build_pdc(fw::kPdcTskRules, e);
  return e;
}
inline constexpr control::PdcEngine<float> kPdcEngine = measured_pdc_engine();

#endif  // FW_QEMU_MEASURED_FLIGHT_HPP
