// Controller profiles: TOML files of [controller...] tables applied over a scenario, before
// --set overrides; anything else in them is an error at its file:line:col.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bicopter/diagnostic.hpp"
#include "sim/scenario.hpp"

namespace {

namespace fs = std::filesystem;

class Profiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("bicopter_profiles_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "sub");
    write("scenario.toml", "name = \"p\"\n[controller]\nkind = \"tsk\"\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(Profiles, ProfileSetsTheControllerAndOverridesComeLast) {
  const std::string pid = write("pid.toml",
                                "[controller]\nkind = \"pid\"\n[controller.pid]\n"
                                "kp_us_per_deg = 4.5\nki_us_per_deg_s = 1.5\n");
  const sim::Scenario s =
      sim::load_scenario(path("scenario.toml"), {"controller.pid.ki_us_per_deg_s=2.5"}, {pid});
  EXPECT_EQ(s.config.controller.kind, sim::ControllerKind::Pid);
  EXPECT_DOUBLE_EQ(s.config.controller.pid.kp_us_per_deg, 4.5);
  EXPECT_DOUBLE_EQ(s.config.controller.pid.ki_us_per_deg_s, 2.5);
  EXPECT_EQ(s.config.name, "p");
}

TEST_F(Profiles, RelativeModelIsRelativeToTheProfile) {
  fs::copy_file(fs::path(BICOPTER_SOURCE_DIR) / "models" / "initial_tsk.toml",
                dir_ / "sub" / "m.toml");
  const std::string profile = write("sub/tsk.toml", "[controller]\nmodel = \"m.toml\"\n");
  const sim::Scenario s = sim::load_scenario(path("scenario.toml"), {}, {profile});
  EXPECT_EQ(fs::path(s.model_file), dir_ / "sub" / "m.toml");
  EXPECT_EQ(s.model.inputs.at(0).terms.size(), 15U);
}

TEST_F(Profiles, NonControllerKeysAreRejectedWithTheirPlace) {
  const std::string bad =
      write("bad.toml", "[controller]\nkind = \"pid\"\n\n[plant]\narm_m = 0.3\n");
  try {
    sim::load_scenario(path("scenario.toml"), {}, {bad});
    FAIL() << "expected InputError";
  } catch (const bicopter::InputError& e) {
    EXPECT_EQ(e.diagnostics().front().format(),
              bad +
                  ":4:1: error: a controller profile sets only [controller...] tables, not "
                  "'plant'");
  }
}

TEST_F(Profiles, UnknownControllerKeyAndMissingFile) {
  const std::string bad = write("typo.toml", "[controller.pid]\nkp = 3\n");
  try {
    sim::load_scenario(path("scenario.toml"), {}, {bad});
    FAIL() << "expected InputError";
  } catch (const bicopter::InputError& e) {
    EXPECT_EQ(e.diagnostics().front().format(),
              bad + ":2:6: error: unknown key 'controller.pid.kp'");
  }
  try {
    sim::load_scenario(path("scenario.toml"), {}, {path("missing.toml")});
    FAIL() << "expected InputError";
  } catch (const bicopter::InputError& e) {
    EXPECT_EQ(e.diagnostics().front().format(),
              path("missing.toml") +
                  ":1:1: error: cannot open controller profile: No such file or directory");
  }
}

}  // namespace
