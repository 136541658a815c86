#include "sim/disturbance.hpp"

#include <cmath>

namespace sim {

namespace {
// Small tolerance so events on the control grid (t = k·Ts) switch on the intended sample.
constexpr double kEps = 1e-9;

bool inside(double t, double start, double duration) noexcept {
  return t + kEps >= start && t + kEps < start + duration;
}
}  // namespace

bool forced_duties(const DisturbanceSpec& d, double t, double duty[2]) noexcept {
  for (const ForcedRotors& f : d.forced_rotors) {
    if (t + kEps < f.start_s) continue;
    const double n = std::floor((t + kEps - f.start_s) / f.period_s);
    if (f.count > 0 && n >= f.count) continue;
    if (!inside(t, f.start_s + n * f.period_s, f.duration_s)) continue;
    const bool swapped = f.swap_each_time && std::fmod(n, 2.0) == 1.0;
    duty[0] = swapped ? f.rotor2_duty_pct : f.rotor1_duty_pct;
    duty[1] = swapped ? f.rotor1_duty_pct : f.rotor2_duty_pct;
    return true;
  }
  return false;
}

double disturbance_torque_n_m(const DisturbanceSpec& d, double t) noexcept {
  double torque = 0.0;
  for (const TorqueImpulse& i : d.torque_impulses) {
    if (inside(t, i.start_s, i.duration_s)) torque += i.torque_n_m;
  }
  return torque;
}

const PayloadStep* active_payload(const DisturbanceSpec& d, double t) noexcept {
  const PayloadStep* active = nullptr;
  for (const PayloadStep& p : d.payload_steps) {
    if (t + kEps >= p.start_s && (active == nullptr || p.start_s >= active->start_s)) active = &p;
  }
  return active;
}

const SensorDropout* active_dropout(const DisturbanceSpec& d, double t) noexcept {
  for (const SensorDropout& s : d.sensor_dropouts) {
    if (inside(t, s.start_s, s.duration_s)) return &s;
  }
  return nullptr;
}

void validate(const DisturbanceSpec& d, Issues& issues, const std::string& prefix) {
  for (std::size_t i = 0; i < d.forced_rotors.size(); ++i) {
    const ForcedRotors& f = d.forced_rotors[i];
    const std::string k = prefix + ".forced_rotors." + std::to_string(i) + ".";
    check_range(issues, k + "start_s", f.start_s, 0.0, 1e5, "s");
    check_range(issues, k + "period_s", f.period_s, 0.02, 1e5, "s");
    check_range(issues, k + "duration_s", f.duration_s, 0.0, f.period_s, "s");
    check_range(issues, k + "count", f.count, 0, 1e6, "");
    check_range(issues, k + "rotor1_duty_pct", f.rotor1_duty_pct, 0.0, 100.0, "%");
    check_range(issues, k + "rotor2_duty_pct", f.rotor2_duty_pct, 0.0, 100.0, "%");
  }
  for (std::size_t i = 0; i < d.torque_impulses.size(); ++i) {
    const TorqueImpulse& t = d.torque_impulses[i];
    const std::string k = prefix + ".torque_impulse." + std::to_string(i) + ".";
    check_range(issues, k + "start_s", t.start_s, 0.0, 1e5, "s");
    check_range(issues, k + "duration_s", t.duration_s, 0.0, 1e5, "s");
    check_range(issues, k + "torque_n_m", t.torque_n_m, -5.0, 5.0, "N·m");
  }
  for (std::size_t i = 0; i < d.payload_steps.size(); ++i) {
    const PayloadStep& p = d.payload_steps[i];
    const std::string k = prefix + ".payload_step." + std::to_string(i) + ".";
    check_range(issues, k + "start_s", p.start_s, 0.0, 1e5, "s");
    check_range(issues, k + "mass_kg", p.mass_kg, 0.0, 1.0, "kg");
    check_range(issues, k + "position_m", p.position_m, -1.0, 1.0, "m");
  }
  for (std::size_t i = 0; i < d.sensor_dropouts.size(); ++i) {
    const SensorDropout& s = d.sensor_dropouts[i];
    const std::string k = prefix + ".sensor_dropout." + std::to_string(i) + ".";
    check_range(issues, k + "start_s", s.start_s, 0.0, 1e5, "s");
    check_range(issues, k + "duration_s", s.duration_s, 0.0, 1e5, "s");
  }
}

}  // namespace sim
