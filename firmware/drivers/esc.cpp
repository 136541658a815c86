#include "esc.hpp"

namespace fw {

bool Esc::begin(const EscLimits& limits) noexcept {
  ready_ = false;
  const bool sane = limits.min_us >= 500 && limits.min_us < limits.max_us &&
                    limits.max_us <= 2500 && limits.idle_us >= limits.min_us &&
                    limits.idle_us <= limits.max_us && limits.frame_hz >= 20 &&
                    limits.frame_hz <= 490 &&
                    // the pulse must fit in the frame with room for the low time
                    static_cast<std::uint32_t>(limits.max_us) * limits.frame_hz < 1000000u;
  if (!sane) return false;
  limits_ = limits;
  if (!channel_.configure(limits.frame_hz)) return false;
  ready_ = true;
  idle();
  return true;
}

std::uint16_t Esc::write_us(float pulse_us) noexcept {
  if (!ready_) return last_us_;
  float p = pulse_us;
  if (!(p == p)) p = static_cast<float>(limits_.idle_us);  // NaN
  const float lo = static_cast<float>(limits_.min_us), hi = static_cast<float>(limits_.max_us);
  p = p < lo ? lo : (p > hi ? hi : p);
  last_us_ = static_cast<std::uint16_t>(p + 0.5f);
  channel_.write_pulse_us(last_us_);
  return last_us_;
}

}  // namespace fw
