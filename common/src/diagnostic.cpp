#include "bicopter/diagnostic.hpp"
#include "bicopter/print_diagnostics.hpp"

#include <algorithm>
#include <cstdio>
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

// A reader meets keys in its own order (toml++ tables iterate by name): report them the way
// the user reads the file, by line and column, files in the order they first appear.
void in_file_order(std::vector<Diagnostic>& d) {
  std::vector<std::string> files;
  auto rank = [&files](const std::string& f) {
    return static_cast<std::size_t>(std::find(files.begin(), files.end(), f) - files.begin());
  };
  for (const Diagnostic& x : d)
    if (rank(x.place.file) == files.size()) files.push_back(x.place.file);
  std::stable_sort(d.begin(), d.end(), [&rank](const Diagnostic& a, const Diagnostic& b) {
    const std::size_t fa = rank(a.place.file);
    const std::size_t fb = rank(b.place.file);
    if (fa != fb) return fa < fb;
    if (a.place.line != b.place.line) return a.place.line < b.place.line;
    return a.place.column < b.place.column;
  });
}

std::vector<Diagnostic> capped(std::vector<Diagnostic> d) {
  in_file_order(d);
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
  in_file_order(d);
  if (omitted_ > 0) d.push_back(more_errors(omitted_, first_omitted_));
  return d;
}

void DiagnosticList::throw_if_any() const {
  if (!empty()) throw InputError(all(), 0);
}

void print_diagnostics(const InputError& e) {
  for (const Diagnostic& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.format().c_str());
}

}  // namespace bicopter
