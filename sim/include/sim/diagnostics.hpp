// sim/diagnostics.hpp — bad input reported as `file:line:col: error: ...` (exit code 2).
#ifndef SIM_DIAGNOSTICS_HPP
#define SIM_DIAGNOSTICS_HPP

#include <stdexcept>
#include <string>
#include <vector>

namespace sim {

struct SourcePlace {
  std::string file;
  long line = 1;
  long column = 1;
};

struct Diagnostic {
  SourcePlace place;
  std::string message;
  std::string format() const;  ///< "file:line:col: error: message"
};

/// Thrown by the loaders when the user's input is wrong (never for internal faults).
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const noexcept { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace sim

#endif  // SIM_DIAGNOSTICS_HPP
