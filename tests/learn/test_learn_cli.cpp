// `bicopter learn`: learns the law of a recorded flight (a trace of the paper's controller, a
// rig telemetry log with an identification manoeuvre in it), writes a profile that flies, refines
// it in closed loop, and reports bad input at file:line:col with exit code 2, writing nothing.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "run_bicopter.hpp"
#include "scratch_dir.hpp"
#include "telemetry_csv.hpp"

namespace {

const std::string kData = LEARN_DATA_DIR;
const std::string kSource = BICOPTER_SOURCE_DIR;
const std::string kTrace = kData + "/paper_tsk_track_10.csv";

// The number after `label` in the command's summary line.
double figure(const std::string& out, const std::string& label) {
  const std::size_t at = out.find(label);
  return at == std::string::npos ? std::nan("")
                                 : std::strtod(out.c_str() + at + label.size(), nullptr);
}

using LearnCli = ScratchDir;

TEST_F(LearnCli, LearnsThePaperControllersLawFromItsTrace) {
  const Result r = run("learn " + kTrace + " --inputs e,de,ie --terms 7 --out " + path("p.toml") +
                       " --model " + path("m.fis") + " --report " + path("report") + " --no-plots");
  ASSERT_EQ(r.code, 0) << r.output;
  // The paper's law is a 15-term TSK in e with e, ė, ∫e consequents; over the trace's small
  // errors 7 learned terms reproduce it to the trace's 9 significant digits.
  EXPECT_LE(figure(r.output, "validation "), 1e-6) << r.output;
  const std::string profile = read(path("p.toml"));
  EXPECT_NE(profile.find("kind = \"tsk\"\nmodel = \"m.fis\""), std::string::npos) << profile;
  EXPECT_NE(profile.find("# command:  bicopter learn "), std::string::npos);
  EXPECT_EQ(entries("report"), (std::vector<std::string>{".bicopter-output", "history.csv",
                                                         "plots.gp", "samples.csv"}));
  const Result flown = run("run " + kSource + "/scenarios/step_10.toml --controller " +
                           path("p.toml") + " --no-plots --quiet --out " + path("flight"));
  EXPECT_EQ(flown.code, 0) << flown.output;
}

// A rig log (written by the telemetry writer itself) whose commands are a known law plus an
// identification excitation: the learner takes the law (u1 − excitation, u2 + excitation).
TEST_F(LearnCli, LearnsTheLawUnderAnIdentificationManoeuvreFromARigLog) {
  {
    bicopter::TelemetryCsv csv(path("rig.csv"));
    for (int k = 0; k < 600; ++k) {
      fw::Telemetry t{};
      t.time_ms = static_cast<std::uint32_t>(20 * k);
      t.seq = static_cast<std::uint16_t>(k);
      t.state = 1;  // armed
      t.ref_deg = 5.0f;
      t.theta_deg = static_cast<float>(5.0 + 4.0 * std::sin(0.05 * k));
      const double e = static_cast<double>(t.ref_deg) - static_cast<double>(t.theta_deg);
      t.excitation_pct = static_cast<float>(k % 7 < 3 ? 4.0 : -4.0);
      t.u1_pct = static_cast<float>(50.0 + 3.0 * e + static_cast<double>(t.excitation_pct));
      t.u2_pct = static_cast<float>(50.0 - 3.2 * e - static_cast<double>(t.excitation_pct));
      csv.row(0.02 * k, t);
    }
    csv.commit();
  }
  const Result r = run("learn " + path("rig.csv") + " --inputs e --terms 3 --out " +
                       path("p.toml") + " --model " + path("m.fll") + " --quiet");
  ASSERT_EQ(r.code, 0) << r.output;
  const Result loud = run("learn " + path("rig.csv") + " --inputs e --terms 3 --out " +
                          path("p.toml") + " --model " + path("m.fll"));
  // The log keeps angles and commands to 0.01: the law comes back to that precision (an RMSE
  // of 0.009 %); with the excitation left in, the RMSE would be 4 %.
  EXPECT_LE(figure(loud.output, "validation "), 0.02) << loud.output;
}

TEST_F(LearnCli, RefinesInClosedLoopOnATuningSpecsCost) {
  const Result r = run("learn " + kTrace + " --inputs e,de,ie --terms 3 --out " + path("p.toml") +
                       " --model " + path("m.fll") + " --closed-loop " + kSource +
                       "/tests/tune/data/short.toml" + " --max-evals 8 --threads 1");
  ASSERT_EQ(r.code, 0) << r.output;
  const double start = figure(r.output, "closed loop: cost ");
  const double best = figure(r.output, start > 0 ? " -> " : "?");
  EXPECT_TRUE(std::isfinite(start) && std::isfinite(best)) << r.output;
  EXPECT_LE(best, start);
  EXPECT_NE(read(path("p.toml")).find("# closed loop: "), std::string::npos);
}

struct BadInput {
  const char* name;
  std::string args;       ///< after the recording
  std::string recording;  ///< "" = the trace fixture; else written to bad.csv
  std::string expected;   ///< in the message
};

std::string trace_with(long line, const std::string& replacement) {
  std::ifstream in(kTrace);
  std::string text, l;
  for (long n = 1; std::getline(in, l); ++n) text += (n == line ? replacement : l) + "\n";
  return text;
}

std::string trace_head(int lines) {
  std::ifstream in(kTrace);
  std::string text, l;
  for (int n = 0; n < lines && std::getline(in, l); ++n) text += l + "\n";
  return text;
}

TEST_F(LearnCli, BadInputIsReportedWhereItIsAndWritesNothing) {
  const BadInput cases[] = {
      {"inputs", "--inputs de", "", "--inputs: error: 'de': the inputs are e, e,de or e,de,ie"},
      {"terms per input", "--inputs e --terms 5,3", "", "--terms: error: '5,3': one term count"},
      {"term count", "--terms 1", "", "--terms: error: '1': a term count is a whole number"},
      {"too many rules", "--inputs e,de --terms 6,6", "",
       "makes 36 rules; the TSK controller holds at most 31"},
      {"model format", "--model-ext txt", "", "the model file is .fll or .fis"},
      {"malformed number", "", trace_with(5, "0.08,-10,-0.11,abc,72.5,1,2,0"),
       "bad.csv:5:16: error: malformed duty1_pct 'abc'"},
      {"neither kind", "", "a,b\n1,2\n", "bad.csv:1:1: error: neither a trace.csv"},
      {"missing column", "", "t_s,duty1_pct\n0,1\n",
       "bad.csv:1:1: error: missing column 'error_est_deg'"},
      {"too few samples", "--terms 7", trace_head(20), "training samples; a 7-term model needs"},
      {"no such file", "", "-", "cannot open the recording"},
  };
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.name);
    put(path("p.toml"), "mine");
    std::string recording = kTrace;
    if (c.recording == "-") {
      recording = path("missing.csv");
    } else if (!c.recording.empty()) {
      recording = path("bad.csv");
      put(recording, c.recording);
    }
    std::string args = c.args;
    std::string model = path("m.fll");
    if (args == "--model-ext txt") args.clear(), model = path("m.txt");
    const Result r = run("learn " + recording + " " + args + " --out " + path("p.toml") +
                         " --model " + model + " --quiet");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
    EXPECT_EQ(read(path("p.toml")), "mine");
    EXPECT_FALSE(std::filesystem::exists(model));
  }
}

}  // namespace
