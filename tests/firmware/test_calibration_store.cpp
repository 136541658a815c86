// Persistent calibration record: round trip, and refusal of anything damaged.
#include <gtest/gtest.h>

#include <cmath>

#include "drivers/calibration_store.hpp"
#include "sim_hw/fakes.hpp"

namespace fw {
namespace {

Calibration sample() {
  Calibration c;
  c.gyro_bias_rad_s[0] = 0.01f;
  c.gyro_bias_rad_s[1] = -0.02f;
  c.gyro_bias_rad_s[2] = 0.003f;
  c.level_offset_rad = 0.05f;
  return c;
}

TEST(CalibrationStore, RoundTrips) {
  sim::MemoryStorage s;
  ASSERT_TRUE(save_calibration(s, sample()));
  EXPECT_EQ(s.bytes().size(), kCalibrationRecordSize);
  Calibration c;
  ASSERT_TRUE(load_calibration(s, c));
  EXPECT_EQ(c.gyro_bias_rad_s[1], -0.02f);
  EXPECT_EQ(c.level_offset_rad, 0.05f);
}

TEST(CalibrationStore, RefusesEmptyTruncatedOrCorruptRecords) {
  sim::MemoryStorage s;
  Calibration c;
  EXPECT_FALSE(load_calibration(s, c));  // nothing stored
  ASSERT_TRUE(save_calibration(s, sample()));
  for (std::size_t i = 0; i < kCalibrationRecordSize; ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      sim::MemoryStorage t;
      t.bytes() = s.bytes();
      t.bytes()[i] = static_cast<std::uint8_t>(t.bytes()[i] ^ (1u << bit));
      Calibration d;
      EXPECT_FALSE(load_calibration(t, d)) << "byte " << i << " bit " << bit;
      EXPECT_EQ(d.level_offset_rad, 0.0f);  // untouched
    }
  }
  s.bytes().pop_back();
  EXPECT_FALSE(load_calibration(s, c));
}

TEST(CalibrationStore, RefusesNonFiniteValuesEvenWithAGoodCrc) {
  Calibration bad = sample();
  bad.level_offset_rad = std::nanf("");
  std::uint8_t rec[kCalibrationRecordSize];
  encode_calibration(bad, rec);
  Calibration c;
  EXPECT_FALSE(decode_calibration(rec, c));
}

}  // namespace
}  // namespace fw
