// Host stand-in for Arduino-ESP32's TwoWire (signature check only).
#ifndef FW_TESTS_ESP32_SHIM_WIRE_H
#define FW_TESTS_ESP32_SHIM_WIRE_H

#include <cstddef>
#include <cstdint>

class TwoWire {
 public:
  bool begin(int, int, std::uint32_t) { return true; }
  void setTimeOut(std::uint16_t) {}
  void beginTransmission(std::uint8_t) {}
  std::size_t write(std::uint8_t) { return 1; }
  std::uint8_t endTransmission(bool = true) { return 2; }  // NAK: no sensor on the host
  std::uint8_t requestFrom(std::uint8_t, std::uint8_t) { return 0; }
  int read() { return -1; }
};
inline TwoWire Wire;

#endif  // FW_TESTS_ESP32_SHIM_WIRE_H
