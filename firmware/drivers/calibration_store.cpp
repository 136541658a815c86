#include "calibration_store.hpp"

#include "link/crc.hpp"
#include "link/wire.hpp"

namespace fw {
namespace {
constexpr std::uint32_t kMagic = 0x4C414342u;  // "BCAL" little-endian
constexpr std::uint16_t kVersion = 1;
}  // namespace

void encode_calibration(const Calibration& c,
                        std::uint8_t (&out)[kCalibrationRecordSize]) noexcept {
  std::uint8_t* p = out;
  p = wire::put_u32(p, kMagic);
  p = wire::put_u16(p, kVersion);
  for (float b : c.gyro_bias_rad_s) p = wire::put_f32(p, b);
  p = wire::put_f32(p, c.level_offset_rad);
  wire::put_u16(p, crc16(out, kCalibrationRecordSize - 2));
}

bool decode_calibration(const std::uint8_t (&in)[kCalibrationRecordSize], Calibration& c) noexcept {
  if (wire::get_u16(in + kCalibrationRecordSize - 2) != crc16(in, kCalibrationRecordSize - 2)) {
    return false;
  }
  if (wire::get_u32(in) != kMagic || wire::get_u16(in + 4) != kVersion) return false;
  Calibration r;
  const std::uint8_t* p = in + 6;
  for (float& b : r.gyro_bias_rad_s) {
    b = wire::get_f32(p);
    p += 4;
  }
  r.level_offset_rad = wire::get_f32(p);
  const float values[4] = {r.gyro_bias_rad_s[0], r.gyro_bias_rad_s[1], r.gyro_bias_rad_s[2],
                           r.level_offset_rad};
  for (float v : values) {
    if (!(v - v == 0.0f)) return false;  // NaN or inf
  }
  c = r;
  return true;
}

bool load_calibration(Storage& s, Calibration& c) noexcept {
  std::uint8_t buf[kCalibrationRecordSize];
  return s.load(buf, sizeof buf) && decode_calibration(buf, c);
}

bool save_calibration(Storage& s, const Calibration& c) noexcept {
  std::uint8_t buf[kCalibrationRecordSize];
  encode_calibration(c, buf);
  return s.save(buf, sizeof buf);
}

}  // namespace fw
