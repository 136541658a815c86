#include "infer/unknowns.hpp"

#include <algorithm>
#include <stdexcept>

namespace infer {

namespace {

Unknown make(std::string name, std::string unit, double lower, double upper, double start,
             std::string source, std::vector<std::string> keys,
             std::function<void(sim::SimConfig&, double)> apply,
             std::function<double(const sim::SimConfig&)> value) {
  Unknown u;
  u.prior = {std::move(name),  lower, upper, true, std::clamp(start, lower, upper),
             std::move(source)};
  u.unit = std::move(unit);
  u.keys = std::move(keys);
  u.apply = std::move(apply);
  u.value = std::move(value);
  return u;
}

}  // namespace

std::vector<Unknown> unknowns(const sim::SimConfig& s) {
  std::vector<Unknown> u;
  u.push_back(make(
      "plant.inertia_kg_m2", "kg·m²", 0.005, 0.04, s.plant.inertia_kg_m2,
      "two motor ends of 60–120 g at 0.20–0.30 m (2·m·L² = 0.005–0.022) plus a 0.1–0.2 kg bar "
      "of 0.4–0.6 m (m·l²/12 = 0.001–0.006) and ESCs: 0.005–0.04 (plant.md §3: mass budget "
      "0.0154, Quanser Aero 0.0219 [M])",
      {"plant.inertia_kg_m2"}, [](sim::SimConfig& c, double v) { c.plant.inertia_kg_m2 = v; },
      [](const sim::SimConfig& c) { return c.plant.inertia_kg_m2; }));
  u.push_back(make(
      "plant.bearing_damping_n_m_s_per_rad", "N·m·s/rad", 0.002, 0.1,
      s.plant.bearing_damping_n_m_s_per_rad,
      "identified benches 0.0056–0.0090 and a pre-production Quanser unit 0.0226 (plant.md §3 "
      "[M]); above that up to 0.1 for plain bushings and power leads across the pivot [A]",
      {"plant.bearing_damping_n_m_s_per_rad"},
      [](sim::SimConfig& c, double v) { c.plant.bearing_damping_n_m_s_per_rad = v; },
      [](const sim::SimConfig& c) { return c.plant.bearing_damping_n_m_s_per_rad; }));
  u.push_back(make(
      "plant.aero_damping_scale", "×", 0.4, 3.0, s.plant.aero_damping_scale,
      "propeller heave damping from blade-element theory (plant.md §2.2): 0.5–3 N per rotor "
      "gives ×0.74–×1.82 of the 10×4.7's 0.0117 N·m·s/rad, arms of 0.20–0.30 m ×0.64–×1.44; "
      "×0.4–×3 (the simulator's limit)",
      {"plant.aero_damping_scale"},
      [](sim::SimConfig& c, double v) { c.plant.aero_damping_scale = v; },
      [](const sim::SimConfig& c) { return c.plant.aero_damping_scale; }));
  u.push_back(make(
      "plant.restoring_n_m_per_rad", "N·m/rad", 0.004, 0.3, s.plant.restoring_n_m_per_rad,
      "pendulum stiffness M·g·d of a 0.3–0.6 kg moving mass whose centre sits 1.5 mm–5 cm below "
      "the pivot (plant.md §3: 0.02–0.08 for d = 0.5–2 cm; Quanser 0.0375–0.09, propeller "
      "pendulum 0.106 [M])",
      {"plant.restoring_n_m_per_rad"},
      [](sim::SimConfig& c, double v) { c.plant.restoring_n_m_per_rad = v; },
      [](const sim::SimConfig& c) { return c.plant.restoring_n_m_per_rad; }));
  // Both rotors, each keeping its spin-down/spin-up ratio (1.5 on the reference bench).
  const double ratio[2] = {s.rotor[0].tau_down_s / s.rotor[0].tau_up_s,
                           s.rotor[1].tau_down_s / s.rotor[1].tau_up_s};
  u.push_back(make(
      "rotor.tau_up_s", "s", 0.02, 0.2, 0.5 * (s.rotor[0].tau_up_s + s.rotor[1].tau_up_s),
      "spin-up lag of hobby motor/ESC/propeller sets: thrust-stand and identified values "
      "0.05–0.17 s, small-quadrotor models 12.5 ms (plant.md §4.5); both rotors, spin-down "
      "keeping the start bench's ratio",
      {"rotor1.tau_up_s", "rotor1.tau_down_s", "rotor2.tau_up_s", "rotor2.tau_down_s"},
      [ratio](sim::SimConfig& c, double v) {
        for (int i = 0; i < 2; ++i) {
          c.rotor[i].tau_up_s = v;
          c.rotor[i].tau_down_s = ratio[i] * v;
        }
      },
      [](const sim::SimConfig& c) { return 0.5 * (c.rotor[0].tau_up_s + c.rotor[1].tau_up_s); }));
  u.push_back(make(
      "rotor2.thrust_ratio", "×", 0.85, 1.15, s.rotor[1].max_thrust_n / s.rotor[0].max_thrust_n,
      "rotor 2's thrust curve (k_t and T_max) against rotor 1's: the Monte Carlo's ±10 % "
      "between two motors of one type (plant.md §4.6, §10 [A]) widened to ±15 %",
      {"rotor2.thrust_coeff_n_s2", "rotor2.max_thrust_n"},
      [](sim::SimConfig& c, double v) {
        c.rotor[1].thrust_coeff_n_s2 = v * c.rotor[0].thrust_coeff_n_s2;
        c.rotor[1].max_thrust_n = v * c.rotor[0].max_thrust_n;
      },
      [](const sim::SimConfig& c) { return c.rotor[1].max_thrust_n / c.rotor[0].max_thrust_n; }));
  u.push_back(make(
      "command_mapping.authority_us", "µs", 15.0, 150.0, s.mapping.authority_us,
      "the pulse swing of 0 %/100 % duty: DIY benches clamp their corrections within "
      "20–120 µs of a 1075–1300 µs base (plant.md §4.6 [M]); from below the ±20° track's "
      "feed-forward (20 µs) to a fifth of the ESC window",
      {"command_mapping.authority_us"},
      [](sim::SimConfig& c, double v) { c.mapping.authority_us = v; },
      [](const sim::SimConfig& c) { return c.mapping.authority_us; }));
  u.push_back(make(
      "imu.vibration_g_rms", "g", 0.005, 0.3, s.imu.vibration_g_rms,
      "accelerometer vibration at the base rotor speed: no bench measurement exists (plant.md "
      "§5.3 [A]); from well-balanced propellers (0.005 g) to an unbalanced propeller on a "
      "flexible bar (0.3 g, ≈17° of raw accelerometer-angle noise)",
      {"imu.vibration_g_rms"}, [](sim::SimConfig& c, double v) { c.imu.vibration_g_rms = v; },
      [](const sim::SimConfig& c) { return c.imu.vibration_g_rms; }));
  return u;
}

void apply(const std::vector<Unknown>& unknowns, const std::vector<double>& x, sim::SimConfig& c) {
  for (std::size_t i = 0; i < unknowns.size() && i < x.size(); ++i) unknowns[i].apply(c, x[i]);
}

const Unknown& find(const std::vector<Unknown>& unknowns, const std::string& name) {
  for (const Unknown& u : unknowns)
    if (u.prior.name == name) return u;
  std::string known;
  for (const Unknown& u : unknowns) known += (known.empty() ? "" : ", ") + u.prior.name;
  throw std::invalid_argument("no unknown named '" + name + "' (the unknowns: " + known + ")");
}

}  // namespace infer
