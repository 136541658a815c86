// bicopter-sil — the rig firmware flying the simulated bench, behind a pseudo-terminal.
//
//   bicopter-sil [--speed X] [--duration S] [--scenario FILE] [--seed N] [--corrupt N]
//
// Prints "pty /dev/pts/N" on stdout, then runs the firmware (fw::FlightComputer with its
// MPU6050 driver and ESC outputs, as on the ESP32) against the simulator's plant, rotors and
// ESCs (fw::sil::Bench) at X times real time (default 1; 0 = as fast as the host goes),
// speaking the real link protocol on the pseudo-terminal: `bicopter rig --port /dev/pts/N`
// is the ground station. The bar starts hanging level with the rotors stopped, calibrated as an
// operator would before the session (`cal gyro`, `cal level`, stored) so the first `arm` finds
// the sensor corrected; the scenario (default: the simulator's defaults) gives the plant, rotors
// and sensor model, not the flight.
#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include "bicopter/diagnostic.hpp"
#include "core/default_model.hpp"
#include "sil/bench.hpp"
#include "sil/pty_link.hpp"
#include "sil/trial.hpp"
#include "sim/scenario.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "bicopter-sil: the rig firmware against the simulator, on a pseudo-terminal "
      "for `bicopter rig`."};
  double speed = 1.0, duration_s = 0.0;
  std::string scenario;
  std::uint64_t seed = 1;
  std::uint32_t corrupt = 0;
  app.add_option("--speed", speed, "simulated seconds per real second (0 = unpaced)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--duration", duration_s, "stop after this many simulated seconds (0 = never)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--scenario", scenario, "plant, rotors and sensor model from this scenario");
  app.add_option("--seed", seed, "sensor noise and ESC phase seed (default 1)");
  app.add_option("--corrupt", corrupt, "flip one bit in every Nth frame sent (0 = never)");
  CLI11_PARSE(app, argc, argv);

  sim::SimConfig config;
  try {
    config = scenario.empty() ? sim::load_scenario_text("name = \"sil\"\n", "sil").config
                              : sim::load_scenario(scenario).config;
  } catch (const bicopter::InputError& e) {
    for (const bicopter::Diagnostic& d : e.diagnostics())
      std::fprintf(stderr, "%s\n", d.format().c_str());
    return 2;
  }
  config.seed = seed;
  config = fw::sil::firmware_matched(config);

  fw::sil::PtyLink link;
  std::string error;
  if (!link.open(error)) {
    std::fprintf(stderr, "bicopter-sil: %s\n", error.c_str());
    return 1;
  }
  link.corrupt_every(corrupt);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::printf("pty %s\n", link.slave_path().c_str());
  std::fflush(stdout);

  fw::sil::WorldStart start;
  start.imu_seed = sim::trial_draws(config).imu_seed;
  fw::sil::Bench bench(config, start, link);
  if (!bench.begin(fw::kDefaultProfile)) {
    std::fprintf(stderr, "bicopter-sil: firmware begin() reported a failed part\n");
  }
  bench.cycle();  // the IMU is read and judged, then the calibrations
  if (bench.calibrate() != fw::Result::Ok) {
    std::fprintf(stderr, "bicopter-sil: the calibration before the session was refused\n");
  }
  const double ts = config.loop.control_period_s;
  const auto t0 = std::chrono::steady_clock::now();
  long k = 0;
  std::uint8_t buf[256];
  while (g_stop == 0 && (duration_s <= 0.0 || static_cast<double>(k) * ts < duration_s)) {
    if (speed > 0.0) {
      std::this_thread::sleep_until(
          t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                   std::chrono::duration<double>(static_cast<double>(k) * ts / speed)));
    }
    for (std::size_t n = 0; (n = link.read(buf, sizeof buf)) > 0;) bench.feed(buf, n);
    bench.cycle();
    ++k;
  }
  std::fprintf(stderr,
               "bicopter-sil: %ld cycles (%.2f s simulated), frames written %llu, dropped %llu, "
               "corrupted %llu\n",
               k, static_cast<double>(k) * ts,
               static_cast<unsigned long long>(link.frames_written()),
               static_cast<unsigned long long>(link.frames_dropped()),
               static_cast<unsigned long long>(link.frames_corrupted()));
  return 0;
}
