// drivers/calibration_store.hpp — gyro bias and level offset, kept across power cycles.
//
// Stored as a fixed little-endian record with a magic, a version and a CRC-16, so an erased,
// truncated or older record is refused (and the firmware falls back to zero calibration,
// reported in telemetry) instead of being half-applied.
#ifndef FW_DRIVERS_CALIBRATION_STORE_HPP
#define FW_DRIVERS_CALIBRATION_STORE_HPP

#include <cstddef>
#include <cstdint>

#include "drivers/storage.hpp"

namespace fw {

struct Calibration {
  float gyro_bias_rad_s[3] = {0.0f, 0.0f, 0.0f};
  float level_offset_rad = 0.0f;
};

constexpr std::size_t kCalibrationRecordSize = 4 + 2 + 4 * 4 + 2;

/// Encodes/decodes the record (exposed for tests); decode returns false on any mismatch.
void encode_calibration(const Calibration& c, std::uint8_t (&out)[kCalibrationRecordSize]) noexcept;
bool decode_calibration(const std::uint8_t (&in)[kCalibrationRecordSize], Calibration& c) noexcept;

bool load_calibration(Storage& s, Calibration& c) noexcept;
bool save_calibration(Storage& s, const Calibration& c) noexcept;

}  // namespace fw

#endif  // FW_DRIVERS_CALIBRATION_STORE_HPP
