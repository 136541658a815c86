// esp32_ports.hpp — the platform layer: Arduino-ESP32 behind the firmware's small interfaces.
//
// Deliberately thin: every decision (scaling, limits, failsafes) is in the portable code that
// the host tests exercise; this file only moves bytes and pulses. Written against the
// Arduino-ESP32 core 2.x and 3.x APIs (LEDC changed between them); not compiled in CI.
#ifndef FW_ESP32_PORTS_HPP
#define FW_ESP32_PORTS_HPP

#include <Arduino.h>
#include <Preferences.h>
#include <Wire.h>

#include <cstddef>
#include <cstdint>

#include "core/ports.hpp"
#include "drivers/i2c_bus.hpp"
#include "drivers/pwm_channel.hpp"
#include "drivers/storage.hpp"

namespace rig {

class WireBus final : public fw::I2cBus {
 public:
  explicit WireBus(TwoWire& wire) noexcept : wire_(wire) {}
  bool write_register(std::uint8_t address, std::uint8_t reg,
                      std::uint8_t value) noexcept override {
    wire_.beginTransmission(address);
    wire_.write(reg);
    wire_.write(value);
    return wire_.endTransmission() == 0;
  }
  bool read_registers(std::uint8_t address, std::uint8_t reg, std::uint8_t* data,
                      std::size_t size) noexcept override {
    wire_.beginTransmission(address);
    wire_.write(reg);
    if (wire_.endTransmission(false) != 0) return false;  // repeated start
    const auto n = static_cast<std::uint8_t>(size);
    if (wire_.requestFrom(address, n) != n) return false;
    for (std::size_t i = 0; i < size; ++i) data[i] = static_cast<std::uint8_t>(wire_.read());
    return true;
  }

 private:
  TwoWire& wire_;
};

/// One LEDC output at the ESC frame rate; the pulse is a duty of the frame period.
class LedcPwm final : public fw::PwmChannel {
 public:
  LedcPwm(std::uint8_t pin, std::uint8_t channel, std::uint8_t bits) noexcept
      : pin_(pin), channel_(channel), bits_(bits) {}
  bool configure(std::uint32_t frame_hz) noexcept override {
    period_us_ = 1000000u / frame_hz;
#if defined(ESP_ARDUINO_VERSION_MAJOR) && ESP_ARDUINO_VERSION_MAJOR >= 3
    return ledcAttachChannel(pin_, frame_hz, bits_, static_cast<std::int8_t>(channel_));
#else
    if (ledcSetup(channel_, frame_hz, bits_) == 0) return false;
    ledcAttachPin(pin_, channel_);
    return true;
#endif
  }
  void write_pulse_us(std::uint16_t pulse_us) noexcept override {
    const std::uint32_t full = (1u << bits_) - 1u;
    const std::uint32_t duty = static_cast<std::uint32_t>(pulse_us) * full / period_us_;
#if defined(ESP_ARDUINO_VERSION_MAJOR) && ESP_ARDUINO_VERSION_MAJOR >= 3
    ledcWrite(pin_, duty);
#else
    ledcWrite(channel_, duty);
#endif
  }

 private:
  std::uint8_t pin_, channel_, bits_;
  std::uint32_t period_us_ = 20000;
};

/// The calibration record in NVS (survives reflashing unless the flash is erased).
class NvsStorage final : public fw::Storage {
 public:
  bool load(std::uint8_t* data, std::size_t size) noexcept override {
    if (!prefs_.begin(kNamespace, true)) return false;
    const bool ok =
        prefs_.getBytesLength(kKey) == size && prefs_.getBytes(kKey, data, size) == size;
    prefs_.end();
    return ok;
  }
  bool save(const std::uint8_t* data, std::size_t size) noexcept override {
    if (!prefs_.begin(kNamespace, false)) return false;
    const bool ok = prefs_.putBytes(kKey, data, size) == size;
    prefs_.end();
    return ok;
  }

 private:
  static constexpr const char* kNamespace = "bicopter";
  static constexpr const char* kKey = "cal";
  Preferences prefs_;
};

class ArduinoClock final : public fw::Clock {
 public:
  std::uint32_t micros() noexcept override { return static_cast<std::uint32_t>(::micros()); }
};

class ArduinoDelay final : public fw::Delay {
 public:
  void delay_ms(std::uint32_t ms) noexcept override { ::delay(ms); }
};

/// Telemetry and acks to the USB serial port; drops a frame rather than block the loop.
class SerialSink final : public fw::ByteSink {
 public:
  explicit SerialSink(HardwareSerial& serial) noexcept : serial_(serial) {}
  void write(const std::uint8_t* data, std::size_t size) noexcept override {
    if (static_cast<std::size_t>(serial_.availableForWrite()) < size) {
      ++dropped_;
      return;
    }
    serial_.write(data, size);
  }
  std::uint32_t dropped() const noexcept { return dropped_; }

 private:
  HardwareSerial& serial_;
  std::uint32_t dropped_ = 0;
};

}  // namespace rig

#endif  // FW_ESP32_PORTS_HPP
