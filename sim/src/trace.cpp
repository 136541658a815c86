#include "sim/trace.hpp"

namespace sim {

void Trace::reserve(std::size_t n) {
  for_each_column(*this, [n](auto& v) { v.reserve(n); });
}

void Trace::clear() noexcept {
  for_each_column(*this, [](auto& v) { v.clear(); });
}

}  // namespace sim
