#include "esc_calibration.hpp"

#include <cstring>

namespace fw {

bool EscCalibration::start(const char* token, std::uint32_t now_ms) noexcept {
  if (token == nullptr || std::strcmp(token, kEscCalibrationToken) != 0) return false;
  if (!esc_[0]->ready() || !esc_[1]->ready()) return false;
  phase_ = Phase::High;
  phase_start_ms_ = now_ms;
  write_both(esc_[0]->limits().max_us);
  return true;
}

EscCalibration::Phase EscCalibration::tick(std::uint32_t now_ms) noexcept {
  const std::uint32_t in_phase = now_ms - phase_start_ms_;
  if (phase_ == Phase::High) {
    if (in_phase >= high_ms_) {
      phase_ = Phase::Low;
      phase_start_ms_ = now_ms;
      write_both(esc_[0]->limits().min_us);
    } else {
      write_both(esc_[0]->limits().max_us);
    }
  } else if (phase_ == Phase::Low) {
    write_both(esc_[0]->limits().min_us);
    if (in_phase >= low_ms_) {
      phase_ = Phase::Done;
      esc_[0]->idle();
      esc_[1]->idle();
    }
  }
  return phase_;
}

void EscCalibration::abort() noexcept {
  if (phase_ == Phase::High || phase_ == Phase::Low) phase_ = Phase::Idle;
  esc_[0]->idle();
  esc_[1]->idle();
}

void EscCalibration::write_both(std::uint16_t us) noexcept {
  esc_[0]->write_us(static_cast<float>(us));
  esc_[1]->write_us(static_cast<float>(us));
}

}  // namespace fw
