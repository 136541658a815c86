#include "infer/figures.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bicopter/report/forced_readings.hpp"

namespace infer {

namespace {

struct Split {
  const char* experiment;
  Role role;
  bool forced;  ///< a forced-rotor run: taken in the chosen reading
};

// The paper's tests in its own order, each with its part of the split.
constexpr Split kSplit[] = {
    {"track_10", Role::Calibration, false},         {"track_15", Role::Calibration, false},
    {"track_20", Role::Calibration, false},         {"robust_rotor1_high", Role::Calibration, true},
    {"track_12", Role::Validation, false},          {"track_17", Role::Validation, false},
    {"step_10", Role::Validation, false},           {"robust_rotor2_high", Role::Validation, true},
    {"robust_alternating", Role::Validation, true}, {"mc_step_10", Role::Validation, false},
};

bool is_tracking(const std::string& id) { return id.rfind("track_", 0) == 0; }

void add(std::vector<Figure>& out, const bicopter::PaperResults& paper, const std::string& id,
         Role role) {
  const auto e = paper.experiments.find(id);
  if (e == paper.experiments.end() || e->second.metrics.empty())
    throw std::invalid_argument("the paper-results file gives no figure for " + id);
  for (const auto& [metric, value] : e->second.metrics) {
    if (!value.value) continue;
    if (metric == "settling_time_s" && is_tracking(id)) continue;  // it is t_f
    Figure f;
    f.experiment = id;
    f.metric = metric;
    f.simulated = metric == "settling_time_s" ? "settling_time_5pct_s" : metric;
    f.role = role;
    f.upper_bound = metric == "settling_time_s";
    f.target = *value.value;
    f.target_spread = value.std.value_or(0.0);
    f.source = value.source;
    out.push_back(f);
  }
}

}  // namespace

const char* to_string(Role r) noexcept {
  switch (r) {
    case Role::Calibration: return "calibration";
    case Role::Validation: return "validation";
    case Role::Shown: return "shown";
  }
  return "?";
}

const char* to_string(ForcedReading r) noexcept {
  return r == ForcedReading::Override ? "override" : "additive";
}

double Figure::residual() const noexcept {
  if (!std::isfinite(got)) return 10.0;
  const double r = (got - target) / target;
  return upper_bound ? std::max(0.0, r) : r;
}

double Figure::tolerance() const noexcept {
  const double own = role == Role::Calibration ? 0.10 : 0.20;
  return std::max(own, target_spread / std::fabs(target));
}

bool Figure::within() const noexcept { return std::fabs(residual()) <= tolerance(); }

std::vector<Figure> paper_figures(const bicopter::PaperResults& paper, ForcedReading reading) {
  std::vector<Figure> out;
  for (const Split& s : kSplit) {
    const std::string id = s.forced && reading == ForcedReading::Additive
                               ? bicopter::additive_twin(s.experiment)
                               : std::string(s.experiment);
    add(out, paper, id, s.role);
  }
  // The other reading of the forced runs, for the report only.
  for (const Split& s : kSplit) {
    if (!s.forced) continue;
    const std::string id = reading == ForcedReading::Additive
                               ? std::string(s.experiment)
                               : bicopter::additive_twin(s.experiment);
    add(out, paper, id, Role::Shown);
  }
  return out;
}

std::vector<std::string> experiments_of(const std::vector<Figure>& figures) {
  std::vector<std::string> ids;
  for (const Figure& f : figures)
    if (std::find(ids.begin(), ids.end(), f.experiment) == ids.end()) ids.push_back(f.experiment);
  return ids;
}

}  // namespace infer
