#include "keys_command.hpp"

#include <cstdio>
#include <string>

#include "sim/config_fields.hpp"
#include "sim/scenario.hpp"

namespace {

int keys_command() {
  sim::SimConfig c;
  for (const sim::Field& f : sim::config_fields(c)) {
    std::printf("%-44s %-28s default %s\n", f.key.c_str(), f.kind.c_str(), f.get().dump().c_str());
  }
  std::printf("%-44s %s\n", "[[trajectory.move]]", "start_s, target_deg, duration_s, shape");
  std::printf(
      "%-44s %s\n", "[[disturbance.forced_rotors]]",
      "start_s, period_s, duration_s, count, rotor1_duty_pct, rotor2_duty_pct, swap_each_time");
  std::printf("%-44s %s\n", "[[disturbance.torque_impulse]]", "start_s, duration_s, torque_n_m");
  std::printf("%-44s %s\n", "[[disturbance.payload_step]]", "start_s, mass_kg, position_m");
  std::printf("%-44s %s\n", "[[disturbance.sensor_dropout]]", "start_s, duration_s, mode");
  std::string tables;
  for (const std::string& t : sim::bench_tables())
    tables += (tables.empty() ? "[" : ", [") + t + "]";
  std::printf("\nBench keys (%s) can also come from a bench file (--bench, docs/benches.md).\n",
              tables.c_str());
  std::printf("Ranges, units and meanings: docs/simulator.md\n");
  return 0;
}

}  // namespace

Command register_keys(CLI::App& parent) {
  return {parent.add_subcommand("keys", "List every scenario key with its type and default."),
          keys_command};
}
