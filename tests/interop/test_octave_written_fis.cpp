// A FIS file written by Octave's fuzzy-logic-toolkit (newfis/addvar/addmf/addrule/writefis, a
// Sugeno system of the paper's shape with the numbers of models/paper_tsk.toml) runs
// unconverted: `bicopter run` with controller.model = "<file>.fis" flies exactly the TOML
// model's trial, and `fis codegen --form firmware` turns it into the firmware's model form
// with the same constants as firmware/core/models/paper_tsk_model.hpp.
#include <gtest/gtest.h>

#include <fstream>

#include "sim/scenario.hpp"
#include "support.hpp"

using namespace interop_test;

namespace {

const std::string kTool = BICOPTER_FIS_EXE;
const std::string kSource = BICOPTER_SOURCE_DIR;

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// Octave's trapmf needs finite corners: the shoulders close beyond the Range, as a MATLAB or
// Octave user writes them.
std::string octave_script(const sim::TskModel& m, const std::string& fis) {
  const double w = m.input_max_deg - m.input_min_deg;
  std::string s =
      "pkg load fuzzy-logic-toolkit;\n"
      "fis = newfis('octave-paper', 'sugeno', 'min', 'max', 'prod', 'sum', 'wtaver');\n"
      "fis = addvar(fis, 'input', 'e', [" +
      num(m.input_min_deg) + " " + num(m.input_max_deg) + "]);\n";
  for (const sim::TskRule& r : m.rules) {
    const tsk::Term<double>& t = r.term;
    std::string params;
    if (t.shape == tsk::Shape::Triangle) {
      params = "'trimf', [" + num(t.a) + " " + num(t.b) + " " + num(t.c) + "]";
    } else if (std::isinf(t.a)) {
      params = "'trapmf', [" + num(m.input_min_deg - 2 * w) + " " + num(m.input_min_deg - w) + " " +
               num(t.c) + " " + num(t.d) + "]";
    } else {
      params = "'trapmf', [" + num(t.a) + " " + num(t.b) + " " + num(m.input_max_deg + w) + " " +
               num(m.input_max_deg + 2 * w) + "]";
    }
    s += "fis = addmf(fis, 'input', 1, '" + r.name + "', " + params + ");\n";
  }
  s += "fis = addvar(fis, 'input', 'de', [-1000 1000]);\n"
       "fis = addvar(fis, 'input', 'ie', [-20 20]);\n";
  for (int j = 0; j < 2; ++j) {
    s += "fis = addvar(fis, 'output', 'rotor" + std::to_string(j + 1) + "', [0 100]);\n";
    for (const sim::TskRule& r : m.rules) {
      const double* k = r.consequent[j];
      s += "fis = addmf(fis, 'output', " + std::to_string(j + 1) + ", '" + r.name +
           "', 'linear', [" + num(k[1]) + " " + num(k[2]) + " " + num(k[3]) + " " + num(k[0]) +
           "]);\n";
    }
  }
  s += "fis = addrule(fis, [";
  for (std::size_t i = 1; i <= m.rules.size(); ++i) {
    const std::string n = std::to_string(i);
    s += n + " 0 0 " + n + " " + n + " 1 1; ";
  }
  return s + "]);\nwritefis(fis, '" + fis + "');\n";
}

// The constant's body: from "inline constexpr" to the closing "};", with the symbol removed.
std::string body(const std::string& header) {
  const auto a = header.find(" = {");
  const auto b = header.find("\n};", a);
  return a == std::string::npos || b == std::string::npos ? "" : header.substr(a, b - a);
}

}  // namespace

TEST(OctaveWrittenFis, RunsUnconvertedInBicopterRunAndInTheFirmwareForm) {
  const std::string dir = temp_dir("octave-fis");
  const std::string fis = dir + "/octave_paper.fis";
  const sim::TskModel paper = sim::load_tsk_model(kSource + "/models/paper_tsk.toml");
  const std::string script = dir + "/write.m";
  std::ofstream(script) << octave_script(paper, fis);
  const Proc oc =
      run(quote(OCTAVE_EXE) + std::string(" --no-gui --quiet --no-init-file ") + quote(script));
  ASSERT_TRUE(std::filesystem::exists(fis)) << "Octave's writefis failed:\n" << oc.err;
  ASSERT_NE(slurp(fis).find("Type='sugeno'"), std::string::npos);

  // The same trial with the TOML model and with Octave's file.
  const std::string scenario = kSource + "/scenarios/step_10.toml";
  const std::string profile = kSource + "/controllers/improved_tsk.toml";  // models/paper_tsk.toml
  const std::string toml_out = dir + "/toml", fis_out = dir + "/fis";
  const Proc a = run(quote(kTool) + " run " + quote(scenario) + " --controller " + quote(profile) +
                     " --no-plots --quiet --out " + quote(toml_out));
  ASSERT_EQ(a.code, 0) << a.err;
  const Proc b = run(quote(kTool) + " run " + quote(scenario) + " --controller " + quote(profile) +
                     " --set " + quote("controller.model=\"" + fis + "\"") +
                     " --no-plots --quiet --out " + quote(fis_out));
  ASSERT_EQ(b.code, 0) << b.err;
  const std::string trace = slurp(fis_out + "/trace.csv");
  EXPECT_GT(trace.size(), 1000u);
  EXPECT_EQ(trace, slurp(toml_out + "/trace.csv"));
  EXPECT_EQ(slurp(fis_out + "/metrics.json"), slurp(toml_out + "/metrics.json"));

  // The firmware's model form from Octave's file: the shipped paper model's constants.
  const std::string header = dir + "/octave_paper_model.hpp";
  const Proc g =
      run(quote(kTool) + " fis codegen " + quote(fis) + " --form firmware --out " + quote(header));
  ASSERT_EQ(g.code, 0) << g.err;
  const std::string shipped = body(slurp(kSource + "/firmware/core/models/paper_tsk_model.hpp"));
  ASSERT_FALSE(shipped.empty());
  EXPECT_EQ(body(slurp(header)), shipped);
}
