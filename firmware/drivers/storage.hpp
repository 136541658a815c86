// drivers/storage.hpp — a small persistent blob (NVS "Preferences" on the ESP32, RAM on host).
#ifndef FW_DRIVERS_STORAGE_HPP
#define FW_DRIVERS_STORAGE_HPP

#include <cstddef>
#include <cstdint>

namespace fw {

class Storage {
 public:
  /// Reads exactly `size` bytes; false if nothing (or something of another size) is stored.
  virtual bool load(std::uint8_t* data, std::size_t size) noexcept = 0;
  virtual bool save(const std::uint8_t* data, std::size_t size) noexcept = 0;

 protected:
  ~Storage() = default;
};

}  // namespace fw

#endif  // FW_DRIVERS_STORAGE_HPP
