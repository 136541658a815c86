#include "bicopter/diagnostic.hpp"

#include <utility>

namespace bicopter {

std::string Diagnostic::format() const {
  std::string s = place.file.empty() ? std::string("<input>") : place.file;
  if (place.line > 0) {
    s += ":" + std::to_string(place.line);
    if (place.column > 0) s += ":" + std::to_string(place.column);
  }
  return s + ": error: " + message;
}

namespace {

Diagnostic more_errors(std::size_t n, SourcePlace at) {
  return {std::move(at), std::to_string(n) + " more error" + (n == 1 ? "" : "s") +
                             " not shown (the first " + std::to_string(kMaxDiagnostics) + " are)"};
}

std::vector<Diagnostic> capped(std::vector<Diagnostic> d) {
  if (d.size() <= kMaxDiagnostics + 1) return d;  // a summary line would replace just one
  const std::size_t more = d.size() - kMaxDiagnostics;
  const SourcePlace at = d[kMaxDiagnostics].place;
  d.resize(kMaxDiagnostics);
  d.push_back(more_errors(more, at));
  return d;
}

std::string join(const std::vector<Diagnostic>& d) {
  std::string s;
  for (const Diagnostic& x : d) s += (s.empty() ? "" : "\n") + x.format();
  return s;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : InputError(capped(std::move(diagnostics)), 0) {}

InputError::InputError(std::vector<Diagnostic> diagnostics, int)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

void DiagnosticList::add(SourcePlace place, std::string message) {
  if (has_room()) {
    kept_.push_back({std::move(place), std::move(message)});
  } else if (omitted_++ == 0) {
    first_omitted_ = std::move(place);
  }
}

std::vector<Diagnostic> DiagnosticList::all() const {
  std::vector<Diagnostic> d = kept_;
  if (omitted_ > 0) d.push_back(more_errors(omitted_, first_omitted_));
  return d;
}

}  // namespace bicopter
