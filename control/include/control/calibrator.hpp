// control/calibrator.hpp — gyro-bias and level calibration, collected one loop cycle at a time.
//
// Calibrations run inside the 50 Hz loop instead of blocking it, so telemetry keeps flowing and
// the outputs stay at idle. Gyro bias: the mean rate over `samples` cycles, refused if the bar
// moved (spread above a limit). Level: the mean accelerometer tilt, which becomes the zero.
#ifndef CONTROL_CALIBRATOR_HPP
#define CONTROL_CALIBRATOR_HPP

#include <cstdint>

namespace control {

template <typename T>
class Calibrator {
 public:
  enum class Kind : std::uint8_t { None, Gyro, Level };
  enum class Outcome : std::uint8_t { Running, Done, Moved };

  void start(Kind kind, std::uint32_t samples) noexcept {
    kind_ = kind;
    target_ = samples == 0 ? 1 : samples;
    count_ = 0;
    for (int i = 0; i < 3; ++i) {
      sum_[i] = T(0);
      lo_[i] = T(1e30);
      hi_[i] = T(-1e30);
    }
  }
  void cancel() noexcept { kind_ = Kind::None; }
  Kind kind() const noexcept { return kind_; }
  bool active() const noexcept { return kind_ != Kind::None; }

  /// Adds one sample (three gyro rates, or the tilt in v[0]); spread_limit bounds max - min.
  Outcome add(const T (&v)[3], T spread_limit) noexcept {
    for (int i = 0; i < 3; ++i) {
      sum_[i] += v[i];
      lo_[i] = v[i] < lo_[i] ? v[i] : lo_[i];
      hi_[i] = v[i] > hi_[i] ? v[i] : hi_[i];
      if (hi_[i] - lo_[i] > spread_limit) {
        kind_ = Kind::None;
        return Outcome::Moved;
      }
    }
    if (++count_ < target_) return Outcome::Running;
    kind_ = Kind::None;
    return Outcome::Done;
  }

  T mean(int i) const noexcept { return sum_[i] / static_cast<T>(count_); }

 private:
  Kind kind_ = Kind::None;
  std::uint32_t target_ = 1, count_ = 0;
  T sum_[3] = {}, lo_[3] = {}, hi_[3] = {};
};

}  // namespace control

#endif  // CONTROL_CALIBRATOR_HPP
