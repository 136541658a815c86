#include "bench.hpp"

#include "link/command.hpp"
#include "sim/units.hpp"

namespace fw::sil {

Bench::Bench(const ::sim::SimConfig& config, const WorldStart& start, ByteSink& link,
             const FlightConfig& firmware)
    : world_(config, start),
      imu_(world_.mpu(), delay_),
      esc1_(world_.pwm(0)),
      esc2_(world_.pwm(1)),
      firmware_(firmware),
      fc_(Ports{imu_, esc1_, esc2_, storage_, link, world_.clock()}) {
  world_.set_mounting(firmware.mounting);
}

bool Bench::cycle() {
  world_.sample_sensor();
  last_.t_s = world_.time_s();
  last_.theta_deg = ::sim::rad_to_deg(world_.state().theta_rad);
  last_.rate_deg_s = ::sim::rad_to_deg(world_.state().rate_rad_s);
  for (int i = 0; i < 2; ++i) last_.speed_rad_s[i] = world_.state().speed_rad_s[i];
  const bool ran = fc_.poll();
  last_.telemetry = fc_.last_telemetry();
  world_.advance_period();
  return ran;
}

bool Bench::send(const char* body) noexcept {
  char line[kMaxLine + 8];
  const std::size_t n = frame_command(body, line, sizeof line);
  feed(reinterpret_cast<const std::uint8_t*>(line), n);
  return n > 0;
}

void Bench::feed(const std::uint8_t* data, std::size_t size) noexcept {
  for (std::size_t i = 0; i < size; ++i) fc_.on_byte(data[i]);
}

}  // namespace fw::sil
