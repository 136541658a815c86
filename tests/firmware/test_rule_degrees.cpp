// The rule-degrees frame: its codec, and the flight computer sending the TSK law's firing
// degrees after every telemetry frame while the TSK law is selected.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rig_harness.hpp"

namespace fw {
namespace {

using test::Rig;

Frame decoded(const std::uint8_t* bytes, std::size_t size) {
  FrameDecoder d;
  Frame f;
  for (std::size_t i = 0; i < size; ++i) d.feed(bytes[i]);
  EXPECT_TRUE(d.take(f));
  return f;
}

TEST(RuleDegreesCodec, RoundTripsAtOneIn255) {
  RuleDegrees r;
  r.seq = 4711;
  r.count = 15;
  for (std::size_t i = 0; i < kMaxRules; ++i) r.degree[i] = static_cast<float>(i) / 14.0f;
  std::uint8_t bytes[kRuleDegreesFrameSize];
  ASSERT_EQ(encode_rule_degrees(r, bytes), 24u);
  RuleDegrees u;
  ASSERT_TRUE(decode_rule_degrees(decoded(bytes, sizeof bytes), u));
  EXPECT_EQ(u.seq, 4711);
  EXPECT_EQ(u.count, 15);
  for (std::size_t i = 0; i < kMaxRules; ++i)
    EXPECT_NEAR(u.degree[i], r.degree[i], 0.5f / 255 + 1e-6f);
  EXPECT_EQ(u.degree[0], 0.0f);
  EXPECT_EQ(u.degree[14], 1.0f);
}

TEST(RuleDegreesCodec, ClampsOutOfRangeAndNanAndZeroesUnusedRules) {
  RuleDegrees r;
  r.count = 4;
  const float in[4] = {-0.5f, 1.5f, std::numeric_limits<float>::quiet_NaN(), 0.5f};
  for (int i = 0; i < 4; ++i) r.degree[i] = in[i];
  r.degree[5] = 0.9f;  // beyond count: not sent
  std::uint8_t bytes[kRuleDegreesFrameSize];
  encode_rule_degrees(r, bytes);
  RuleDegrees u;
  ASSERT_TRUE(decode_rule_degrees(decoded(bytes, sizeof bytes), u));
  const float want[6] = {0.0f, 1.0f, 0.0f, 128.0f / 255, 0.0f, 0.0f};
  EXPECT_EQ(u.count, 4);
  for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(u.degree[i], want[i]) << i;
}

TEST(RuleDegreesCodec, RefusesOtherTypesAndACountAboveItsCapacity) {
  RuleDegrees r;
  r.count = 3;
  std::uint8_t bytes[kRuleDegreesFrameSize];
  encode_rule_degrees(r, bytes);
  Frame f = decoded(bytes, sizeof bytes);
  Ack a;
  EXPECT_FALSE(decode_ack(f, a));
  f.payload[2] = kMaxRules + 1;
  RuleDegrees u;
  EXPECT_FALSE(decode_rule_degrees(f, u));
}

// The paper's partition has peaks ..., 1.5, 3, ... deg: at e = +2 deg rule 11 fires 2/3 and
// rule 12 1/3, nothing else.
TEST(RuleDegrees, TheFirmwareSendsTheLawsDegreesEveryCycle) {
  Rig r;
  r.theta_deg = -2.0;  // reference 0 (disarmed: held at 0), so e = +2
  r.cycles(20);
  ASSERT_EQ(r.degrees.size(), r.telemetry.size());
  const RuleDegrees& d = r.degrees.back();
  EXPECT_EQ(d.seq, r.telemetry.back().seq);
  ASSERT_EQ(d.count, kTskTerms);
  const float e = r.telemetry.back().ref_deg - r.telemetry.back().theta_deg;
  ASSERT_NEAR(e, 2.0f, 0.02f);
  float sum = 0.0f;
  for (std::size_t i = 0; i < kTskTerms; ++i) {
    sum += d.degree[i];
    if (i != 11 && i != 12) {
      EXPECT_EQ(d.degree[i], 0.0f) << "rule " << i;
    }
  }
  EXPECT_NEAR(d.degree[11], (3.0f - e) / 1.5f, 1.5f / 255);
  EXPECT_NEAR(d.degree[12], (e - 1.5f) / 1.5f, 1.5f / 255);
  EXPECT_NEAR(sum, 1.0f, 2.0f / 255);  // a partition of unity
}

TEST(RuleDegrees, BeyondTheRangeTheShoulderFiresAlone) {
  Rig r;
  r.theta_deg = 20.0;  // e = -20, past the first peak (-10)
  r.cycles(20);
  const RuleDegrees& d = r.degrees.back();
  EXPECT_EQ(d.degree[0], 1.0f);
  for (std::size_t i = 1; i < kTskTerms; ++i) EXPECT_EQ(d.degree[i], 0.0f) << "rule " << i;
}

TEST(RuleDegrees, NoneWhileThePidFlies) {
  Rig r;
  r.send("set ctrl 1");
  ASSERT_EQ(r.last_ack_result(), Result::Ok);
  r.degrees.clear();
  r.cycles(10);
  EXPECT_EQ(r.telemetry.size(), 10u);
  EXPECT_TRUE(r.degrees.empty());
}

}  // namespace
}  // namespace fw
