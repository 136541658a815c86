#include "bicopter/report/estimator_section.hpp"

#include <cmath>
#include <cstdio>

namespace bicopter {

namespace {

std::string deg(double x) { return format_number("%.3f", x); }

}  // namespace

const std::vector<std::string>& kalman_bias_overrides() {
  static const std::vector<std::string> o = {"estimator.kind=\"kalman_bias\"",
                                             "estimator.kalman_gyro_sigma_dps=0.3"};
  return o;
}

double estimation_rms_deg(const sim::Trace& t) {
  double sum = 0.0;
  for (std::size_t k = 0; k < t.theta_deg.size(); ++k) {
    const double d = t.theta_est_deg[k] - t.theta_deg[k];
    sum += d * d;
  }
  return t.theta_deg.empty() ? std::nan("")
                             : std::sqrt(sum / static_cast<double>(t.theta_deg.size()));
}

void add_estimator_section(Document& doc, const SuiteRun& main, const SuiteRun& with_kalman,
                           const std::string& title) {
  std::vector<std::vector<std::string>> rows;
  for (const ExperimentOutcome& o : main.outcomes) {
    if (o.spec.kind != ExperimentKind::Tracking) continue;
    std::vector<std::string> row = {o.spec.id, deg(o.result.truth.rmse_deg),
                                    deg(o.result.estimate.rmse_deg),
                                    deg(estimation_rms_deg(o.result.trace))};
    if (const ExperimentOutcome* k = with_kalman.find(o.spec.id)) {
      row.push_back(deg(k->result.truth.rmse_deg));
      row.push_back(deg(k->result.estimate.rmse_deg));
      row.push_back(deg(estimation_rms_deg(k->result.trace)));
    }
    rows.push_back(row);
  }
  if (rows.empty()) return;
  doc.heading(3, "What limits the true-angle figures — " + title);
  doc.paragraph(
      "The controller sees only the estimate θ̂. On the simulator's default sensor chain "
      "(docs/plant.md §10: the sensor's offsets calibrated away before the experiment as the "
      "firmware does it, leaving about 0.02° of level and 0.003 °/s of gyro bias plus the bias "
      "walk; 0.05 g of propeller vibration; complementary filter α = 0.98) θ̂ itself is off from "
      "the true angle by the rms below, which no controller that sees θ̂ can remove. The paper's "
      "figures come from its IMU, like our estimate-based column. The last three columns rerun "
      "the same controller with a two-state Kalman filter that also estimates the gyro bias (`" +
      kalman_bias_overrides()[0] + "`, `" + kalman_bias_overrides()[1] +
      "`): a sensitivity study, not the default, because the paper does not say which filter its "
      "rig used. The level calibration's residual stays: no filter can see it.");
  std::vector<std::string> header = {"experiment", "RMSE true [°]", "RMSE estimate [°]",
                                     "rms(θ̂ − θ) [°]"};
  if (!with_kalman.outcomes.empty()) {
    header.insert(header.end(),
                  {"kalman_bias: RMSE true [°]", "RMSE estimate [°]", "rms(θ̂ − θ) [°]"});
  }
  doc.table(header, rows);
}

}  // namespace bicopter
