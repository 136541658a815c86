// models/paper_tsk.toml exported by `bicopter fis convert` to FLL and FIS, evaluated by the real
// fuzzylite CLI and by Octave's evalfis, against the simulator's engine on the TOML model.
//
// The grid lies inside every Range (Octave rejects points outside) and covers the error range
// with rate and integral values in the consequents. fuzzylite drops rules of degree <= 1e-6 and
// the simulator's engine does not: a dropped rule moves a value by at most ~1e-6 of the
// consequents' spread, far below the tolerance on this grid. Tolerance 1e-9 duty-%: both tools
// print 12+ significant digits of values up to ~200.
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>

#include "bicopter/interop/model.hpp"
#include "sim/fuzzy_model.hpp"
#include "sim/scenario.hpp"
#include "support.hpp"

using namespace interop_test;

namespace {

const std::string kTool = BICOPTER_FIS_EXE;
const std::string kModel = std::string(BICOPTER_SOURCE_DIR) + "/models/paper_tsk.toml";

std::vector<std::vector<double>> grid() {
  std::vector<std::vector<double>> rows;
  for (int k = 0; k < 81; ++k) {
    const double e = -29.9 + 59.8 * k / 80.0;
    for (const double de : {-55.0, 3.25}) {
      for (const double ie : {-19.5, 7.0}) rows.push_back({e, de, ie});
    }
  }
  return rows;
}

// The simulator's engine on the TOML model (what `bicopter run` flies).
std::vector<std::vector<double>> engine_values(const std::vector<std::vector<double>>& rows) {
  sim::TskEngine engine;
  sim::Issues issues;
  const sim::TskModel m = sim::load_tsk_model(kModel);
  EXPECT_TRUE(sim::build_tsk_engine(sim::to_fuzzy_model(m), engine, issues));
  std::vector<std::vector<double>> out;
  for (const auto& r : rows) {
    double y[2] = {0, 0};
    EXPECT_EQ(engine.evaluate(r.data(), y), tsk::Status::Ok);
    out.push_back({y[0], y[1]});
  }
  return out;
}

double max_diff(const std::vector<std::vector<double>>& a, const std::vector<double>& flat) {
  double d = 0;
  EXPECT_EQ(flat.size(), 2 * a.size());
  for (std::size_t i = 0; i < a.size() && 2 * i + 1 < flat.size(); ++i) {
    for (std::size_t j = 0; j < 2; ++j) d = std::max(d, std::fabs(a[i][j] - flat[2 * i + j]));
  }
  return d;
}

}  // namespace

TEST(PaperModelExport, FuzzyliteAndOctaveEvaluateItAsTheEngineDoes) {
  const std::string dir = temp_dir("paper-export");
  const std::string fll = dir + "/paper_tsk.fll", fis = dir + "/paper_tsk.fis";
  for (const std::string& out : {fll, fis}) {
    const Proc c = run(quote(kTool) + " fis convert " + quote(kModel) + " " + quote(out));
    ASSERT_EQ(c.code, 0) << c.err;
  }
  const auto rows = grid();
  const auto ours = engine_values(rows);

  // fuzzylite on the FLL export.
  const std::string inputs = dir + "/inputs.fld";
  {
    std::ofstream f(inputs);
    char buf[96];
    for (const auto& r : rows) {
      std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", r[0], r[1], r[2]);
      f << buf;
    }
  }
  const Proc fl = run(quote(FUZZYLITE_EXE) + std::string(" -i ") + quote(fll) + " -of fld -d " +
                      quote(inputs) + " -decimals 12");
  ASSERT_EQ(fl.code, 0) << "fuzzylite CLI failed: " << fl.err;
  const Table t = parse_table(fl.out);
  ASSERT_EQ(t.header, (std::vector<std::string>{"e", "de", "ie", "rotor1", "rotor2"}));
  std::vector<double> theirs;
  for (const auto& r : t.rows) {
    ASSERT_EQ(r.size(), 5u);
    theirs.push_back(r[3]);
    theirs.push_back(r[4]);
  }
  const double d_fuzzylite = max_diff(ours, theirs);

  // Octave's readfis + evalfis on the FIS export, in one process.
  std::string script = "pkg load fuzzy-logic-toolkit;\nfis = readfis('" + fis + "');\nx = [";
  char buf[96];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g;", r[0], r[1], r[2]);
    script += buf;
  }
  script += "];\ny = evalfis(x, fis);\nprintf('%.17g\\n', y.');\n";
  const std::string m = dir + "/run.m";
  std::ofstream(m) << script;
  const Proc oc =
      run(quote(OCTAVE_EXE) + std::string(" --no-gui --quiet --no-init-file ") + quote(m));
  std::vector<double> octave;
  {
    std::istringstream in(oc.out);
    std::string line;
    while (std::getline(in, line)) octave.push_back(std::strtod(line.c_str(), nullptr));
  }
  ASSERT_EQ(octave.size(), 2 * rows.size()) << "Octave failed:\n" << oc.err;
  const double d_octave = max_diff(ours, octave);

  EXPECT_LE(d_fuzzylite, 1e-9);
  EXPECT_LE(d_octave, 1e-9);
  std::cout << "  paper_tsk: " << 2 * rows.size() << " values, max |diff| vs the engine: "
            << "fuzzylite " << d_fuzzylite << ", Octave " << d_octave << " duty-%\n";
}
