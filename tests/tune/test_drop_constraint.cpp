// tune::drop_constraint (`bicopter tune --drop-constraint METRIC@SCENARIO`): the constraint stops
// covering that scenario and keeps every other; one left with none is removed; a pair no
// constraint covers is an error at the option.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tune/spec.hpp"

namespace {

const std::string kPidSpec = std::string(BICOPTER_SOURCE_DIR) + "/tuning/pid.toml";
const bicopter::SourcePlace kPlace{"--drop-constraint", 1, 1};

// The scenarios each constraint of `spec` covers, as "metric: a b c" ("all" for every scenario).
std::vector<std::string> coverage(const tune::Spec& spec) {
  std::vector<std::string> out;
  for (const tune::Constraint& c : spec.constraints) {
    std::string s = c.metric + ":";
    for (const std::string& sc : c.scenarios) s += " " + sc;
    out.push_back(c.scenarios.empty() ? s + " all" : s);
  }
  return out;
}

TEST(DropConstraint, RemovesOneScenarioFromOneConstraint) {
  tune::Spec spec = tune::load_spec(kPidSpec);
  ASSERT_EQ(coverage(spec), (std::vector<std::string>{
                                "max_abs_error_deg: robust_rotor2_high", "stop_contact_s: all",
                                "steady_state_error_deg: track_10 track_12 track_15 "
                                "track_17 track_20 robust_rotor2_high"}));
  tune::drop_constraint(spec, "max_abs_error_deg", "robust_rotor2_high", kPlace);
  tune::drop_constraint(spec, "stop_contact_s", "robust_rotor2_high", kPlace);
  EXPECT_EQ(coverage(spec),
            (std::vector<std::string>{
                "stop_contact_s: track_10 track_12 track_15 track_17 track_20 mc_track_10_tune",
                "steady_state_error_deg: track_10 track_12 track_15 track_17 track_20 "
                "robust_rotor2_high"}));
}

TEST(DropConstraint, APairNoConstraintCoversIsAnErrorAtTheOption) {
  const struct {
    const char* metric;
    const char* scenario;
  } cases[] = {
      {"overshoot_pct", "track_10"},      // no constraint on the metric
      {"max_abs_error_deg", "track_10"},  // the constraint does not cover it
      {"steady_state_error_deg", "mc_track_10_tune"},
      {"stop_contact_s", "no_such_scenario"},
  };
  for (const auto& c : cases) {
    tune::Spec spec = tune::load_spec(kPidSpec);
    try {
      tune::drop_constraint(spec, c.metric, c.scenario, kPlace);
      ADD_FAILURE() << c.metric << "@" << c.scenario << " was accepted";
    } catch (const bicopter::InputError& e) {
      ASSERT_EQ(e.diagnostics().size(), 1u);
      EXPECT_EQ(e.diagnostics().front().place.file, "--drop-constraint");
      EXPECT_EQ(e.diagnostics().front().message, std::string("no constraint on ") + c.metric +
                                                     " in a scenario named '" + c.scenario + "'");
    }
    EXPECT_EQ(spec.constraints.size(), 3u);
  }
}

}  // namespace
