// A system with the paper's shape, for tests, benchmarks and the cross-compile check.
//
// One input e on [-30, 30] degrees; 15 terms VLN..VLP (two open-shoulder trapezoids at the
// ends, 13 triangles denser near zero, neighbours crossing at 0.5); two outputs u1, u2, each the
// weighted average of 15 linear rules a_i e + b_i, u1 slopes going from positive to negative
// and u2 the other way, as the paper describes. The numbers are illustrative, not the paper's
// design (that lives in models/): they only give the inference something realistic to chew on.
#ifndef TSK_TESTS_PAPER_SHAPED_HPP
#define TSK_TESTS_PAPER_SHAPED_HPP

#include <cstddef>

#include "tsk.hpp"

namespace paper_shaped {

constexpr std::size_t kTerms = 15;
constexpr std::size_t kOutputs = 2;
constexpr double kRangeDeg = 30.0;

// Term peaks in degrees; the first and last are the shoulders' inner corners.
constexpr double kPeaks[kTerms] = {-10.0, -6.0, -3.0, -1.5, -1.0, -0.5, -0.25, 0.0,
                                   0.25,  0.5,  1.0,  1.5,  3.0,  6.0,  10.0};
constexpr const char* kNames[kTerms] = {"VLN", "LN", "MLN", "MN", "MSN", "SN", "VSN", "Z",
                                        "VSP", "SP", "MSP", "MP", "MLP", "LP", "VLP"};

// Consequent of rule i for output o: slope (duty-% per degree) and offset (duty-%).
constexpr double slope(std::size_t i, std::size_t o) {
  const double s = 2.0 - 4.0 * static_cast<double>(i) / (kTerms - 1);  // +2 .. -2
  return o == 0 ? s : -0.9 * s;
}
constexpr double offset(std::size_t i, std::size_t o) {
  return o == 0 ? 50.0 + 1.5 * kPeaks[i] : 48.0 - 1.4 * kPeaks[i];
}

// The numbers above in T, computed at compile time: a float build does no double arithmetic
// (on a single-precision FPU that would pull in software double helpers).
template <typename T>
struct Table {
  T peak[kTerms];
  T slope[kTerms][kOutputs];
  T offset[kTerms][kOutputs];
};

template <typename T>
constexpr Table<T> make_table() {
  Table<T> t{};
  for (std::size_t i = 0; i < kTerms; ++i) {
    t.peak[i] = static_cast<T>(kPeaks[i]);
    for (std::size_t o = 0; o < kOutputs; ++o) {
      t.slope[i][o] = static_cast<T>(slope(i, o));
      t.offset[i][o] = static_cast<T>(offset(i, o));
    }
  }
  return t;
}

template <typename T>
inline constexpr Table<T> kTable = make_table<T>();

template <typename T>
constexpr tsk::Term<T> term(std::size_t i) {
  const T* p = kTable<T>.peak;
  if (i == 0) return tsk::left_shoulder(p[0], p[1]);
  if (i == kTerms - 1) return tsk::right_shoulder(p[kTerms - 2], p[kTerms - 1]);
  return tsk::triangle(p[i - 1], p[i], p[i + 1]);
}

template <typename T>
using Fast = tsk::PartitionEngine<T, kTerms, kOutputs>;
template <typename T>
using General = tsk::Engine<T, 1, kOutputs, kTerms, kTerms>;

template <typename T>
constexpr tsk::Status build(Fast<T>& e) {
  e.set_input({static_cast<T>(-kRangeDeg), static_cast<T>(kRangeDeg), false});
  for (std::size_t o = 0; o < kOutputs; ++o) e.add_output();
  for (std::size_t i = 0; i < kTerms; ++i) {
    const tsk::Index t = e.add_term(term<T>(i));
    for (std::size_t o = 0; o < kOutputs; ++o) {
      e.set_linear(t, static_cast<tsk::Index>(o), kTable<T>.slope[i][o], kTable<T>.offset[i][o]);
    }
  }
  return e.validate();
}

template <typename T>
constexpr tsk::Status build(General<T>& e) {
  const tsk::Index x = e.add_input({static_cast<T>(-kRangeDeg), static_cast<T>(kRangeDeg), false});
  for (std::size_t o = 0; o < kOutputs; ++o) e.add_output();
  for (std::size_t i = 0; i < kTerms; ++i) {
    const tsk::Index t = e.add_term(x, term<T>(i));
    const tsk::Index r = e.add_rule();
    e.add_condition(r, t);
    for (std::size_t o = 0; o < kOutputs; ++o) {
      e.set_linear(r, static_cast<tsk::Index>(o), {kTable<T>.slope[i][o]}, kTable<T>.offset[i][o]);
    }
  }
  return e.validate();
}

/// The fast engine, built and validated at compile time where T allows it (tsk::q16_16 always;
/// float and double with a standard library whose classification functions are constexpr):
/// `constexpr Fast<T> e = make_fast<T>();` puts the whole engine in read-only memory.
template <typename T>
constexpr Fast<T> make_fast() {
  Fast<T> e{};
  build(e);
  return e;
}

}  // namespace paper_shaped

#endif  // TSK_TESTS_PAPER_SHAPED_HPP
