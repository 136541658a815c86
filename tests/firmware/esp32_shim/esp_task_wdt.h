// Host stand-in for ESP-IDF 4.4's task watchdog API (Arduino-ESP32 2.x): the signatures
// firmware/esp32 calls, so a changed call fails to compile here; nothing is watched.
#ifndef FW_TESTS_ESP32_SHIM_ESP_TASK_WDT_H
#define FW_TESTS_ESP32_SHIM_ESP_TASK_WDT_H

#include <cstdint>

using esp_err_t = int;
constexpr esp_err_t ESP_OK = 0;
using TaskHandle_t = void*;

inline esp_err_t esp_task_wdt_init(std::uint32_t /*timeout_s*/, bool /*panic*/) { return ESP_OK; }
inline esp_err_t esp_task_wdt_add(TaskHandle_t) { return ESP_OK; }
inline esp_err_t esp_task_wdt_reset() { return ESP_OK; }

#endif  // FW_TESTS_ESP32_SHIM_ESP_TASK_WDT_H
