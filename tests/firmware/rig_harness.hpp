// rig_harness.hpp — the whole firmware on the host: FlightComputer over a simulated MPU6050
// register file, recording PWM channels, RAM storage and a manual clock. The "bar" is a pose
// the test sets; each cycle() writes it into the sensor, runs one control cycle and advances
// time by one period.
#ifndef FW_TESTS_RIG_HARNESS_HPP
#define FW_TESTS_RIG_HARNESS_HPP

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/default_model.hpp"
#include "core/flight_computer.hpp"
#include "link/command.hpp"
#include "link/telemetry.hpp"
#include "sim_hw/fakes.hpp"
#include "sim_hw/mpu6050_model.hpp"

namespace fw::test {

struct Rig {
  sim::Mpu6050Model mpu;
  sim::NoDelay delay;
  Mpu6050 imu{mpu, delay};
  sim::RecordingPwm pwm1, pwm2;
  Esc esc1{pwm1}, esc2{pwm2};
  sim::MemoryStorage storage;
  sim::BufferSink sink;
  sim::ManualClock clock;
  FlightComputer fc{Ports{imu, esc1, esc2, storage, sink, clock}};
  FlightConfig config{};
  double theta_deg = 0.0, rate_dps = 0.0;
  bool update_sensor = true;
  std::uint32_t ticks = 0;
  std::size_t decoded_bytes = 0;
  FrameDecoder decoder;
  std::vector<Telemetry> telemetry;
  std::vector<Ack> acks;
  std::vector<RuleDegrees> degrees;
  std::vector<ParamValue> params;

  explicit Rig(bool start = true) {
    clock.set_us(1000000);
    if (start) begin_ok();
  }
  void begin_ok() { began = fc.begin(config, kDefaultProfile, kDefaultEngines); }
  bool began = false;

  void write_pose() {
    const double th = theta_deg * 3.14159265358979 / 180.0;
    // ±1 LSB-ish alternation on z: a live sensor's noise, so the stuck detector stays quiet.
    const double dither = (ticks % 2 == 0) ? 0.0 : 0.0005;
    // Default mounting (drivers/imu_sample.hpp): a_x = g sin θ, a_z = g cos θ, g_y = -θ'.
    const double gyro[3] = {0.0, -rate_dps, 0.0};
    const double accel[3] = {std::sin(th), 0.0, std::cos(th) + dither};
    mpu.set_motion(gyro, accel);
  }

  /// One control cycle at the current pose, then one period of time.
  void cycle() {
    if (update_sensor) write_pose();
    ++ticks;
    fc.run_cycle();
    clock.advance_us(config.period_us);
    drain();
  }
  void cycles(int n) {
    for (int i = 0; i < n; ++i) cycle();
  }

  void send(const char* body) {
    char line[kMaxLine + 8];
    const std::size_t n = frame_command(body, line, sizeof line);
    for (std::size_t i = 0; i < n; ++i) fc.on_byte(static_cast<std::uint8_t>(line[i]));
    drain();
  }
  void send_raw(const char* text) {
    for (const char* p = text; *p != '\0'; ++p) fc.on_byte(static_cast<std::uint8_t>(*p));
    drain();
  }

  void drain() {
    std::vector<std::uint8_t>& b = sink.bytes();
    for (; decoded_bytes < b.size(); ++decoded_bytes) {
      decoder.feed(b[decoded_bytes]);
      Frame f;
      while (decoder.take(f)) {
        Telemetry t;
        Ack a;
        if (decode_telemetry(f, t)) telemetry.push_back(t);
        if (decode_ack(f, a)) acks.push_back(a);
        RuleDegrees r;
        ParamValue p;
        if (decode_rule_degrees(f, r)) degrees.push_back(r);
        if (decode_param(f, p)) params.push_back(p);
      }
    }
  }

  Result last_ack_result() const {
    return acks.empty() ? Result::WrongState : static_cast<Result>(acks.back().result);
  }

  bool motors_idle() const { return pwm1.pulse_us() == 1000 && pwm2.pulse_us() == 1000; }

  /// Arms at level after a few cycles for the estimator; asserts nothing (tests do).
  Result arm_level() {
    theta_deg = 0.0;
    cycles(3);
    send("arm");
    return last_ack_result();
  }

  /// Arms and flies 5 cycles; true if it is then armed with the motors running.
  bool fly_level() {
    if (arm_level() != Result::Ok) return false;
    cycles(5);
    return fc.state() == State::Armed && !motors_idle();
  }
};

}  // namespace fw::test

#endif  // FW_TESTS_RIG_HARNESS_HPP
