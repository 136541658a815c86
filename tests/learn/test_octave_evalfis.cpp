// The learned models as Octave sees them: GNU Octave's fuzzy-logic-toolkit (0.4.6, Debian
// octave-fuzzy-logic-toolkit) has no ANFIS training, only readfis/evalfis, so the check is the
// other half: a model `bicopter learn` wrote as .fis, read and evaluated by Octave at every
// recorded sample, gives the learner's own outputs (samples.csv) within 1e-9 duty-%, for a
// triangle and a Gaussian grid on e and de with e, de, ie consequents. Where the two could
// differ (docs/learn.md): the toolkit fires every rule (no 1e-6 threshold) and merges equal
// consequent values under AggMethod max; the writer sets AggMethod 'sum' and the learned
// consequents are distinct, so neither shows here.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_bicopter.hpp"
#include "scratch_dir.hpp"

namespace {

const std::string kOctave = OCTAVE_EXE;
const std::string kTrace = std::string(LEARN_DATA_DIR) + "/paper_tsk_track_10.csv";

struct Case {
  const char* name;
  const char* args;
};

const Case kCases[] = {
    {"triangles", "--inputs e,de,ie --terms 5,3"},
    {"gaussians", "--inputs e,de,ie --terms 4,3 --shape gaussian"},
};

using OctaveEvalfis = ScratchDir;

TEST_F(OctaveEvalfis, LearnedFisFilesEvaluateAsTheLearnerPredicts) {
  ASSERT_FALSE(kOctave.empty()) << "octave not found: install octave-fuzzy-logic-toolkit";
  std::string script = "pkg load fuzzy-logic-toolkit;\n";
  for (const Case& c : kCases) {
    const std::string dir = path(c.name);
    const Result r = run("learn " + kTrace + " " + c.args + " --out " + dir + ".toml --model " +
                         dir + ".fis --report " + dir + " --no-plots --quiet");
    ASSERT_EQ(r.code, 0) << c.name << ": " << r.output;
    // Columns of samples.csv: e, de, ie are 4–6, the learned commands 9 and 10.
    script += "fis = readfis('" + dir + ".fis');\nd = dlmread('" + dir +
              "/samples.csv', ',', 1, 0);\ny = evalfis(d(:, 4:6), fis);\n"
              "printf('RESULT " +
              c.name +
              " %d %.17g %.17g\\n', rows(d), max(abs(y(:, 1) - d(:, 9))), "
              "max(abs(y(:, 2) - d(:, 10))));\n";
  }
  put(path("check.m"), script);
  FILE* p = popen(
      (kOctave + " --no-gui --quiet --no-init-file " + path("check.m") + " 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  pclose(p);
  for (const Case& c : kCases) {
    const std::size_t at = out.find(std::string("RESULT ") + c.name + " ");
    ASSERT_NE(at, std::string::npos) << "Octave did not evaluate " << c.name << ":\n" << out;
    std::istringstream in(out.substr(at + 8 + std::string(c.name).size()));
    long rows = 0;
    double d1 = 1.0, d2 = 1.0;
    in >> rows >> d1 >> d2;
    EXPECT_EQ(rows, 451) << c.name;  // every row of the trace
    EXPECT_LE(d1, 1e-9) << c.name;
    EXPECT_LE(d2, 1e-9) << c.name;
    std::printf("  %s: %ld samples, max |Octave evalfis - learner| %.3g, %.3g duty-%%\n", c.name,
                rows, d1, d2);
  }
}

}  // namespace
