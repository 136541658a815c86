#include "sim/config.hpp"

#include <cmath>

#include "sim/linear_design.hpp"
#include "sim/lqr_controller.hpp"
#include "sim/pdc_controller.hpp"
#include "sim/state_feedback_controller.hpp"

namespace sim {

namespace {

// The linear baselines' keys, then (when those are in range) the design itself, so a failed
// Riccati solution or an uncontrollable model is reported when the scenario is loaded.
void validate_linear_design(const SimConfig& c, Issues& issues) {
  const std::size_t before = issues.size();
  const ControllerSpec& k = c.controller;
  validate(k.design, issues);
  const bool lqr = k.kind == ControllerKind::Lqr;
  const bool pdc = k.kind == ControllerKind::PdcTsk;
  if (lqr) {
    validate(k.lqr, issues);
  } else if (pdc) {
    validate(k.pdc_tsk, issues);
  } else {
    validate(k.state_feedback, issues);
  }
  Issues elsewhere;  // reported by their own validate(); here they only prevent the design
  validate(c.mapping, elsewhere);
  validate(c.plant, elsewhere);
  validate(c.rotor[0], elsewhere, "rotor1");
  validate(c.rotor[1], elsewhere, "rotor2");
  check_range(elsewhere, "loop.control_period_s", c.loop.control_period_s, 0.001, 0.1, "s");
  if (issues.size() != before || !elsewhere.empty()) return;
  const double* base = lqr   ? k.lqr.law.base_duty_pct
                       : pdc ? k.pdc_tsk.near.law.base_duty_pct
                             : k.state_feedback.law.base_duty_pct;
  const DesignPlant plant = resolve_design_plant(k.design, c.plant, c.rotor, c.mapping, base);
  Issues design;
  if (lqr) {
    design_lqr(k.lqr, plant, c.loop.control_period_s, design);
  } else if (pdc) {
    design_pdc(k.pdc_tsk, plant, c.loop.control_period_s, design);
  } else {
    design_state_feedback(k.state_feedback, plant, c.loop.control_period_s, design);
  }
  issues.insert(issues.end(), design.begin(), design.end());
}

}  // namespace

Issues validate(const SimConfig& c) {
  Issues issues;
  validate(c.plant, issues);
  validate(c.rotor[0], issues, "rotor1");
  validate(c.rotor[1], issues, "rotor2");
  validate(c.esc, issues);
  validate(c.mapping, issues);
  validate(c.imu, issues);
  validate(c.calibration, issues);
  validate(c.estimator, issues);
  validate(c.trajectory, issues);
  validate(c.disturbance, issues);
  validate(c.controller.reference_shaper, issues);
  if (c.controller.kind == ControllerKind::Tsk || c.controller.kind == ControllerKind::AdaptiveTsk)
    validate(c.controller.tsk, issues);
  if (c.controller.kind == ControllerKind::Pid) validate(c.controller.pid, issues);
  if (c.controller.kind == ControllerKind::Mamdani) validate(c.controller.mamdani, issues);
  if (c.controller.kind == ControllerKind::AdaptiveTsk) validate(c.controller.adaptive, issues);
  if (c.controller.kind == ControllerKind::Tsk2) {
    validate(c.controller.tsk2, issues);
    validate(c.controller.tsk2_tuning, issues);
  }
  if (c.controller.kind == ControllerKind::Lqr ||
      c.controller.kind == ControllerKind::StateFeedback ||
      c.controller.kind == ControllerKind::PdcTsk)
    validate_linear_design(c, issues);

  const LoopParams& l = c.loop;
  check_range(issues, "loop.duration_s", l.duration_s, 0.1, 3600.0, "s");
  check_range(issues, "loop.plant_step_s", l.plant_step_s, 1e-5, 0.005, "s");
  check_range(issues, "loop.control_period_s", l.control_period_s, 0.001, 0.1, "s");
  const double ratio = l.control_period_s / l.plant_step_s;
  if (std::fabs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    issues.push_back({"loop.control_period_s", "must be a whole multiple of loop.plant_step_s"});
  }
  if (!(l.compute_delay_s >= 0.0 && l.compute_delay_s < l.control_period_s)) {
    issues.push_back({"loop.compute_delay_s", "must be in [0, loop.control_period_s)"});
  }
  if (!std::isnan(l.initial_theta_rad)) {
    check_range(issues, "loop.initial_theta_deg", l.initial_theta_rad * 57.29577951308232, -45.0,
                45.0, "deg");
  }
  check_range(issues, "loop.settle_s", l.settle_s, 0.0, 600.0, "s");
  check_range(issues, "loop.base_duty1_pct", l.base_duty_pct[0], 0.0, 100.0, "%");
  check_range(issues, "loop.base_duty2_pct", l.base_duty_pct[1], 0.0, 100.0, "%");
  check_range(issues, "metrics.eval_start_s", c.metrics.eval_start_s, 0.0, l.duration_s, "s");
  check_range(issues, "metrics.steady_window_s", c.metrics.steady_window_s, l.control_period_s,
              l.duration_s, "s");
  check_range(issues, "montecarlo.trials", c.montecarlo.trials, 0, 100000, "");
  check_range(issues, "montecarlo.threads", c.montecarlo.threads, 0, 1024, "");
  return issues;
}

const char* to_string(ControllerKind k) noexcept {
  switch (k) {
    case ControllerKind::Tsk: return "tsk";
    case ControllerKind::Pid: return "pid";
    case ControllerKind::Mamdani: return "mamdani";
    case ControllerKind::Lqr: return "lqr";
    case ControllerKind::StateFeedback: return "state_feedback";
    case ControllerKind::AdaptiveTsk: return "adaptive_tsk";
    case ControllerKind::Tsk2: return "tsk2";
    case ControllerKind::PdcTsk: return "pdc_tsk";
  }
  return "unknown";
}

}  // namespace sim
