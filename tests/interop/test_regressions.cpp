// Inputs found by fuzzing (fuzz/) that once broke a property; kept under data/regressions/.
// Every file must either be rejected with a positioned diagnostic, or read, write back in its
// own format and read again to the same text.
#include <gtest/gtest.h>

#include <filesystem>

#include "bicopter/interop/fis.hpp"
#include "bicopter/interop/fld.hpp"
#include "bicopter/interop/fll.hpp"
#include "support.hpp"

using namespace bicopter::interop;
namespace fs = std::filesystem;

TEST(FuzzRegressions, EveryInputIsRejectedCleanlyOrRoundTrips) {
  const fs::path dir = fs::path(BICOPTER_INTEROP_DATA) / "regressions";
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string path = e.path().string();
    const std::string text = interop_test::slurp(path);
    const std::string ext = e.path().extension().string();
    ++n;
    if (ext == ".fld") {
      auto d = read_fld(text, path, 2);
      if (!d) {
        EXPECT_GT(d.error.place.line, 0) << d.error.format();
      }
      continue;
    }
    const bool fll = ext == ".fll";
    auto m = fll ? read_fll(text, path) : read_fis(text, path);
    if (!m) {
      EXPECT_GT(m.error.place.line, 0) << m.error.format();
      continue;
    }
    auto w = fll ? write_fll(*m.value) : write_fis(*m.value);
    ASSERT_TRUE(w) << path << ": read but not written: " << w.error.format();
    auto again = fll ? read_fll(*w.value, "w") : read_fis(*w.value, "w");
    ASSERT_TRUE(again) << path << ": " << again.error.format();
    auto w2 = fll ? write_fll(*again.value) : write_fis(*again.value);
    ASSERT_TRUE(w2);
    EXPECT_EQ(*w.value, *w2.value) << path;
  }
  EXPECT_GE(n, 1u);
}

// The first crash: a lone carriage return inside the engine name was read but could not be
// written back. A CR not followed by LF is now a diagnostic.
TEST(FuzzRegressions, LoneCarriageReturn) {
  auto m = read_fll("Engine: a\rb\n", "t.fll");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error.format(),
            "t.fll:1:10: error: stray carriage return (line breaks are LF or CR LF)");
  auto ok = read_fll("Engine: a\r\nInputVariable: x\r\n", "t.fll");
  EXPECT_TRUE(ok) << ok.error.format();
  auto end = read_fll("Engine: a\r", "t.fll");
  EXPECT_TRUE(end) << end.error.format();
}

// The second: a FIS variable named ")v" was written to FLL, whose rules split parentheses off
// names. FLL names with parentheses are now rejected by the reader and the writer.
TEST(FuzzRegressions, ParenthesisInName) {
  const std::string path =
      std::string(BICOPTER_INTEROP_DATA) + "/regressions/fis-paren-in-name.fis";
  auto m = read_fis(interop_test::slurp(path), path);
  ASSERT_TRUE(m) << m.error.format();  // a legal FIS name
  auto fll = write_fll(*m.value);
  ASSERT_FALSE(fll);
  EXPECT_EQ(fll.error.message, "cannot write FLL: variable name ')v' is not an FLL name");
  auto r = read_fll("Engine: e\nOutputVariable: (v\n", "t.fll");
  ASSERT_FALSE(r);
  EXPECT_EQ(
      r.error.format(),
      "t.fll:2:17: error: variable name '(v' contains a parenthesis (rules could not name it)");
}

// The third: a FIS engine name with trailing spaces ('all   ') was written to FLL verbatim and
// read back trimmed, so FLL output was not a fixed point. The FLL writer trims free text.
TEST(FuzzRegressions, TrailingSpacesInFreeText) {
  const std::string path =
      std::string(BICOPTER_INTEROP_DATA) + "/regressions/fis-trailing-space-in-name.fis";
  auto m = read_fis(interop_test::slurp(path), path);
  ASSERT_TRUE(m) << m.error.format();
  m.value->description = "   ";
  auto a = write_fll(*m.value);
  ASSERT_TRUE(a) << a.error.format();
  auto back = read_fll(*a.value, "a.fll");
  ASSERT_TRUE(back) << back.error.format();
  auto b = write_fll(*back.value);
  ASSERT_TRUE(b);
  EXPECT_EQ(*a.value, *b.value);
  EXPECT_EQ(a.value->rfind("Engine: all\n", 0), 0u);
}
