// Bad scenario input → file:line:col diagnostics (unknown key, wrong type, out of range,
// malformed TOML), and --set overrides.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bicopter/diagnostic.hpp"
#include "sim/scenario.hpp"
#include "sim/units.hpp"

namespace {

std::string first_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    sim::load_scenario_text(text, "s.toml", overrides);
  } catch (const bicopter::InputError& e) {
    return e.diagnostics().front().format();
  }
  return "";
}

const char* kPid = "[controller]\nkind = \"pid\"\n";

TEST(ScenarioErrors, UnknownKeyPointsAtItsLine) {
  EXPECT_EQ(first_error(std::string(kPid) + "[plant]\ninertia_kg_m2 = 0.02\nintertia = 3\n"),
            "s.toml:5:12: error: unknown key 'plant.intertia'");
}

TEST(ScenarioErrors, UnknownKeySuggestsTheRightTable) {
  EXPECT_EQ(
      first_error(std::string(kPid) + "[imu]\ninertia_kg_m2 = 0.02\n"),
      "s.toml:4:17: error: unknown key 'imu.inertia_kg_m2' (did you mean 'plant.inertia_kg_m2'?)");
}

// The command window's keys name what replaced them, in a file and in --set.
TEST(ScenarioErrors, RetiredWindowKeysExplainTheMapping) {
  const std::string hint =
      ": the command window became the command mapping: set command_mapping.base1_us and "
      "base2_us (each rotor's pulse at 50 %) and command_mapping.authority_us (the swing to 0 % "
      "and 100 %); a window low_us..high_us is base (low + high)/2, authority (high − low)/2";
  EXPECT_EQ(first_error(std::string(kPid) + "[command_window]\nlow_us = 1280\n"),
            "s.toml:4:10: error: unknown key 'command_window.low_us'" + hint);
  EXPECT_EQ(first_error(kPid, {"command_window.high_us=1320"}),
            "--set 1:1:1: error: unknown key 'command_window.high_us'" + hint);
}

TEST(ScenarioErrors, CommandMappingKeys) {
  EXPECT_EQ(first_error(std::string(kPid) + "[command_mapping]\nauthority = 40\n"),
            "s.toml:4:13: error: unknown key 'command_mapping.authority'");  // a word, not a typo
  EXPECT_EQ(first_error(std::string(kPid) + "[command_mapping]\nauthority_us = 0\n"),
            "s.toml:4:16: error: command_mapping.authority_us must be in [1, 500] µs, got 0");
  EXPECT_EQ(first_error(std::string(kPid) + "[command_mapping]\nauthority_us = 350\n"),
            "s.toml:4:16: error: command_mapping.authority_us takes rotor 1 to 950–1650 µs "
            "(base ∓ authority), outside the ESC's 1000–2000 µs");
  EXPECT_EQ(first_error(std::string(kPid) + "[[disturbance.forced_rotors]]\nmode = \"replace\"\n"),
            "s.toml:4:8: error: disturbance.forced_rotors.0.mode: unknown value \"replace\", "
            "expected one of: \"override\" \"additive\"");
  const sim::Scenario s = sim::load_scenario_text(
      std::string(kPid) +
          "[command_mapping]\nbase1_us = 1290\nbase2_us = 1310\n"
          "authority_us = 60\n[[disturbance.forced_rotors]]\nmode = \"additive\"\n",
      "s.toml");
  EXPECT_EQ(s.config.mapping.base_us[0], 1290.0);
  EXPECT_EQ(s.config.mapping.base_us[1], 1310.0);
  EXPECT_EQ(s.config.mapping.authority_us, 60.0);
  EXPECT_EQ(s.config.disturbance.forced_rotors.at(0).mode, sim::ForcedMode::Additive);
}

TEST(ScenarioErrors, WrongType) {
  EXPECT_EQ(first_error(std::string(kPid) + "[plant]\narm_m = \"long\"\n"),
            "s.toml:4:9: error: plant.arm_m: expected a number");
  EXPECT_EQ(first_error(std::string(kPid) + "[imu]\ndlpf_cfg = 2.5\n"),
            "s.toml:4:12: error: imu.dlpf_cfg: expected an integer");
  EXPECT_EQ(first_error(std::string(kPid) + "[plant]\nmodel = \"quadratic\"\n"),
            "s.toml:4:9: error: plant.model: unknown value \"quadratic\", expected one of: "
            "\"nonlinear\" \"linear\"");
}

TEST(ScenarioErrors, OutOfRangePointsAtTheValue) {
  EXPECT_EQ(first_error(std::string(kPid) + "\n[rotor2]\ntau_up_s = 3\n"),
            "s.toml:5:12: error: rotor2.tau_up_s must be in [0.005, 0.5] s, got 3");
  // The set-point weight is a share of the reference: 0 to 1.
  EXPECT_EQ(first_error("[controller]\nkind = \"state_feedback\"\n[controller.state_feedback]\n"
                        "reference_weight = 1.5\n"),
            "s.toml:4:20: error: controller.state_feedback.reference_weight must be in [0, 1], got "
            "1.5");
  // The shaper's limits are magnitudes: 0 turns one off, a negative one is an error.
  EXPECT_EQ(first_error(std::string(kPid) + "[controller.reference_shaper]\n"
                                            "max_accel_deg_s2 = -55.4\n"),
            "s.toml:4:20: error: controller.reference_shaper.max_accel_deg_s2 must be in "
            "[0, 100000] °/s², got -55.4");
}

TEST(ScenarioErrors, MalformedToml) {
  const std::string e = first_error(std::string(kPid) + "[plant\narm_m = 1\n");
  EXPECT_EQ(e.rfind("s.toml:3:", 0), 0u) << e;
  EXPECT_NE(e.find("error: malformed TOML"), std::string::npos) << e;
}

TEST(ScenarioErrors, BadArrayElementKey) {
  EXPECT_EQ(first_error(std::string(kPid) + "[[trajectory.move]]\ntarget = 10\n"),
            "s.toml:4:10: error: unknown key 'target' in [[trajectory.move]] (expected one of: "
            "start_s, target_deg, duration_s, shape)");
}

TEST(ScenarioErrors, OverrideErrorsNameTheSetArgument) {
  EXPECT_EQ(first_error(kPid, {"plant.arm_m=0.25", "plant.nope=1"}),
            "--set 2:1:1: error: unknown key 'plant.nope'");
  EXPECT_EQ(first_error(kPid, {"plant.arm_m=9"}),
            "--set 1:1:13: error: plant.arm_m must be in [0.05, 1] m, got 9");
  EXPECT_EQ(first_error(kPid, {"plant.arm_m"}),
            "--set 1:1:1: error: expected key=value, got 'plant.arm_m'");
}

TEST(Scenario, OverridesApplyToScalarsAndArrayElements) {
  const std::string text =
      std::string(kPid) +
      "[trajectory]\ninitial_deg = -10\n[[trajectory.move]]\nstart_s = 1\ntarget_deg = 10\n";
  const sim::Scenario s = sim::load_scenario_text(
      text, "s.toml",
      {"plant.model=linear", "plant.inertia_kg_m2 = 0.02", "trajectory.move.0.target_deg=12"});
  EXPECT_EQ(s.config.plant.model, sim::PlantModel::Linear);
  EXPECT_DOUBLE_EQ(s.config.plant.inertia_kg_m2, 0.02);
  EXPECT_DOUBLE_EQ(s.config.trajectory.moves.at(0).target_rad, sim::deg_to_rad(12.0));
  EXPECT_DOUBLE_EQ(s.config.trajectory.initial_rad, sim::deg_to_rad(-10.0));
}

TEST(Scenario, ResolvedConfigHasEveryKeyInEdgeUnits) {
  const sim::Scenario s =
      sim::load_scenario_text(std::string(kPid) + "[plant]\nstop_angle_deg = 40\n", "s.toml");
  const nlohmann::json j = sim::resolved_config(s.config);
  EXPECT_DOUBLE_EQ(j["plant"]["stop_angle_deg"].get<double>(), 40.0);
  EXPECT_EQ(j["controller"]["kind"], "pid");
  EXPECT_DOUBLE_EQ(j["command_mapping"]["base1_us"].get<double>(), 1300.0);
  EXPECT_DOUBLE_EQ(j["command_mapping"]["authority_us"].get<double>(), 40.0);
}

TEST(TskModelErrors, BadShapeAndUnknownKey) {
  try {
    sim::load_tsk_model_text(
        "[model]\nname = \"x\"\n[[rule]]\nshape = \"triangle\"\npoints_deg = [1, 0]\n", "m.toml");
    FAIL();
  } catch (const bicopter::InputError& e) {
    EXPECT_EQ(e.diagnostics().front().format(),
              "m.toml:5:14: error: rule '': shape triangle needs 3 points_deg");
  }
  try {
    sim::load_tsk_model_text(
        "[[rule]]\nshape = \"triangle\"\npoints_deg = [-1, 0, 1]\nrotor1 = { gain = 2 }\n",
        "m.toml");
    FAIL();
  } catch (const bicopter::InputError& e) {
    EXPECT_EQ(e.diagnostics().front().format(),
              "m.toml:4:19: error: unknown key 'gain' in rotor1 (expected one of: offset_pct, "
              "error_pct_per_deg, rate_pct_per_deg_s, integral_pct_per_deg_s)");
  }
}

}  // namespace
