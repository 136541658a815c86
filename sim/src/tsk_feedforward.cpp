#include "sim/tsk_feedforward.hpp"

#include "sim/linear_design.hpp"
#include "sim/units.hpp"

namespace sim {

namespace {
// The inverse in any unit of the command: `per_n_m_deg` of it per N·m and degree.
void inverse(const DesignPlant& p, double per_n_m_deg, double (&w)[3]) noexcept {
  const double tau = p.model_rotor_lag ? p.rotor_lag_s : 0.0;
  const double k = p.restoring_n_m_per_rad, b = p.damping_n_m_s_per_rad, j = p.inertia_kg_m2;
  w[0] = per_n_m_deg * k;
  w[1] = per_n_m_deg * (b + tau * k);
  w[2] = per_n_m_deg * (j + tau * b);
}
}  // namespace

void inverse_feedforward_us(const DesignPlant& p, double (&w)[3]) noexcept {
  inverse(p, 1.0 / p.torque_gain_n_m_per_us * kPi / 180.0, w);
}

void inverse_feedforward(const DesignPlant& p, const CommandMapping& mapping,
                         double (&w)[3]) noexcept {
  inverse(p, mapping.pct_per_us() / p.torque_gain_n_m_per_us * kPi / 180.0, w);
}

void tsk_feedforward(const SimConfig& c, double (&w)[3]) {
  const TskTuning& t = c.controller.tsk;
  const double scale[3] = {t.feedforward_stiffness_scale, t.feedforward_damping_scale,
                           t.feedforward_inertia_scale};
  for (double& x : w) x = 0.0;
  if (scale[0] == 0.0 && scale[1] == 0.0 && scale[2] == 0.0) return;
  const double hover[2] = {50.0, 50.0};  // the mapping's base pulses: the hover point
  const DesignPlant plant =
      resolve_design_plant(c.controller.design, c.plant, c.rotor, c.mapping, hover);
  inverse_feedforward(plant, c.mapping, w);
  for (int i = 0; i < 3; ++i) w[i] *= scale[i];
}

}  // namespace sim
