// sim/lqr_controller.hpp — LQR with integral action on the linearised bar (linear_design.hpp).
//
// Design: the ZOH-discretised, integrator-augmented model x_{k+1} = A·x_k + B·u_k with
// x = [θ deg, θ' deg/s, u_f µs (when the lag is modelled), z deg·s] and u the differential pulse
// [µs]; K minimises Σ xᵀQx + R·u² with Q = diag(q_angle, q_rate, q_lag, q_integral), from the
// stabilising solution P of the discrete algebraic Riccati equation (solve_dare). A design whose
// Riccati residual exceeds 1e-9 (relative), or whose closed loop A − BK is not strictly inside the
// unit circle, is reported as an Issue. Run time: observer_feedback.hpp.
#ifndef SIM_LQR_CONTROLLER_HPP
#define SIM_LQR_CONTROLLER_HPP

#include <memory>
#include <string>

#include "sim/linear_params.hpp"
#include "sim/observer_feedback.hpp"

namespace sim {

struct LqrDesign {
  StateSpace augmented;  ///< A, B the Riccati equation was solved for
  Eigen::MatrixXd q;
  DareSolution dare;
  LinearGains gains;
};

/// Designs on the given (nominal) plant at period ts_s; fills issues when the design fails.
LqrDesign design_lqr(const LqrParams& p, const DesignPlant& plant, double ts_s, Issues& issues);

class LqrController final : public Controller {
 public:
  static std::unique_ptr<LqrController> create(const LqrParams& p, const DesignPlant& plant,
                                               const CommandMapping& w, double ts_s,
                                               Issues& issues);
  const char* name() const noexcept override { return "lqr"; }
  void reset() noexcept override { law_.reset(); }
  RotorCommand update(double reference_rad, double measurement_rad, double dt_s) noexcept override {
    return law_.update(reference_rad, measurement_rad, dt_s);
  }
  ControllerStatus status() const noexcept override { return law_.status(); }
  std::unique_ptr<Controller> clone() const override;
  const LqrDesign& design() const noexcept { return design_; }

 private:
  LqrController(LqrDesign d, const ObserverFeedback& law) : design_(std::move(d)), law_(law) {}
  LqrDesign design_;
  ObserverFeedback law_;
};

}  // namespace sim

#endif  // SIM_LQR_CONTROLLER_HPP
