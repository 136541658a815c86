// A host stand-in for the few Arduino calls the example sketches use: Serial output goes to a
// string the test reads back, time comes from the host clock.
#ifndef TSK_TESTS_ARDUINO_SHIM_H
#define TSK_TESTS_ARDUINO_SHIM_H

#include <chrono>
#include <string>

class HostSerial {
 public:
  void begin(unsigned long) {}
  template <typename T>
  void print(const T& v) {
    out += to_text(v);
  }
  template <typename T>
  void println(const T& v) {
    print(v);
    out += '\n';
  }
  std::string out;

 private:
  static std::string to_text(const char* s) { return s; }
  static std::string to_text(char c) { return std::string(1, c); }
  static std::string to_text(float v) { return std::to_string(v); }
  static std::string to_text(unsigned long v) { return std::to_string(v); }
  static std::string to_text(long v) { return std::to_string(v); }
};

inline HostSerial Serial;

inline unsigned long micros() {
  using namespace std::chrono;
  return static_cast<unsigned long>(
      duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count());
}
inline void delay(unsigned long) {}

#endif  // TSK_TESTS_ARDUINO_SHIM_H
