// sim/rig_pair.hpp — two rigs' plant steps in the two lanes of one instruction stream.
//
// Two independent trials stepped in lockstep: lane i computes RigModel::step of rig i with the
// same IEEE operations in the same order (packed SSE2 arithmetic rounds each lane as the scalar
// operation would), so each lane's result is bit-identical to the scalar step's. What the
// scalar step decides by a branch (payload, aero damping, the stops) is selected per lane;
// a stage whose turn is too large for angle addition, and a linear plant, take the scalar code.
// One step of two rigs costs little more than one step of one: the core runs the two lanes'
// dependency chains side by side.
#ifndef SIM_RIG_PAIR_HPP
#define SIM_RIG_PAIR_HPP

#include <cstdint>
#include <cstring>

#include "sim/rig.hpp"

namespace sim {

namespace pair_detail {

using Lanes = double __attribute__((vector_size(16)));
using Mask = std::int64_t __attribute__((vector_size(16)));

inline Lanes lanes(double a, double b) noexcept { return Lanes{a, b}; }
inline bool any(Mask m) noexcept { return (m[0] | m[1]) != 0; }
// std::fabs per lane: the sign bit cleared.
inline Lanes abs(Lanes a) noexcept {
  Mask bits;
  std::memcpy(&bits, &a, sizeof bits);
  bits &= Mask{0x7FFFFFFFFFFFFFFF, 0x7FFFFFFFFFFFFFFF};
  std::memcpy(&a, &bits, sizeof a);
  return a;
}

struct LaneSineCosine {
  Lanes sin, cos;
};

// rotated() per lane; a lane beyond its small-angle range gets the scalar function's answer.
inline LaneSineCosine rotated(const LaneSineCosine& a, Lanes theta, Lanes delta) noexcept {
  if (any(~(abs(delta) <= 0.02))) {
    const SineCosine r0 = sim::rotated({a.sin[0], a.cos[0]}, theta[0], delta[0]);
    const SineCosine r1 = sim::rotated({a.sin[1], a.cos[1]}, theta[1], delta[1]);
    return {lanes(r0.sin, r1.sin), lanes(r0.cos, r1.cos)};
  }
  const Lanes d2 = delta * delta;
  const Lanes sin_d = delta * (1.0 - d2 * (1.0 / 6.0) * (1.0 - d2 * (1.0 / 20.0)));
  const Lanes one_minus_cos_d = d2 * 0.5 * (1.0 - d2 * (1.0 / 12.0) * (1.0 - d2 * (1.0 / 30.0)));
  return {a.sin + (a.cos * sin_d - a.sin * one_minus_cos_d),
          a.cos - (a.sin * sin_d + a.cos * one_minus_cos_d)};
}

// Both rigs' constants, lane i from rig i.
struct LaneRig {
  Lanes thrust_coeff[2], arm, bearing, aero_per_speed[2], restoring, payload_torque, stop_angle,
      stop_stiffness, stop_damping, coulomb, inv_smoothing, inv_inertia, step_s;
  Mask aero, payload;
  bool all_aero, any_payload;
  Lanes decay_half[2][2], decay_full[2][2];  // [rotor][0: up, 1: down]
};

inline LaneRig lane_rig(const RigModel* const m[2], const RigStep* const k[2]) noexcept {
  LaneRig r;
  auto both = [&](auto get) { return lanes(get(0), get(1)); };
  for (int i = 0; i < 2; ++i) {
    r.thrust_coeff[i] = both([&](int l) { return m[l]->rotor[i]->thrust_coeff_n_s2; });
    r.aero_per_speed[i] = both([&](int l) { return m[l]->bar.aero_per_speed[i]; });
    for (int side = 0; side < 2; ++side) {
      r.decay_half[i][side] = both([&](int l) { return k[l]->decay_half[i][side]; });
      r.decay_full[i][side] = both([&](int l) { return k[l]->decay_full[i][side]; });
    }
  }
  r.arm = both([&](int l) { return m[l]->plant->arm_m; });
  r.bearing = both([&](int l) { return m[l]->plant->bearing_damping_n_m_s_per_rad; });
  r.restoring = both([&](int l) { return m[l]->plant->restoring_n_m_per_rad; });
  r.payload_torque = both([&](int l) { return m[l]->bar.payload_torque; });
  r.stop_angle = both([&](int l) { return m[l]->plant->stop_angle_rad; });
  r.stop_stiffness = both([&](int l) { return m[l]->plant->stop_stiffness_n_m_per_rad; });
  r.stop_damping = both([&](int l) { return m[l]->plant->stop_damping_n_m_s_per_rad; });
  r.coulomb = both([&](int l) { return m[l]->plant->coulomb_torque_n_m; });
  r.inv_smoothing = both([&](int l) { return m[l]->bar.inv_coulomb_smoothing; });
  r.inv_inertia = both([&](int l) { return m[l]->bar.inv_inertia; });
  r.step_s = both([&](int l) { return k[l]->step_s; });
  r.aero = Mask{m[0]->plant->aero_damping ? -1 : 0, m[1]->plant->aero_damping ? -1 : 0};
  r.payload = r.payload_torque != 0.0;
  r.all_aero = r.aero[0] != 0 && r.aero[1] != 0;
  r.any_payload = any(r.payload);
  return r;
}

// bar_torque() of the nonlinear plant, per lane.
inline Lanes bar_torque(Lanes theta, const LaneSineCosine& sc, Lanes rate, Lanes drive,
                        Lanes damping, const LaneRig& r) noexcept {
  Lanes torque = drive - r.restoring * sc.sin;
  if (r.any_payload) torque = r.payload ? torque - r.payload_torque * sc.cos : torque;
  const Lanes beyond = abs(theta) - r.stop_angle;
  const Mask at_stop = beyond > 0.0;
  Lanes rate_damping = damping;
  if (any(at_stop)) {  // what neither lane needs is skipped, as the scalar code skips it
    const Lanes push =
        (theta > 0.0 ? lanes(1.0, 1.0) : lanes(-1.0, -1.0)) * r.stop_stiffness * beyond;
    torque = at_stop ? torque - push : torque;
    rate_damping = at_stop ? damping + r.stop_damping : damping;
  }
  const Lanes s = rate * r.inv_smoothing;
  const Lanes q = s > 1.0 ? lanes(1.0, 1.0) : (s < -1.0 ? lanes(-1.0, -1.0) : s);
  const Lanes friction = r.coulomb * (q * (1.5 - 0.5 * q * q));
  return torque - (rate_damping * rate + friction);
}

}  // namespace pair_detail

/// Two rigs' states in the lanes the pair step computes in (lane i: rig i). A period's loop
/// carries them from step to step in registers and unpacks a lane only where it is read.
struct RigLanes {
  pair_detail::Lanes theta, rate, speed[2];
  pair_detail::LaneSineCosine sc;

  static RigLanes of(const RigState x[2], const SineCosine sc[2]) noexcept {
    using pair_detail::lanes;
    return {lanes(x[0].theta_rad, x[1].theta_rad),
            lanes(x[0].rate_rad_s, x[1].rate_rad_s),
            {lanes(x[0].speed_rad_s[0], x[1].speed_rad_s[0]),
             lanes(x[0].speed_rad_s[1], x[1].speed_rad_s[1])},
            {lanes(sc[0].sin, sc[1].sin), lanes(sc[0].cos, sc[1].cos)}};
  }
  RigState state(int l) const noexcept { return {theta[l], rate[l], {speed[0][l], speed[1][l]}}; }
  SineCosine sine_cosine(int l) const noexcept { return {sc.sin[l], sc.cos[l]}; }
};

/// RigModel::step of two rigs at once: lane i is rig models[i] with steps[i]. Built per
/// control period (it copies the constants, which a payload step changes between periods).
class RigPair {
 public:
  RigPair(const RigModel* const models[2], const RigStep* const steps[2]) noexcept
      : models_{models[0], models[1]},
        steps_{steps[0], steps[1]},
        r_(pair_detail::lane_rig(models, steps)),
        linear_(models[0]->plant->model == PlantModel::Linear ||
                models[1]->plant->model == PlantModel::Linear) {}

  /// x[i] and sc[i] become what models[i]->step(x[i], holds[i], *steps[i], sc[i]) makes them.
  void step(const RigHold holds[2], RigState x[2], SineCosine sc[2]) const noexcept {
    RigLanes s = RigLanes::of(x, sc);
    step(holds, s);
    for (int l = 0; l < 2; ++l) {
      x[l] = s.state(l);
      sc[l] = s.sine_cosine(l);
    }
  }

  /// The same on the lanes: inlined into the caller's loop, so they stay in registers.
  [[gnu::always_inline, gnu::flatten]] void step(const RigHold holds[2],
                                                 RigLanes& s) const noexcept {
    using namespace pair_detail;
    if (linear_) {
      for (int l = 0; l < 2; ++l) {
        SineCosine sc = s.sine_cosine(l);
        const RigState x = models_[l]->step(s.state(l), holds[l], *steps_[l], sc);
        s.theta[l] = x.theta_rad;
        s.rate[l] = x.rate_rad_s;
        for (int i = 0; i < 2; ++i) s.speed[i][l] = x.speed_rad_s[i];
        s.sc.sin[l] = sc.sin;
        s.sc.cos[l] = sc.cos;
      }
      return;
    }
    const LaneRig& r = r_;
    const Lanes h = r.step_s;
    Lanes half[2], full[2];
    for (int i = 0; i < 2; ++i) {
      const Lanes steady = lanes(holds[0].steady_speed_rad_s[i], holds[1].steady_speed_rad_s[i]);
      const Mask up = steady > s.speed[i];
      const Lanes gap = s.speed[i] - steady;
      half[i] = steady + gap * (up ? r.decay_half[i][0] : r.decay_half[i][1]);
      full[i] = steady + gap * (up ? r.decay_full[i][0] : r.decay_full[i][1]);
    }
    const Lanes disturbance =
        lanes(holds[0].disturbance_torque_n_m, holds[1].disturbance_torque_n_m);
    auto drive = [&](const Lanes v[2]) {
      return r.arm * (r.thrust_coeff[0] * v[0] * v[0] - r.thrust_coeff[1] * v[1] * v[1]) +
             disturbance;
    };
    auto damping = [&](const Lanes v[2]) {
      const Lanes aero = r.aero_per_speed[0] * abs(v[0]) + r.aero_per_speed[1] * abs(v[1]);
      return r.bearing + (r.all_aero ? aero : (r.aero ? aero : lanes(0.0, 0.0)));
    };
    const Lanes drive0 = drive(s.speed), drive_h = drive(half), drive_f = drive(full);
    const Lanes damp0 = damping(s.speed), damp_h = damping(half), damp_f = damping(full);

    const Lanes th = s.theta, w = s.rate;
    const LaneSineCosine s0 = s.sc;
    const Lanes half_h = 0.5 * h, half_hj = 0.5 * h * r.inv_inertia, hj = h * r.inv_inertia;
    const Lanes t1 = bar_torque(th, s0, w, drive0, damp0, r);
    const Lanes w2 = w + half_hj * t1;
    const Lanes t2 =
        bar_torque(th + half_h * w, rotated(s0, th, half_h * w), w2, drive_h, damp_h, r);
    const Lanes w3 = w + half_hj * t2;
    const Lanes t3 =
        bar_torque(th + half_h * w2, rotated(s0, th, half_h * w2), w3, drive_h, damp_h, r);
    const Lanes w4 = w + hj * t3;
    const Lanes t4 = bar_torque(th + h * w3, rotated(s0, th, h * w3), w4, drive_f, damp_f, r);
    const Lanes turn = (h / 6.0) * ((w + w4) + 2.0 * (w2 + w3));
    s.sc = rotated(s0, th, turn);
    s.theta = th + turn;
    s.rate = w + (hj / 6.0) * ((t1 + t4) + 2.0 * (t2 + t3));
    s.speed[0] = full[0];
    s.speed[1] = full[1];
  }

 private:
  const RigModel* models_[2];
  const RigStep* steps_[2];
  pair_detail::LaneRig r_;
  bool linear_;
};

}  // namespace sim

#endif  // SIM_RIG_PAIR_HPP
