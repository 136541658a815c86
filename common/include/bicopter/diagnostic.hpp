// bicopter/diagnostic.hpp — bad input reported as `file:line:col: error: message`, the one
// diagnostic type of every reader (scenarios, profiles, models, designs, tuning specs, paper
// results, FLL, FIS, FLD). Commands print each one on stderr and exit with code 2.
#ifndef BICOPTER_DIAGNOSTIC_HPP
#define BICOPTER_DIAGNOSTIC_HPP

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace bicopter {

/// At most this many diagnostics are reported for one input; the rest are counted.
inline constexpr std::size_t kMaxDiagnostics = 100;

/// Where an input error is: a file (or "--set N" for a command-line override), 1-based line and
/// column. A line or column of 0 means "not known" and is left out of the message.
struct SourcePlace {
  std::string file;
  long line = 1;
  long column = 1;
};

struct Diagnostic {
  SourcePlace place;
  std::string message;
  /// "file:line:col: error: message" ("<input>" for an unnamed input).
  std::string format() const;
};

/// Thrown by the readers when the user's input is wrong (never for internal faults). The
/// diagnostics are put in file order (by line and column; files in the order they first appear).
/// Of more than kMaxDiagnostics diagnostics the first kMaxDiagnostics are kept, followed by one
/// at the first left-out place: "N more errors not shown".
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const noexcept { return diagnostics_; }

 private:
  friend class DiagnosticList;
  InputError(std::vector<Diagnostic> capped, int);
  std::vector<Diagnostic> diagnostics_;
};

/// Collects a reader's diagnostics: keeps the first kMaxDiagnostics and only counts the rest,
/// so a file with a million errors costs neither a million messages nor their memory.
class DiagnosticList {
 public:
  /// False once kMaxDiagnostics are kept: a caller can then skip composing the message.
  bool has_room() const noexcept { return kept_.size() < kMaxDiagnostics; }
  void add(SourcePlace place, std::string message);
  bool empty() const noexcept { return kept_.empty(); }
  /// The kept diagnostics in file order, and one "N more errors not shown" for the rest.
  std::vector<Diagnostic> all() const;
  void throw_if_any() const;

 private:
  std::vector<Diagnostic> kept_;
  std::size_t omitted_ = 0;
  SourcePlace first_omitted_;
};

}  // namespace bicopter

#endif  // BICOPTER_DIAGNOSTIC_HPP
