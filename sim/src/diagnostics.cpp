#include "sim/diagnostics.hpp"

#include <utility>

namespace sim {

std::string Diagnostic::format() const {
  return place.file + ":" + std::to_string(place.line) + ":" + std::to_string(place.column) +
         ": error: " + message;
}

namespace {
std::string join(const std::vector<Diagnostic>& d) {
  std::string s;
  for (const Diagnostic& x : d) s += (s.empty() ? "" : "\n") + x.format();
  return s;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace sim
