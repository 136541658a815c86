// ScenarioFiles: a scenario's files read once, loaded again with other overrides, gives what
// load_scenario() gives, errors included; later loads read no file of it again.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "bicopter/diagnostic.hpp"
#include "sim/scenario.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kSource = BICOPTER_SOURCE_DIR;

struct Case {
  const char* name;
  std::string scenario;
  std::vector<std::string> profiles;
  std::string bench;
  std::vector<std::string> overrides;
};

// What a load produces, or the first diagnostic of its error.
std::string outcome(const std::function<sim::Scenario()>& load) {
  try {
    const sim::Scenario s = load();
    std::string places;
    for (const auto* map : {&s.places, &s.model_places}) {
      for (const auto& [key, at] : *map)
        places += key + "@" + at.file + ":" + std::to_string(at.line) + ":" +
                  std::to_string(at.column) + ";";
    }
    return sim::resolved_config(s.config).dump() + "|" + s.model_file + "|" + s.model.name +
           std::to_string(s.model.inputs.size()) + "|" + s.bench.name + "|" + places;
  } catch (const bicopter::InputError& e) {
    return "error: " + e.diagnostics().front().format();
  }
}

TEST(ScenarioFiles, LoadsWhatLoadScenarioLoads) {
  const std::string track = kSource + "/scenarios/track_10.toml";
  const std::string pid = kSource + "/controllers/pid.toml";
  const std::string paper = kSource + "/controllers/paper_tsk.toml";
  const std::string bench = kSource + "/benches/reference.toml";
  const Case cases[] = {
      {"plain TSK scenario", track, {}, "", {}},
      {"PID profile and gains", track, {pid}, "", {"controller.pid.kp_us_per_deg=7.25"}},
      {"TSK profile on a bench file", track, {paper}, bench, {"loop.duration_s=3.0"}},
      {"another model by override",
       track,
       {},
       "",
       {"controller.model=" + kSource + "/models/paper_tsk.toml"}},
      {"Monte Carlo scenario", kSource + "/scenarios/mc_track_10.toml", {pid}, "", {}},
      {"out-of-range override", track, {pid}, "", {"controller.pid.kp_us_per_deg=-1.0"}},
      {"unknown key", track, {}, "", {"controller.pid.kq=1.0"}},
  };
  for (const Case& c : cases) {
    const sim::ScenarioFiles files(c.scenario, c.profiles, c.bench);
    const std::string expected =
        outcome([&] { return sim::load_scenario(c.scenario, c.overrides, c.profiles, c.bench); });
    EXPECT_EQ(outcome([&] { return files.load(c.overrides); }), expected) << c.name;
    // Loaded again after a load with other overrides: nothing of the first one stays.
    EXPECT_EQ(outcome([&] { return files.load({"loop.duration_s=2.0"}); }), outcome([&] {
                return sim::load_scenario(c.scenario, {"loop.duration_s=2.0"}, c.profiles, c.bench);
              }))
        << c.name;
    EXPECT_EQ(outcome([&] { return files.load(c.overrides); }), expected) << c.name;
  }
}

TEST(ScenarioFiles, ReadsItsFilesOnce) {
  const fs::path dir = fs::temp_directory_path() /
                       ("bicopter_scenario_files_" +
                        std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  const std::string scenario = (dir / "s.toml").string();
  const std::string profile = (dir / "p.toml").string();
  std::ofstream(scenario) << "name = \"once\"\n[loop]\nduration_s = 4.0\n";
  std::ofstream(profile) << "[controller]\nkind = \"pid\"\n[controller.pid]\nkp_us_per_deg = 3.0\n";
  const sim::ScenarioFiles files(scenario, {profile});
  std::ofstream(scenario) << "name = \"changed\"\n[loop]\nduration_s = 6.0\n";
  fs::remove(profile);
  const sim::Scenario s = files.load({"controller.pid.ki_us_per_deg_s=2.0"});
  EXPECT_EQ(s.config.name, "once");
  EXPECT_EQ(s.config.loop.duration_s, 4.0);
  EXPECT_EQ(s.config.controller.pid.kp_us_per_deg, 3.0);
  EXPECT_EQ(s.config.controller.pid.ki_us_per_deg_s, 2.0);
  fs::remove_all(dir);
}

TEST(ScenarioFiles, AFileItCannotReadIsTheSameError) {
  const std::string missing = kSource + "/scenarios/no_such_scenario.toml";
  std::string direct, cached;
  try {
    sim::load_scenario(missing);
  } catch (const bicopter::InputError& e) {
    direct = e.diagnostics().front().format();
  }
  try {
    sim::ScenarioFiles files(missing);
  } catch (const bicopter::InputError& e) {
    cached = e.diagnostics().front().format();
  }
  EXPECT_NE(direct, "");
  EXPECT_EQ(cached, direct);
}

}  // namespace
