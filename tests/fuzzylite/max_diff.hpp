// The largest |ours - fuzzylite| seen, with a description of where, for one failure message
// per test instead of thousands.
#ifndef TSK_TESTS_FUZZYLITE_MAX_DIFF_HPP
#define TSK_TESTS_FUZZYLITE_MAX_DIFF_HPP

#include <cmath>
#include <sstream>
#include <string>

#include "tsk.hpp"

namespace flcheck {

class MaxDiff {
 public:
  /// Records |ours - theirs|; `where` is called only for a new maximum. NaN counts as infinite.
  template <typename Describe>
  void add(double ours, double theirs, Describe where) {
    const double d = std::fabs(ours - theirs);
    const double diff = std::isnan(d) ? HUGE_VAL : d;
    if (count_++ == 0 || diff > max_) {
      max_ = diff;
      std::ostringstream s;
      s.precision(17);
      where(s);
      s << ": ours " << ours << ", fuzzylite " << theirs;
      where_ = s.str();
    }
  }

  double max() const { return max_; }
  long count() const { return count_; }
  const std::string& where() const { return where_; }

 private:
  double max_ = 0;
  long count_ = 0;
  std::string where_;
};

/// A double for RecordProperty (std::to_string would print 1e-15 as 0.000000).
inline std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// "Triangle(a, b, c, d; h height)" with every digit.
inline std::string describe(const tsk::Term<double>& t) {
  std::ostringstream s;
  s.precision(17);
  s << tsk::to_string(t.shape) << '(' << t.a << ", " << t.b << ", " << t.c << ", " << t.d << "; h "
    << t.height << ')';
  return s.str();
}

}  // namespace flcheck

#endif  // TSK_TESTS_FUZZYLITE_MAX_DIFF_HPP
