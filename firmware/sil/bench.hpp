// sil/bench.hpp — the whole firmware (FlightComputer, MPU6050 driver, ESC outputs) wired to
// the simulated bench: what runs on the ESP32, compiled for the host, flying the simulator.
//
// cycle() is one control period: the sensor registers get this instant's reading, the
// firmware's own scheduler (poll()) runs its cycle, then the plant integrates one period under
// the pulses the firmware wrote. Command lines go in through the firmware's byte input, framed
// with the link's CRC-8 exactly as `bicopter rig` frames them; telemetry and acknowledgements
// come out of the firmware's ByteSink, which the caller provides (a buffer, a pseudo-terminal).
// The bench is also the firmware's watchdog checker: stall() keeps the loop from running (a
// hung loop or a bus read that blocks) while the plant goes on, and when the firmware's
// watchdog expires the bench resets the processor as the ESP32's task watchdog does: a new
// FlightComputer on the same hardware and storage, begun again. reset() is a brown-out.
#ifndef FW_SIL_BENCH_HPP
#define FW_SIL_BENCH_HPP

#include <cstddef>
#include <cstdint>
#include <optional>

#include "core/flight_computer.hpp"
#include "core/ports.hpp"
#include "core/profile.hpp"
#include "core/tsk_model.hpp"
#include "sil/world.hpp"

namespace fw::sil {

/// What one cycle looked like: the truth at the sampling instant and what the firmware did.
struct CycleRecord {
  double t_s = 0.0;
  double theta_deg = 0.0;  ///< true angle
  double rate_deg_s = 0.0;
  double speed_rad_s[2] = {0.0, 0.0};
  Telemetry telemetry{};  ///< the firmware's frame of this cycle (before fixed-point encoding)
};

class Bench {
 public:
  Bench(const ::sim::SimConfig& config, const WorldStart& start, ByteSink& link,
        const FlightConfig& firmware = {});

  /// The firmware's begin() with `model` and the default two-input TSK and parameters; false if
  /// a part failed (the loop still runs, disarmed).
  bool begin(const TskModel& model) noexcept;
  /// The firmware's begin() with a whole controller profile (core/profile.hpp).
  bool begin(const FirmwareProfile& profile) noexcept;
  /// One control period; false if the firmware's scheduler did not run a cycle (a bug).
  bool cycle();
  /// Frames `body` as a command line (BODY*HH\n) and feeds it byte by byte; false if the body
  /// cannot be framed (empty or too long).
  bool send(const char* body) noexcept;
  /// What an operator does before flying, motors off and the bar at rest: `cal gyro`, then
  /// `cal level` (the bar hangs level), each run to its end, one cycle per sample, and repeated
  /// if the bar moved, as sim::calibrate() does; both are stored. Call after at least one cycle
  /// (the IMU must have been judged healthy). Returns the first result that is not Ok, else Ok.
  Result calibrate();
  /// Raw bytes into the firmware's command input (a line, noise, corruption).
  void feed(const std::uint8_t* data, std::size_t size) noexcept;
  /// The next `cycles` periods the firmware's loop is stuck: no cycle runs, the plant goes on.
  void stall(int cycles) noexcept { stalled_ = cycles; }
  /// A processor reset (brown-out, watchdog): the firmware starts again from begin().
  void reset() noexcept;
  /// Resets so far done by the watchdog.
  int watchdog_resets() const noexcept { return watchdog_resets_; }
  Mpu6050& imu() noexcept { return imu_; }

  World& world() noexcept { return world_; }
  FlightComputer& firmware() noexcept { return *fc_; }
  const CycleRecord& last() const noexcept { return last_; }
  bool motors_idle() const noexcept { return esc1_.at_idle() && esc2_.at_idle(); }

 private:
  World world_;
  fw::sim::NoDelay delay_;
  fw::sim::MemoryStorage storage_;
  Mpu6050 imu_;
  Esc esc1_, esc2_;
  FlightConfig firmware_;
  ByteSink& link_;
  std::optional<FlightComputer> fc_;
  std::optional<FirmwareProfile> profile_;
  ProfileEngines engines_{};  // the profile's, built at run time; the firmware reads them here
  CycleRecord last_{};
  int stalled_ = 0;
  int watchdog_resets_ = 0;
};

}  // namespace fw::sil

#endif  // FW_SIL_BENCH_HPP
