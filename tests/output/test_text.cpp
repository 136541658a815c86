// Names and paths made safe for a path component, a gnuplot string and a generated comment.
#include <gtest/gtest.h>

#include "bicopter/output/gnuplot.hpp"
#include "bicopter/output/location.hpp"
#include "bicopter/output/text.hpp"

namespace out = bicopter::output;

namespace {

TEST(SafeComponent, NamesFromContentStayOneComponentInsideTheirParent) {
  const struct {
    std::string in, want;
  } cases[] = {
      {"track_10", "track_10"},
      {"step-10.v2", "step-10.v2"},
      {"../../victim", "_._.._victim"},
      {"..", "_."},
      {".", "_"},
      {"/abs/path", "_abs_path"},
      {"", "_"},
      {std::string("a\0b", 3), "a_b"},
      {"a\nb", "a_b"},
      {"';touch X;'", "__touch_X__"},
      {std::string(300, 'x'), std::string(100, 'x')},
  };
  for (const auto& c : cases) EXPECT_EQ(out::safe_component(c.in), c.want) << c.in;
}

TEST(GnuplotString, IsSingleQuotedOnOneLine) {
  EXPECT_EQ(out::gnuplot_string("track 10"), "'track 10'");
  EXPECT_EQ(out::gnuplot_string("it's"), "'it\u2019s'");
  EXPECT_EQ(out::gnuplot_string("'; !touch X; '"), "'\u2019; !touch X; \u2019'");
  EXPECT_EQ(out::gnuplot_string("`touch X`"), "'`touch X`'");
  EXPECT_EQ(out::gnuplot_string("a\n!touch X\n"), "'a !touch X '");
  EXPECT_EQ(out::gnuplot_string("@macro \"q\""), "'@macro \"q\"'");
}

TEST(OneLine, NothingEndsOrSplicesTheCommentLine) {
  EXPECT_EQ(out::one_line("models/rig.fll"), "models/rig.fll");
  EXPECT_EQ(out::one_line("a\n#error injected"), "a\\n#error injected");
  EXPECT_EQ(out::one_line("ends with \\"), "ends with \\\\");
  EXPECT_EQ(out::one_line("cr\rtab\tesc\x1b"), "cr\\rtab\\tesc\\x1b");
  EXPECT_EQ(out::one_line("0.5 °"), "0.5 °");
}

}  // namespace
