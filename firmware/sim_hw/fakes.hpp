// sim_hw/fakes.hpp — host stand-ins for the other ports: a recording PWM channel (the seam where
// a simulated ESC plugs in), RAM storage, a settable clock and delay, and a byte sink.
#ifndef FW_SIM_HW_FAKES_HPP
#define FW_SIM_HW_FAKES_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/ports.hpp"
#include "drivers/i2c_bus.hpp"
#include "drivers/pwm_channel.hpp"
#include "drivers/storage.hpp"

namespace fw::sim {

class RecordingPwm final : public PwmChannel {
 public:
  bool configure(std::uint32_t frame_hz) noexcept override {
    frame_hz_ = frame_hz;
    return accept_;
  }
  void write_pulse_us(std::uint16_t pulse_us) noexcept override {
    pulse_us_ = pulse_us;
    history_.push_back(pulse_us);
  }
  std::uint16_t pulse_us() const { return pulse_us_; }
  std::uint32_t frame_hz() const { return frame_hz_; }
  const std::vector<std::uint16_t>& history() const { return history_; }
  void refuse_configure() { accept_ = false; }

 private:
  std::uint16_t pulse_us_ = 0;
  std::uint32_t frame_hz_ = 0;
  std::vector<std::uint16_t> history_;
  bool accept_ = true;
};

class MemoryStorage final : public Storage {
 public:
  bool load(std::uint8_t* data, std::size_t size) noexcept override {
    if (bytes_.size() != size) return false;
    for (std::size_t i = 0; i < size; ++i) data[i] = bytes_[i];
    return true;
  }
  bool save(const std::uint8_t* data, std::size_t size) noexcept override {
    if (fail_) return false;
    bytes_.assign(data, data + size);
    ++saves_;
    return true;
  }
  std::vector<std::uint8_t>& bytes() { return bytes_; }
  void fail_saves(bool on) { fail_ = on; }
  int saves() const { return saves_; }

 private:
  std::vector<std::uint8_t> bytes_;
  bool fail_ = false;
  int saves_ = 0;
};

/// Time only moves when told; each micros() call can also add a fixed cost (to model the
/// cycle's execution time, e.g. to provoke an overrun).
class ManualClock final : public Clock {
 public:
  std::uint32_t micros() noexcept override {
    const std::uint32_t t = now_us_;
    now_us_ += per_call_us_;
    return t;
  }
  void advance_us(std::uint32_t us) { now_us_ += us; }
  void set_us(std::uint32_t us) { now_us_ = us; }
  void set_cost_per_call_us(std::uint32_t us) { per_call_us_ = us; }
  std::uint32_t now_us() const { return now_us_; }

 private:
  std::uint32_t now_us_ = 0, per_call_us_ = 0;
};

class NoDelay final : public Delay {
 public:
  void delay_ms(std::uint32_t ms) noexcept override { total_ms_ += ms; }
  std::uint32_t total_ms() const { return total_ms_; }

 private:
  std::uint32_t total_ms_ = 0;
};

class BufferSink final : public ByteSink {
 public:
  void write(const std::uint8_t* data, std::size_t size) noexcept override {
    bytes_.insert(bytes_.end(), data, data + size);
  }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

}  // namespace fw::sim

#endif  // FW_SIM_HW_FAKES_HPP
