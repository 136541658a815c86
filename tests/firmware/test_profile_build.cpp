// A firmware build for an exported profile: this file is compiled with BICOPTER_FIRMWARE_PROFILE
// and the directory `bicopter firmware controllers/adaptive_tsk.toml` wrote on the include path,
// as the ESP32 and SIL builds are with BICOPTER_FIRMWARE_PROFILE_DIR, so core/default_model.hpp
// gives the build that profile, and the rig flies its law from power-up without a `set`.
#include <gtest/gtest.h>

#include "rig_harness.hpp"

namespace fw::test {
namespace {

TEST(ProfileBuild, TheBuildFliesTheExportedProfileFromPowerUp) {
  EXPECT_EQ(&kDefaultProfile, &kAdaptiveTskProfile);
  EXPECT_EQ(&kDefaultModel, &kAdaptiveTskProfileModel);
  Rig r;
  ASSERT_TRUE(r.began);
  EXPECT_EQ(r.fc.params().controller, 5.0f);  // ctrl 5: the adaptive TSK
  r.cycle();
  ASSERT_FALSE(r.telemetry.empty());
  EXPECT_EQ(r.telemetry.back().controller, static_cast<std::uint8_t>(ControllerKind::AdaptiveTsk));
}

}  // namespace
}  // namespace fw::test
