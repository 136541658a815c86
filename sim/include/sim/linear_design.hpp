// sim/linear_design.hpp — the design model of the linear baselines and the matrix algebra that
// turns it into gains: ZOH discretisation, the discrete Riccati equation, Ackermann's formula.
//
// Operating point: θ = 0, θ' = 0, both rotors at the command mapping's pulses for their base
// duties (50 % is the mapping's base pulse, 1300 µs by default). Input: the differential pulse u
// [µs] (p1 = p_i + u, p2 = p_i − u). Linearising J θ'' = −b θ' − k sin θ + L (F1 − F2) there:
//   J = J_bar + m_p x_p²,  k = k (sin θ ≈ θ; the payload's cos θ term has zero slope at 0),
//   b = b_bear + b_aero(ω1, ω2 at the base speeds),
//   G = L·(dF1/dp + dF2/dp) [N·m/µs], dF/dp = T_max·((1 − e) + 2e·u_b)/(full − start),
//   rotor lag: the differential thrust follows u through τ = mean(τ_up, τ_down of both rotors).
// States in edge units: x = [θ deg, θ' deg/s, u_f µs] (u_f the lagged input, omitted when the
// lag is not modelled), so with c = 180/π:
//   θ'' = −(k/J)·θ − (b/J)·θ' + c·(G/J)·u_f,   u_f' = (u − u_f)/τ   (without lag: u_f ≡ u).
// Discretised exactly under a zero-order hold at Ts (matrix exponential), then augmented with a
// discrete integrator of the tracking error z_{k+1} = z_k + Ts·(θ_k − r_k) [deg·s].
// The design always uses these nominal values (controller.design.* or, when unset, the
// scenario's own plant before any Monte Carlo randomisation): the controller never sees the
// randomised plant.
#ifndef SIM_LINEAR_DESIGN_HPP
#define SIM_LINEAR_DESIGN_HPP

#include <Eigen/Dense>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "sim/esc.hpp"
#include "sim/issue.hpp"
#include "sim/linear_params.hpp"
#include "sim/plant.hpp"
#include "sim/rotor.hpp"

namespace sim {

/// The resolved linear model (SI, per µs of differential pulse).
struct DesignPlant {
  double inertia_kg_m2 = 0.0;
  double restoring_n_m_per_rad = 0.0;
  double damping_n_m_s_per_rad = 0.0;
  double torque_gain_n_m_per_us = 0.0;
  double rotor_lag_s = 0.0;
  bool model_rotor_lag = true;
  int states() const noexcept { return model_rotor_lag ? 3 : 2; }
};

DesignPlant resolve_design_plant(const DesignPlantParams& d, const PlantParams& plant,
                                 const RotorParams rotors[2], const CommandMapping& mapping,
                                 const double base_duty_pct[2]);

struct StateSpace {
  Eigen::MatrixXd a;
  Eigen::MatrixXd b;
};

StateSpace continuous_model(const DesignPlant& p);
/// Exact ZOH: [Φ Γ; 0 I] = exp([A B; 0 0]·Ts).
StateSpace discretise_zoh(const StateSpace& c, double ts_s);
/// Appends z_{k+1} = z_k + Ts·x_0 (the integral of the angle error) as the last state.
StateSpace augment_integral(const StateSpace& d, double ts_s);

struct DareSolution {
  Eigen::MatrixXd p;               ///< stabilising solution
  Eigen::RowVectorXd k;            ///< u = −K·x, K = (R + BᵀPB)⁻¹ BᵀPA
  double relative_residual = 0.0;  ///< ‖AᵀPA − P − AᵀPB(R+BᵀPB)⁻¹BᵀPA + Q‖_F / ‖P‖_F
  int iterations = 0;
  bool converged = false;
};

/// Structure-preserving doubling (quadratic convergence; stops when the relative change of P
/// is below 1e-14, at most 200 doublings). Single input: R is a scalar > 0, Q ⪰ 0 diagonal.
DareSolution solve_dare(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                        const Eigen::MatrixXd& q, double r);

/// Ackermann: K = [0 … 0 1]·𝒞⁻¹·φ(A), φ(z) = Π(z − p_i). Empty when (A, B) is not
/// controllable (𝒞 reciprocal condition < 1e-12). Poles must come in conjugate pairs.
Eigen::RowVectorXd ackermann(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                             const std::vector<std::complex<double>>& poles);

/// s-plane poles: a pair with natural frequency ω [rad/s] and damping ζ (real for ζ ≥ 1).
std::vector<std::complex<double>> pole_pair(double natural_freq_rad_s, double damping);
/// z = exp(s·Ts) for each pole.
std::vector<std::complex<double>> to_discrete(const std::vector<std::complex<double>>& s,
                                              double ts_s);

}  // namespace sim

#endif  // SIM_LINEAR_DESIGN_HPP
