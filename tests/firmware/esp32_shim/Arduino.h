// Host stand-in for the Arduino-ESP32 (2.x) declarations firmware/esp32 uses: enough to
// compile the platform layer on the host (a signature check, not an emulation).
#ifndef FW_TESTS_ESP32_SHIM_ARDUINO_H
#define FW_TESTS_ESP32_SHIM_ARDUINO_H

#include <cstddef>
#include <cstdint>

constexpr std::uint8_t LOW = 0, HIGH = 1, OUTPUT = 3;
inline void pinMode(std::uint8_t, std::uint8_t) {}
inline void digitalWrite(std::uint8_t, std::uint8_t) {}
inline unsigned long micros() { return 0; }
inline void delay(std::uint32_t) {}
inline std::uint32_t ledcSetup(std::uint8_t, std::uint32_t freq, std::uint8_t) { return freq; }
inline void ledcAttachPin(std::uint8_t, std::uint8_t) {}
inline void ledcWrite(std::uint8_t, std::uint32_t) {}

class HardwareSerial {
 public:
  void begin(unsigned long) {}
  std::size_t setTxBufferSize(std::size_t n) { return n; }
  int available() { return 0; }
  int read() { return -1; }
  int availableForWrite() { return 128; }
  std::size_t write(const std::uint8_t*, std::size_t n) { return n; }
};
inline HardwareSerial Serial;

#endif  // FW_TESTS_ESP32_SHIM_ARDUINO_H
