// SIGINT, SIGTERM and SIGKILL at points across a run, including while gnuplot draws: the old
// output is intact or the new one complete, no tool keeps running, and no temporary is left
// (after SIGKILL one may remain, recognisably bicopter's, until the next run removes it).
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "bicopter_process.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kStep = std::string(BICOPTER_SOURCE_DIR) + "/scenarios/step_10.toml";

class Signals : public ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    fs::create_directories(path("work"));
    fs::create_directories(path("fake"));
    // A gnuplot that hangs, saying where it is: the "during plotting" point, reached for sure.
    put(path("fake/gnuplot"), "#!/bin/sh\necho $$ > \"$FAKE_GNUPLOT_PID\"\nexec sleep 60\n");
    fs::permissions(path("fake/gnuplot"), fs::perms::owner_all);
    // The old output (seed 1) and what a complete new one (seed 2) holds.
    ASSERT_EQ(run_bicopter(args(1, path("work/out")), path("work")).code, 0);
    ASSERT_EQ(run_bicopter(args(2, path("work/reference")), path("work")).code, 0);
    old_metrics_ = read(path("work/out/metrics.json"));
    new_metrics_ = read(path("work/reference/metrics.json"));
    ASSERT_NE(old_metrics_, new_metrics_);
  }

  static std::vector<std::string> args(int seed, const std::string& out, bool plots = true) {
    std::vector<std::string> a = {
        "run", kStep, "--quiet", "--set", "seed=" + std::to_string(seed), "--out", out};
    if (!plots) a.push_back("--no-plots");
    return a;
  }

  Launch with_fake_gnuplot() const {
    return {path("work"),
            path("log"),
            {"PATH=" + path("fake") + ":" + std::getenv("PATH"),
             "FAKE_GNUPLOT_PID=" + path("gnuplot.pid")}};
  }

  // The old output untouched, or the new one complete.
  void expect_old_or_new(bool allow_new) const {
    const std::string m = read(path("work/out/metrics.json"));
    if (m == old_metrics_) return;
    EXPECT_TRUE(allow_new) << "the old output was replaced";
    EXPECT_EQ(m, new_metrics_);
    for (const char* f : {"trace.csv", "manifest.json", "plot.gp", ".bicopter-output"})
      EXPECT_TRUE(fs::is_regular_file(path("work/out/") + f)) << f;
  }

  std::vector<std::string> temporaries() const {
    std::vector<std::string> t;
    for (const std::string& e : entries("work"))
      if (e.find(".bicopter-tmp-") != std::string::npos) t.push_back(e);
    return t;
  }

  // Waits until the fake gnuplot has started; its pid.
  pid_t fake_gnuplot() const {
    for (int i = 0; i < 1000 && !fs::exists(path("gnuplot.pid")); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));  // the pid is written
    return static_cast<pid_t>(std::stol(read(path("gnuplot.pid"))));
  }

  static bool gone(pid_t pid) {
    for (int i = 0; i < 200; ++i) {
      if (kill(pid, 0) != 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  std::string old_metrics_, new_metrics_;
};

TEST_F(Signals, InterruptWhilePlottingStopsGnuplotAndKeepsTheOldOutput) {
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    SCOPED_TRACE(sig);
    fs::remove(path("gnuplot.pid"));
    const pid_t pid = start_bicopter(args(2, path("work/out")), with_fake_gnuplot());
    const pid_t gnuplot = fake_gnuplot();
    ASSERT_EQ(temporaries().size(), 1u);
    kill(pid, sig);
    EXPECT_EQ(wait_bicopter(pid), 128 + sig);
    EXPECT_NE(read(path("log")).find("stopped by SIG"), std::string::npos) << read(path("log"));
    EXPECT_TRUE(gone(gnuplot));
    expect_old_or_new(false);
    EXPECT_EQ(temporaries(), std::vector<std::string>{});
  }
}

TEST_F(Signals, FailedPlotsReplaceNothingAndDoNotExitZero) {
  put(path("fake/gnuplot"), "#!/bin/sh\necho 'plot.gp line 3: broken' >&2\nexit 1\n");
  const Finished r = run_bicopter(args(2, path("work/out")), with_fake_gnuplot());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("gnuplot exited with status 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("plot.gp line 3: broken"), std::string::npos) << r.output;
  expect_old_or_new(false);
  EXPECT_EQ(temporaries(), std::vector<std::string>{});
}

TEST_F(Signals, InterruptsAcrossARunLeaveOldOrNewAndNoTemporary) {
  // From the start (loading, simulating) to the end (plotting, committing) of a ~1 s run.
  int stopped = 0;
  for (const int delay_ms : {0, 5, 20, 50, 100, 200, 300, 450, 600, 800}) {
    for (const int sig : {SIGINT, SIGTERM}) {
      SCOPED_TRACE(std::to_string(delay_ms) + " ms, signal " + std::to_string(sig));
      const pid_t pid = start_bicopter(args(2, path("work/out")), {path("work"), path("log"), {}});
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
      kill(pid, sig);
      const int code = wait_bicopter(pid);
      EXPECT_TRUE(code == 0 || code == 128 + sig) << code << read(path("log"));
      stopped += code != 0 ? 1 : 0;
      expect_old_or_new(code == 0);
      EXPECT_EQ(temporaries(), std::vector<std::string>{});
      // Back to the old output for the next point.
      ASSERT_EQ(run_bicopter(args(1, path("work/out"), false), path("work")).code, 0);
    }
  }
  EXPECT_GT(stopped, 0);
}

TEST_F(Signals, AfterSigkillOnlyBicoptersOwnTemporaryRemainsAndTheNextRunRemovesIt) {
  fs::remove(path("gnuplot.pid"));
  pid_t pid = start_bicopter(args(2, path("work/out")), with_fake_gnuplot());
  const pid_t gnuplot = fake_gnuplot();
  kill(pid, SIGKILL);
  EXPECT_EQ(wait_bicopter(pid), 128 + SIGKILL);
  kill(gnuplot, SIGKILL);  // nothing can stop a tool when its parent is killed with SIGKILL
  expect_old_or_new(false);
  const std::vector<std::string> left = temporaries();
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left.front().rfind(".out.bicopter-tmp-", 0), 0u) << left.front();
  EXPECT_TRUE(fs::is_regular_file(path("work/" + left.front() + "/.bicopter-output")));
  // SIGKILL at points across runs with real plots: still old or new, never neither.
  for (const int delay_ms : {0, 10, 50, 150, 300, 500, 700}) {
    SCOPED_TRACE(delay_ms);
    pid = start_bicopter(args(2, path("work/out")), {path("work"), path("log"), {}});
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGKILL);
    wait_bicopter(pid);
    expect_old_or_new(true);
  }
  ASSERT_EQ(run_bicopter(args(1, path("work/out"), false), path("work")).code, 0);
  EXPECT_EQ(temporaries(), std::vector<std::string>{});
  expect_old_or_new(false);
}

}  // namespace
