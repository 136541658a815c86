// main.cpp — the rig firmware: Arduino setup()/loop() around fw::FlightComputer.
//
// setup() brings the ESCs up at idle first (1000 µs, motors stopped), then the MPU6050, then
// the link. loop() feeds received command bytes to the flight computer and lets it run a
// control cycle whenever one is due (every 20 ms), feeding the task watchdog after each one.
// Nothing here decides anything about flight.
#include <Arduino.h>
#include <Wire.h>
#include <esp_task_wdt.h>

#include "config.hpp"
#include "core/default_model.hpp"
#include "core/flight_computer.hpp"
#include "esp32_ports.hpp"

namespace {

rig::WireBus g_bus(Wire);
rig::ArduinoDelay g_delay;
fw::Mpu6050 g_imu(g_bus, g_delay);
rig::LedcPwm g_pwm1(rig::kPinEsc1, rig::kLedcChannelEsc1, rig::kLedcBits);
rig::LedcPwm g_pwm2(rig::kPinEsc2, rig::kLedcChannelEsc2, rig::kLedcBits);
fw::Esc g_esc1(g_pwm1);
fw::Esc g_esc2(g_pwm2);
rig::NvsStorage g_storage;
rig::SerialSink g_link(Serial);
rig::ArduinoClock g_clock;
fw::FlightComputer g_fc(fw::Ports{g_imu, g_esc1, g_esc2, g_storage, g_link, g_clock});

}  // namespace

void setup() {
  pinMode(rig::kPinLed, OUTPUT);
  digitalWrite(rig::kPinLed, LOW);
  Serial.setTxBufferSize(rig::kSerialTxBuffer);
  Serial.begin(rig::kBaud);
  Wire.begin(rig::kPinSda, rig::kPinScl, rig::kI2cHz);
  Wire.setTimeOut(rig::kI2cTimeoutMs);
  // Starts the ESCs at idle before touching the IMU; a failed part leaves the loop running
  // disarmed so telemetry reports what is wrong.
  g_fc.begin(rig::flight_config(), fw::kDefaultProfile, fw::kDefaultEngines);
  // Watch the loop task from here on: panic = true resets the chip when it stalls.
  esp_task_wdt_init(rig::kWatchdogTimeoutS, true);
  esp_task_wdt_add(nullptr);
}

void loop() {
  while (Serial.available() > 0) g_fc.on_byte(static_cast<std::uint8_t>(Serial.read()));
  if (g_fc.poll()) {
    esp_task_wdt_reset();  // only a cycle that ran feeds it, not a loop that spins without one
    digitalWrite(rig::kPinLed, g_fc.state() == fw::State::Armed ? HIGH : LOW);
  }
}
