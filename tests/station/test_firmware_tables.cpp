// The page's controller list is the firmware's table (fw::kControllerNames), and that table
// holds every law the firmware's `ctrl` parameter selects and every simulator controller kind
// the firmware flies, under the simulator's own name: a law added on either side and not to
// the table fails here.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "core/controller_kind.hpp"
#include "core/params.hpp"
#include "sim/config.hpp"
#include "station/firmware_tables.hpp"

namespace {

TEST(FirmwareTables, ThePageGetsEveryLawTheCtrlParameterSelects) {
  const nlohmann::json list = nlohmann::json::parse(bicopter::station::controllers_json());
  const fw::ParamInfo* ctrl = fw::find_param("ctrl");
  ASSERT_NE(ctrl, nullptr);
  ASSERT_EQ(ctrl->min, 0.0f);
  const auto kinds = static_cast<std::size_t>(ctrl->max) + 1;
  ASSERT_EQ(list.size(), kinds);
  for (std::size_t i = 0; i < kinds; ++i) {
    EXPECT_EQ(list[i]["ctrl"].get<std::size_t>(), i);
    EXPECT_EQ(list[i]["name"].get<std::string>(), fw::kControllerNames[i].name);
    EXPECT_FALSE(list[i]["label"].get<std::string>().empty()) << i;
  }
  std::set<std::string> labels;
  for (const auto& c : list) labels.insert(c["label"].get<std::string>());
  for (const char* expected : {"TSK", "PID", "state feedback", "Mamdani", "two-input TSK",
                               "adaptive TSK", "state-feedback TSK"})
    EXPECT_EQ(labels.count(expected), 1u) << expected;
}

TEST(FirmwareTables, EverySimulatorKindTheFirmwareFliesIsInTheTable) {
  // sim::ControllerKind's values, in its order; the LQR flies as the state-feedback law.
  const sim::ControllerKind all[] = {
      sim::ControllerKind::Tsk,           sim::ControllerKind::Pid,
      sim::ControllerKind::Mamdani,       sim::ControllerKind::Lqr,
      sim::ControllerKind::StateFeedback, sim::ControllerKind::AdaptiveTsk,
      sim::ControllerKind::Tsk2,          sim::ControllerKind::PdcTsk};
  std::set<std::string> sim_names;
  for (const sim::ControllerKind k : all) {
    const std::string name = sim::to_string(k);
    sim_names.insert(name);
    if (k == sim::ControllerKind::Lqr) continue;
    EXPECT_NE(fw::find_controller(name.c_str()), nullptr) << name;
  }
  EXPECT_EQ(fw::find_controller("lqr"), nullptr);
  for (const fw::ControllerName& c : fw::kControllerNames)
    EXPECT_EQ(sim_names.count(c.name), 1u) << c.name << " is no simulator controller kind";
}

}  // namespace
