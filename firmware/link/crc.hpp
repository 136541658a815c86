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
  // In unsigned arithmetic throughout: the shifts promote to int otherwise.
  unsigned reg = crc;
  for (std::size_t i = 0; i < size; ++i) {
    reg ^= static_cast<unsigned>(data[i]) << 8u;
    for (int b = 0; b < 8; ++b)
      reg = ((reg & 0x8000u) != 0u ? (reg << 1u) ^ 0x1021u : reg << 1u) & 0xFFFFu;
  }
  return static_cast<std::uint16_t>(reg);
}

inline std::uint8_t crc8(const char* data, std::size_t size) noexcept {
  unsigned reg = 0u;
  for (std::size_t i = 0; i < size; ++i) {
    reg ^= static_cast<unsigned char>(data[i]);
    for (int b = 0; b < 8; ++b)
      reg = ((reg & 0x80u) != 0u ? (reg << 1u) ^ 0x07u : reg << 1u) & 0xFFu;
  }
  return static_cast<std::uint8_t>(reg);
}

}  // namespace fw

#endif  // FW_LINK_CRC_HPP
