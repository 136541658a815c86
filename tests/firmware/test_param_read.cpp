// `get NAME`: the firmware answers with the value it holds (a parameter frame, then the ack),
// through the same table `set` is checked against.
#include <gtest/gtest.h>

#include <cstring>

#include "rig_harness.hpp"

namespace fw {
namespace {

using test::Rig;

std::size_t row_of(const char* name) {
  std::size_t count = 0;
  const ParamInfo* table = param_table(count);
  for (std::size_t i = 0; i < count; ++i)
    if (std::strcmp(table[i].name, name) == 0) return i;
  return count;
}

TEST(ParamRead, GetParamReadsEveryRowOfTheTable) {
  Params p;
  p.kd = 4.25f;
  std::size_t count = 0;
  const ParamInfo* table = param_table(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t index = 99;
    float value = -1.0f;
    ASSERT_EQ(get_param(p, table[i].name, index, value), Result::Ok) << table[i].name;
    EXPECT_EQ(index, i);
    EXPECT_EQ(value, p.*(table[i].field));
  }
  std::size_t index = 99;
  float value = -1.0f;
  EXPECT_EQ(get_param(p, "kq", index, value), Result::UnknownParam);
  EXPECT_EQ(index, 99u);
  EXPECT_EQ(value, -1.0f);
}

TEST(ParamRead, TheFirmwareAnswersWithTheValueItHolds) {
  Rig r;
  r.send("get kp");
  ASSERT_EQ(r.params.size(), 1u);
  EXPECT_EQ(r.params[0].index, row_of("kp"));
  EXPECT_EQ(r.params[0].value, Params{}.kp);
  ASSERT_EQ(r.acks.size(), 1u);
  EXPECT_EQ(r.acks[0].command, static_cast<std::uint8_t>(CommandCode::Get));
  EXPECT_EQ(r.acks[0].result, 0);
}

TEST(ParamRead, AfterAWriteItReadsTheNewValueAndAfterARefusalTheOldOne) {
  Rig r;
  r.send("set kd 4.375");
  r.send("get kd");
  r.send("set kd 500");  // out of range: refused
  r.send("get kd");
  ASSERT_EQ(r.params.size(), 2u);
  EXPECT_EQ(r.params[0].value, 4.375f);
  EXPECT_EQ(r.params[1].value, 4.375f);
  EXPECT_EQ(r.fc.params().kd, 4.375f);
}

TEST(ParamRead, UnknownNamesAndBadLinesGetNoValue) {
  struct Case {
    const char* body;
    std::uint8_t result;
  } cases[] = {
      {"get kq", static_cast<std::uint8_t>(Result::UnknownParam)},
      {"get", 100 + static_cast<std::uint8_t>(ParseError::BadArguments)},
      {"get kp kd", 100 + static_cast<std::uint8_t>(ParseError::BadArguments)},
      {"get a_name_longer_than_24_chars",
       100 + static_cast<std::uint8_t>(ParseError::BadArguments)},
  };
  for (const Case& c : cases) {
    Rig r;
    r.send(c.body);
    EXPECT_TRUE(r.params.empty()) << c.body;
    ASSERT_EQ(r.acks.size(), 1u) << c.body;
    EXPECT_EQ(r.acks[0].result, c.result) << c.body;
  }
}

TEST(ParamCodec, RoundTripsTheValueBitForBit) {
  ParamValue p;
  p.index = 6;
  p.value = 0.1f;
  std::uint8_t bytes[kParamFrameSize];
  ASSERT_EQ(encode_param(p, bytes), 11u);
  FrameDecoder d;
  for (std::uint8_t b : bytes) d.feed(b);
  Frame f;
  ASSERT_TRUE(d.take(f));
  ParamValue u;
  ASSERT_TRUE(decode_param(f, u));
  EXPECT_EQ(u.index, 6);
  EXPECT_EQ(u.value, 0.1f);
  Telemetry t;
  EXPECT_FALSE(decode_telemetry(f, t));
}

}  // namespace
}  // namespace fw
