// link/crc.hpp — the two checksums of the link.
//
// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF; check "123456789" -> 0x29B1) guards binary
// frames and stored records; CRC-8/SMBUS (poly 0x07, init 0; check -> 0xF4) guards command
// lines, short enough to type by hand in a terminal when debugging.
#ifndef FW_LINK_CRC_HPP
#define FW_LINK_CRC_HPP

#include <cstddef>
#include <cstdint>

namespace fw {

inline std::uint16_t crc16(const std::uint8_t* data, std::size_t size,
                           std::uint16_t crc = 0xFFFF) noexcept {
  for (std::size_t i = 0; i < size; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (data[i] << 8));
    for (int b = 0; b < 8; ++b) {
      crc = (crc & 0x8000u) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021u)
                            : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

inline std::uint8_t crc8(const char* data, std::size_t size) noexcept {
  std::uint8_t crc = 0;
  for (std::size_t i = 0; i < size; ++i) {
    crc = static_cast<std::uint8_t>(crc ^ static_cast<std::uint8_t>(data[i]));
    for (int b = 0; b < 8; ++b) {
      crc = (crc & 0x80u) ? static_cast<std::uint8_t>((crc << 1) ^ 0x07u)
                          : static_cast<std::uint8_t>(crc << 1);
    }
  }
  return crc;
}

}  // namespace fw

#endif  // FW_LINK_CRC_HPP
