// Host stand-in for Arduino-ESP32's Preferences (NVS) (signature check only).
#ifndef FW_TESTS_ESP32_SHIM_PREFERENCES_H
#define FW_TESTS_ESP32_SHIM_PREFERENCES_H

#include <cstddef>

class Preferences {
 public:
  bool begin(const char*, bool) { return true; }
  void end() {}
  std::size_t getBytesLength(const char*) { return 0; }
  std::size_t getBytes(const char*, void*, std::size_t) { return 0; }
  std::size_t putBytes(const char*, const void*, std::size_t n) { return n; }
};

#endif  // FW_TESTS_ESP32_SHIM_PREFERENCES_H
