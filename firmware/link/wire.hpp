// link/wire.hpp — little-endian field packing, independent of the host's byte order.
#ifndef FW_LINK_WIRE_HPP
#define FW_LINK_WIRE_HPP

#include <cstdint>
#include <cstring>

namespace fw::wire {

inline std::uint8_t* put_u16(std::uint8_t* p, std::uint16_t v) noexcept {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
  return p + 2;
}
inline std::uint8_t* put_u32(std::uint8_t* p, std::uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
  return p + 4;
}
inline std::uint8_t* put_i16(std::uint8_t* p, std::int16_t v) noexcept {
  return put_u16(p, static_cast<std::uint16_t>(v));
}
inline std::uint8_t* put_f32(std::uint8_t* p, float v) noexcept {
  std::uint32_t u;
  std::memcpy(&u, &v, 4);
  return put_u32(p, u);
}

inline std::uint16_t get_u16(const std::uint8_t* p) noexcept {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
inline std::uint32_t get_u32(const std::uint8_t* p) noexcept {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
inline std::int16_t get_i16(const std::uint8_t* p) noexcept {
  return static_cast<std::int16_t>(get_u16(p));
}
inline float get_f32(const std::uint8_t* p) noexcept {
  const std::uint32_t u = get_u32(p);
  float v;
  std::memcpy(&v, &u, 4);
  return v;
}

/// value / lsb rounded to the nearest integer and saturated to int16 (NaN -> 0).
inline std::int16_t to_fixed16(float value, float lsb) noexcept {
  const float x = value / lsb;
  if (!(x == x)) return 0;
  if (x >= 32767.0f) return 32767;
  if (x <= -32768.0f) return -32768;
  return static_cast<std::int16_t>(x < 0.0f ? x - 0.5f : x + 0.5f);
}

}  // namespace fw::wire

#endif  // FW_LINK_WIRE_HPP
