// fuzz_common.hpp — properties every fuzz target checks on inputs a reader accepts.
#ifndef BICOPTER_FUZZ_COMMON_HPP
#define BICOPTER_FUZZ_COMMON_HPP

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bicopter/interop/codegen.hpp"
#include "bicopter/interop/evaluate.hpp"
#include "bicopter/interop/fis.hpp"
#include "bicopter/interop/fll.hpp"

namespace fuzz {

[[noreturn]] inline void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "property violated: %s\n%s\n", what, detail.c_str());
  std::abort();
}

// A diagnostic always has a message and, for reader errors, a position.
inline void check_diagnostic(const bicopter::Diagnostic& d) {
  if (d.message.empty()) fail("empty diagnostic", d.format());
  if (d.place.line <= 0 && d.message.find("cannot") == std::string::npos)
    fail("no line", d.format());
}

// Writers and readers agree, and the model evaluates without crashing.
/// `source` is the format the model was read from: writing it back must succeed.
inline void check_model(const bicopter::interop::Model& m, bicopter::interop::Format source) {
  using namespace bicopter::interop;
  auto fll = write_fll(m);
  if (!fll && source == Format::Fll) fail("FLL read but cannot be written", fll.error.format());
  if (fll) {
    auto again = read_fll(*fll.value, "w.fll");
    if (!again) fail("written FLL does not read back", again.error.format() + "\n" + *fll.value);
    auto fll2 = write_fll(*again.value);
    if (!fll2 || *fll2.value != *fll.value) fail("FLL round trip is not a fixed point", *fll.value);
  }
  auto fis = write_fis(m);
  if (!fis && source == Format::Fis) fail("FIS read but cannot be written", fis.error.format());
  if (fis) {
    auto again = read_fis(*fis.value, "w.fis");
    if (!again) fail("written FIS does not read back", again.error.format() + "\n" + *fis.value);
    auto fis2 = write_fis(*again.value);
    if (!fis2 || *fis2.value != *fis.value) fail("FIS round trip is not a fixed point", *fis.value);
  }
  CodegenOptions c;
  (void)generate_header(m, c);
  auto ev = Evaluator::create(m);
  if (!ev) return;
  std::vector<double> x(m.inputs.size());
  for (int k = 0; k < 5; ++k) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& in = m.inputs[i];
      const double lo = std::isfinite(in.min) ? in.min : -10.0;
      const double hi = std::isfinite(in.max) ? in.max : 10.0;
      x[i] = k == 4 ? std::nan("") : lo + (hi - lo) * k / 3.0;
    }
    (void)ev.value->evaluate(x);
  }
}

}  // namespace fuzz

#endif  // BICOPTER_FUZZ_COMMON_HPP
