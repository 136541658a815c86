#include "sim/lqr_controller.hpp"

#include "sim/linear_factory.hpp"

#include <sstream>

namespace sim {

namespace {

double spectral_radius(const Eigen::MatrixXd& m) { return m.eigenvalues().cwiseAbs().maxCoeff(); }

}  // namespace

void validate(const LqrParams& p, Issues& issues, const std::string& prefix) {
  const std::string k = prefix + ".";
  check_range(issues, k + "q_angle_per_deg2", p.q_angle_per_deg2, 0.0, 1e8, "1/deg²");
  check_range(issues, k + "q_rate_s2_per_deg2", p.q_rate_s2_per_deg2, 0.0, 1e8, "s²/deg²");
  check_range(issues, k + "q_lag_per_us2", p.q_lag_per_us2, 0.0, 1e8, "1/µs²");
  check_range(issues, k + "q_integral_per_deg2_s2", p.q_integral_per_deg2_s2, 0.0, 1e8,
              "1/(deg²·s²)");
  check_range(issues, k + "r_per_us2", p.r_per_us2, 1e-9, 1e8, "1/µs²");
  validate(p.law, issues, prefix);
}

LqrDesign design_lqr(const LqrParams& p, const DesignPlant& plant, double ts_s, Issues& issues) {
  LqrDesign d;
  d.gains.plant = discretise_zoh(continuous_model(plant), ts_s);
  d.augmented = augment_integral(d.gains.plant, ts_s);
  const auto n = d.augmented.a.rows();
  d.q = Eigen::MatrixXd::Zero(n, n);
  d.q(0, 0) = p.q_angle_per_deg2;
  d.q(1, 1) = p.q_rate_s2_per_deg2;
  if (plant.model_rotor_lag) d.q(2, 2) = p.q_lag_per_us2;
  d.q(n - 1, n - 1) = p.q_integral_per_deg2_s2;
  d.dare = solve_dare(d.augmented.a, d.augmented.b, d.q, p.r_per_us2);
  d.gains.k = d.dare.k;

  std::ostringstream why;
  why.precision(3);
  if (!d.dare.converged) {
    why << "design failed: the discrete Riccati equation did not converge in " << d.dare.iterations
        << " doublings (q_angle and q_integral must be > 0)";
  } else if (!(d.dare.relative_residual < 1e-9)) {
    why << "design failed: Riccati residual " << d.dare.relative_residual << " > 1e-9";
  } else {
    const double rho = spectral_radius(d.augmented.a - d.augmented.b * d.dare.k);
    if (!(rho < 1.0)) why << "design failed: closed loop not stable (|z|max = " << rho << ")";
  }
  if (!why.str().empty()) issues.push_back({"controller.lqr", why.str()});

  d.gains.l =
      observer_gain(d.gains.plant, to_discrete(observer_poles(p.law, plant.states()), ts_s));
  reference_feedforward(p.law, plant, d.gains);
  if (d.gains.l.size() == 0) {
    issues.push_back({"controller.lqr.observer_natural_freq_rad_s",
                      "design failed: the observer's poles cannot be placed (not observable)"});
  }
  return d;
}

std::unique_ptr<LqrController> LqrController::create(const LqrParams& p, const DesignPlant& plant,
                                                     const CommandMapping& w, double ts_s,
                                                     Issues& issues) {
  LqrDesign d;
  if (!validate_and_design(
          p, w, issues, [&] { return design_lqr(p, plant, ts_s, issues); }, d))
    return nullptr;
  const ObserverFeedback law(d.gains, p.law, w);
  return std::unique_ptr<LqrController>(new LqrController(std::move(d), law));
}

std::unique_ptr<Controller> LqrController::clone() const {
  auto c = std::unique_ptr<LqrController>(new LqrController(*this));
  c->reset();
  return c;
}

}  // namespace sim
