#include "imu_monitor.hpp"

#include "control/units.hpp"

namespace fw {

void ImuMonitor::configure(std::uint32_t stuck_cycles, float accel_min_g,
                           float accel_max_g) noexcept {
  const std::uint32_t stuck = stuck_cycles < 2 ? 2 : stuck_cycles;
  const float lo = accel_min_g * control::kGravity_m_s2<float>,
              hi = accel_max_g * control::kGravity_m_s2<float>;
  // Re-applying the same settings (any `set` command does) must not restart the stuck count.
  if (stuck == stuck_cycles_ && lo * lo == min_sq_ && hi * hi == max_sq_) return;
  stuck_cycles_ = stuck;
  min_sq_ = lo * lo;
  max_sq_ = hi * hi;
  reset();
}

ImuHealth ImuMonitor::check(bool read_ok, const ImuSample& s) noexcept {
  if (!read_ok) {
    have_last_ = false;
    repeats_ = 0;
    return ImuHealth::ReadError;
  }
  bool same = have_last_;
  for (int i = 0; i < 7; ++i) {
    same = same && s.raw[i] == last_[i];
    last_[i] = s.raw[i];
  }
  have_last_ = true;
  repeats_ = same ? repeats_ + 1 : 0;

  float a_sq = 0.0f;
  for (int i = 0; i < 3; ++i) {
    if (!control::finite(s.accel_m_s2[i]) || !control::finite(s.gyro_rad_s[i]))
      return ImuHealth::NonFinite;
    a_sq += s.accel_m_s2[i] * s.accel_m_s2[i];
  }
  if (!(a_sq >= min_sq_ && a_sq <= max_sq_)) return ImuHealth::AccelOutOfBand;
  for (int i = 4; i < 7; ++i) {
    if (s.raw[i] == INT16_MAX || s.raw[i] == INT16_MIN) return ImuHealth::Saturated;
  }
  // repeats_ counts samples equal to their predecessor: N identical samples = N - 1 repeats.
  if (repeats_ + 1 >= stuck_cycles_) return ImuHealth::Stuck;
  return ImuHealth::Ok;
}

}  // namespace fw
