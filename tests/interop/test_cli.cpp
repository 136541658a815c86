// The bicopter program's fis commands: exit codes, diagnostics on stderr, nothing on stdout on
// error, convert, codegen and surface.
#include <gtest/gtest.h>

#include <filesystem>

#include "support.hpp"

namespace fs = std::filesystem;
using namespace interop_test;

namespace {
const std::string kTool = BICOPTER_FIS_EXE;
const std::string kData = BICOPTER_INTEROP_DATA;
}  // namespace

TEST(Cli, EvalPrintsFldWithNineDecimals) {
  const std::string dir = temp_dir("cli-eval");
  { std::ofstream(dir + "/in.fld") << "error\n4\n-45\n\n0\n"; }
  const Proc r = run(quote(kTool) + " fis eval " + quote(kData + "/demo.fll") + " --data " +
                     quote(dir + "/in.fld"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out,
            "error u1 u2\n4.000000000 0.615000000 0.360000000\n"
            "-45.000000000 nan nan\n\n0.000000000 0.500000000 0.500000000\n");
  EXPECT_EQ(r.err, "");
}

TEST(Cli, MalformedFilesExitWith2AndNoOutput) {
  const std::string dir = temp_dir("cli-err");
  { std::ofstream(dir + "/bad.fll") << "Engine: e\nInputVariable: x\n  term: A Triangle 0 1\n"; }
  const Proc r = run(quote(kTool) + " fis eval " + quote(dir + "/bad.fll") + " --values 10");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, dir +
                       "/bad.fll:3:23: error: Triangle takes 3 parameters (and an optional "
                       "height), found 2\n");
  { std::ofstream(dir + "/in.fld") << "error\n1\nfoo\n"; }
  const Proc f = run(quote(kTool) + " fis eval " + quote(kData + "/demo.fll") + " --data " +
                     quote(dir + "/in.fld"));
  EXPECT_EQ(f.code, 2);
  EXPECT_EQ(f.out, "");  // no partial output: row 1 was fine, nothing printed
  EXPECT_EQ(f.err, dir + "/in.fld:3:1: error: invalid number 'foo'\n");
  const Proc missing = run(quote(kTool) + " fis eval " + quote(dir + "/nope.fll"));
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("nope.fll: error: cannot open file"), std::string::npos);
  // Binary garbage.
  {
    std::ofstream(dir + "/garbage.fis", std::ios::binary) << std::string(
        "\x7f"
        "ELF\x02\x01\x01\0\0",
        9);
  }
  const Proc g = run(quote(kTool) + " fis convert " + quote(dir + "/garbage.fis") + " " +
                     quote(dir + "/out.fll"));
  EXPECT_EQ(g.code, 2);
  EXPECT_NE(g.err.find("garbage.fis:1:1: error: binary data"), std::string::npos) << g.err;
  EXPECT_FALSE(fs::exists(dir + "/out.fll"));  // no partial file
}

TEST(Cli, UnsupportedFeatureIsNamed) {
  const std::string ex =
      std::string(FUZZYLITE_EXAMPLES_DIR) + "/takagi-sugeno/octave/sugeno_tip_calculator.fll";
  const Proc r = run(quote(kTool) + " fis eval " + quote(ex));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("sugeno_tip_calculator.fll:49:16: error: unsupported feature: conjunction "
                       "'EinsteinProduct'"),
            std::string::npos)
      << r.err;
}

TEST(Cli, ConvertRoundTripsBetweenFllAndFis) {
  const std::string dir = temp_dir("cli-convert");
  ASSERT_EQ(
      run(quote(kTool) + " fis convert " + quote(kData + "/rig.fll") + " " + quote(dir + "/a.fis"))
          .code,
      0);
  ASSERT_EQ(
      run(quote(kTool) + " fis convert " + quote(dir + "/a.fis") + " " + quote(dir + "/b.fll"))
          .code,
      0);
  ASSERT_EQ(
      run(quote(kTool) + " fis convert " + quote(dir + "/b.fll") + " " + quote(dir + "/c.fis"))
          .code,
      0);
  EXPECT_EQ(slurp(dir + "/a.fis"), slurp(dir + "/c.fis"));
  const Proc a = run(quote(kTool) + " fis eval " + quote(kData + "/rig.fll") + " --data " +
                     quote(kData + "/rig_inputs.fld") + " --decimals 17");
  const Proc b = run(quote(kTool) + " fis eval " + quote(dir + "/b.fll") + " --data " +
                     quote(kData + "/rig_inputs.fld") + " --decimals 17");
  ASSERT_EQ(a.code, 0);
  EXPECT_EQ(a.out, b.out);
  // A model FIS cannot express is refused, and nothing is written.
  const Proc bad = run(quote(kTool) + " fis convert " + quote(kData + "/features.fll") + " " +
                       quote(dir + "/f.fis"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("cannot write FIS"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/f.fis"));
}

TEST(Cli, CodegenWritesAHeader) {
  const std::string dir = temp_dir("cli-codegen");
  const Proc r = run(quote(kTool) + " fis codegen " + quote(kData + "/rig.fis") + " --out " +
                     quote(dir + "/rig.hpp") + " --namespace my_rig");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string h = slurp(dir + "/rig.hpp");
  EXPECT_NE(h.find("namespace my_rig {"), std::string::npos);
  EXPECT_NE(h.find("using Engine = tsk::Engine<double, 2, 2, 8, 6>;"), std::string::npos);
  EXPECT_NE(h.find("e.set_firing_threshold(1e-06);"), std::string::npos);
}

TEST(Cli, SurfaceWritesPngAndSvg) {
  const std::string dir = temp_dir("cli-surface");
  const Proc r = run(quote(kTool) + " fis surface " + quote(kData + "/rig.fll") + " --out " +
                     quote(dir) + " --resolution 25");
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  for (const char* f : {"u.png", "u.svg", "v.png", "v.svg"}) {
    ASSERT_TRUE(fs::exists(dir + "/" + f)) << f;
    EXPECT_GT(fs::file_size(dir + "/" + f), 1000u) << f;
  }
  EXPECT_EQ(slurp(dir + "/u.png").substr(1, 3), "PNG");
  EXPECT_NE(slurp(dir + "/u.svg").find("<svg"), std::string::npos);
  const Proc one = run(quote(kTool) + " fis surface " + quote(kData + "/demo.fll") + " --out " +
                       quote(dir + "/demo"));
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_TRUE(fs::exists(dir + "/demo/u1.png"));
}
