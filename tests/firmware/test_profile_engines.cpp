// A profile's engines built by the compiler (fw::kDefaultEngines) are the ones built at run
// time from the same models, and a cycle configured with them flies bit for bit as one that
// builds its own; a model that does not build gives the same status either way.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>

#include "core/control_cycle.hpp"
#include "core/default_model.hpp"

namespace {

using fw::ControllerKind;

std::uint32_t bits(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The profile through a volatile pointer, so that build_engines() runs at run time.
fw::ProfileEngines built_at_run_time(const fw::FirmwareProfile& p) {
  const fw::FirmwareProfile* volatile at = &p;
  return fw::build_engines(*at);
}

TEST(ProfileEngines, CompilerBuiltAreTheRunTimeBuilt) {
  const fw::ProfileEngines run_time = built_at_run_time(fw::kDefaultProfile);
  const fw::ProfileEngines& compiled = fw::kDefaultEngines;
  ASSERT_EQ(compiled.tsk_status, tsk::Status::Ok);
  ASSERT_EQ(compiled.tsk2_status, tsk::Status::Ok);
  EXPECT_EQ(run_time.tsk_status, compiled.tsk_status);
  EXPECT_EQ(run_time.tsk2_status, compiled.tsk2_status);
  int compared = 0;
  for (float e = -60.0f; e <= 60.0f; e += 0.37f) {
    float a[fw::kTskOutputs] = {}, b[fw::kTskOutputs] = {};
    EXPECT_EQ(compiled.tsk.evaluate(e, a), run_time.tsk.evaluate(e, b));
    for (std::size_t o = 0; o < fw::kTskOutputs; ++o) EXPECT_EQ(bits(a[o]), bits(b[o])) << e;
    for (float rate = -300.0f; rate <= 300.0f; rate += 23.0f) {
      const float x[3] = {e, rate, 0.5f * e};
      float c[control::kRotors] = {}, d[control::kRotors] = {};
      EXPECT_EQ(compiled.tsk2.evaluate(x, c), run_time.tsk2.evaluate(x, d));
      for (int j = 0; j < control::kRotors; ++j) EXPECT_EQ(bits(c[j]), bits(d[j])) << e;
      ++compared;
    }
  }
  EXPECT_GT(compared, 8000);
}

// The bar swinging through ±40° with a restarted move: each law's duties, pulses and flags.
TEST(ProfileEngines, CycleFliesTheBuiltEnginesAsItsOwn) {
  const fw::ProfileEngines& e = fw::kDefaultEngines;
  for (const ControllerKind kind :
       {ControllerKind::Tsk, ControllerKind::AdaptiveTsk, ControllerKind::Tsk2}) {
    fw::ControlCycle own, given;
    fw::ProfileEngines own_engines;  // built at run time, by the cycle
    ASSERT_EQ(own.configure(*fw::kDefaultProfile.tsk, own_engines.tsk), tsk::Status::Ok);
    ASSERT_EQ(own.configure_tsk2(*fw::kDefaultProfile.tsk2, {}, own_engines.tsk2), tsk::Status::Ok);
    given.configure(e.tsk, fw::tsk_settings<float>(*fw::kDefaultProfile.tsk));
    given.configure_tsk2(e.tsk2, {});
    own.select(kind);
    given.select(kind);
    ASSERT_TRUE(own.controller_valid() && given.controller_valid());
    for (int k = 0; k < 2000; ++k) {
      if (k % 85 == 0) {
        own.start_move(-0.17f, 0.17f, 1.7f);
        given.start_move(-0.17f, 0.17f, 1.7f);
      }
      const float th = 0.7f * static_cast<float>(k % 200 - 100) / 100.0f;
      fw::ImuSample s;
      s.accel_m_s2[0] = 9.81f * th;
      s.accel_m_s2[2] = 9.81f * (1.0f - 0.5f * th * th);
      s.gyro_rad_s[1] = 0.01f * static_cast<float>(k % 37 - 18);
      const fw::CycleOutput a = own.run(s, 0.02f);
      const fw::CycleOutput b = given.run(s, 0.02f);
      for (int j = 0; j < 2; ++j) {
        ASSERT_EQ(bits(a.command.duty_pct[j]), bits(b.command.duty_pct[j])) << k;
        ASSERT_EQ(bits(a.command.raw_duty_pct[j]), bits(b.command.raw_duty_pct[j])) << k;
        ASSERT_EQ(bits(a.pulse_us[j]), bits(b.pulse_us[j])) << k;
      }
      ASSERT_EQ(a.command.status, b.command.status) << k;
      ASSERT_EQ(a.command.saturated, b.command.saturated) << k;
    }
  }
}

// The cycle holds no copy of an engine: it reads the one it was given (kDefaultEngines lie in
// flash on the target), so its static RAM is its laws' state, not their tables.
TEST(ProfileEngines, TheCycleReadsTheEnginesInPlace) {
  static_assert(sizeof(fw::ControlCycle::TskLaw) < sizeof(fw::TskEngine) / 8,
                "the TSK law holds its engine by reference");
  static_assert(sizeof(fw::ControlCycle::Tsk2Law) < sizeof(control::Tsk2Engine<float>) / 8,
                "the two-input TSK law holds its engine by reference");
  fw::ControlCycle cycle;
  EXPECT_EQ(cycle.tsk_law().engine().get(), nullptr);
  EXPECT_EQ(cycle.tsk2_law().engine().get(), nullptr);
  const fw::ProfileEngines& e = fw::kDefaultEngines;
  cycle.configure(e.tsk, fw::tsk_settings<float>(*fw::kDefaultProfile.tsk));
  cycle.configure_tsk2(e.tsk2, {});
  EXPECT_EQ(cycle.tsk_law().engine().get(), &e.tsk);
  EXPECT_EQ(cycle.tsk2_law().engine().get(), &e.tsk2);
}

// Before an engine is given, each TSK law is what an empty engine made it: invalid (so it
// cannot arm), status NotValidated and the fallback flagged, zero raw duties.
TEST(ProfileEngines, WithoutAnEngineATskLawIsInvalidAndFallsBack) {
  const fw::ProfileEngines none{};  // engines never built: what the cycle held before
  for (const ControllerKind kind :
       {ControllerKind::Tsk, ControllerKind::AdaptiveTsk, ControllerKind::Tsk2}) {
    fw::ControlCycle without, empty;
    empty.configure(none.tsk, {});
    empty.configure_tsk2(none.tsk2, {});
    without.select(kind);
    empty.select(kind);
    EXPECT_FALSE(without.controller_valid()) << static_cast<int>(kind);
    fw::ImuSample s;
    s.accel_m_s2[2] = 9.81f;
    s.gyro_rad_s[1] = 0.05f;
    without.hold(0.1f);
    empty.hold(0.1f);
    for (int k = 0; k < 5; ++k) {
      const fw::CycleOutput a = without.run(s, 0.02f);
      const fw::CycleOutput b = empty.run(s, 0.02f);
      EXPECT_EQ(a.command.status, static_cast<std::uint8_t>(tsk::Status::NotValidated));
      EXPECT_TRUE(a.command.fallback);
      EXPECT_EQ(a.command.status, b.command.status);
      for (int j = 0; j < 2; ++j) {
        EXPECT_EQ(bits(a.command.duty_pct[j]), bits(b.command.duty_pct[j])) << k;
        EXPECT_EQ(bits(a.command.raw_duty_pct[j]), bits(b.command.raw_duty_pct[j])) << k;
        EXPECT_EQ(bits(a.pulse_us[j]), bits(b.pulse_us[j])) << k;
      }
    }
  }
}

// A model that does not build: build_engines() reports what the cycle's own build reports.
TEST(ProfileEngines, FailedBuildsKeepTheirStatus) {
  fw::TskModel no_range = *fw::kDefaultProfile.tsk;
  no_range.range_deg = 0.0f;
  fw::TskModel unordered = *fw::kDefaultProfile.tsk;
  unordered.peak_deg[3] = unordered.peak_deg[5];  // the peaks no longer ascend
  control::Tsk2Model<float> bad_tsk2 = *fw::kDefaultProfile.tsk2;
  bad_tsk2.error[1].c = bad_tsk2.error[1].a - 1.0f;  // a triangle's breakpoints out of order
  const struct {
    const char* what;
    fw::FirmwareProfile profile;
    bool tsk_fails, tsk2_fails;
  } cases[] = {
      {"no input range", {&no_range, fw::kDefaultProfile.tsk2, nullptr, 0}, true, false},
      {"peaks out of order", {&unordered, fw::kDefaultProfile.tsk2, nullptr, 0}, true, false},
      {"a two-input term out of order",
       {fw::kDefaultProfile.tsk, &bad_tsk2, nullptr, 0},
       false,
       true},
  };
  for (const auto& c : cases) {
    const fw::ProfileEngines e = built_at_run_time(c.profile);
    fw::ControlCycle own;
    fw::ProfileEngines own_engines;
    EXPECT_EQ(e.tsk_status, own.configure(*c.profile.tsk, own_engines.tsk)) << c.what;
    EXPECT_EQ(e.tsk2_status, own.configure_tsk2(*c.profile.tsk2, {}, own_engines.tsk2)) << c.what;
    EXPECT_EQ(e.tsk_status != tsk::Status::Ok, c.tsk_fails) << c.what;
    EXPECT_EQ(e.tsk2_status != tsk::Status::Ok, c.tsk2_fails) << c.what;
    EXPECT_EQ(e.tsk.valid(), !c.tsk_fails) << c.what;
    EXPECT_EQ(e.tsk2.valid(), !c.tsk2_fails) << c.what;
  }
}

// The same in a constant expression: a profile that does not build still compiles, and the
// firmware starts with its status, as it did when it built the engines at start-up.
constexpr fw::TskModel without_range() {
  fw::TskModel m = *fw::kDefaultProfile.tsk;
  m.range_deg = 0.0f;
  return m;
}
constexpr control::Tsk2Model<float> unordered_tsk2() {
  control::Tsk2Model<float> m = *fw::kDefaultProfile.tsk2;
  m.error[1].c = m.error[1].a - 1.0f;
  return m;
}
constexpr fw::TskModel kWithoutRange = without_range();
constexpr control::Tsk2Model<float> kUnorderedTsk2 = unordered_tsk2();
constexpr fw::ProfileEngines kFailed =
    fw::build_engines({&kWithoutRange, &kUnorderedTsk2, nullptr, 0});
static_assert(kFailed.tsk_status == tsk::Status::InvalidParameter && !kFailed.tsk.valid());
static_assert(kFailed.tsk2_status != tsk::Status::Ok && !kFailed.tsk2.valid());

TEST(ProfileEngines, FailedCompilerBuildsAreTheRunTimeOnes) {
  const fw::ProfileEngines e = built_at_run_time({&kWithoutRange, &kUnorderedTsk2, nullptr, 0});
  EXPECT_EQ(e.tsk_status, kFailed.tsk_status);
  EXPECT_EQ(e.tsk2_status, kFailed.tsk2_status);
}

}  // namespace
