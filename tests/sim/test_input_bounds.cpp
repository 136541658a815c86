// The simulator's readers on hostile input: every error of a file in one pass (type and
// range errors together), at most kMaxDiagnostics of them and a count of the rest, a --set
// value of one line only, and input files that are not regular files refused.
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bicopter/diagnostic.hpp"
#include "sim/scenario.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> errors(const std::string& text,
                                const std::vector<std::string>& overrides = {}) {
  std::vector<std::string> out;
  try {
    sim::load_scenario_text(text, "s.toml", overrides);
  } catch (const bicopter::InputError& e) {
    for (const bicopter::Diagnostic& d : e.diagnostics()) out.push_back(d.format());
  }
  return out;
}

const char* kPid = "[controller]\nkind = \"pid\"\n";

TEST(ScenarioErrorsAtOnce, TypeAndRangeErrorsTogether) {
  const auto e = errors(std::string(kPid) + "[plant]\narm_m = \"long\"\n[rotor2]\ntau_up_s = 3\n");
  EXPECT_EQ(e, (std::vector<std::string>{
                   "s.toml:4:9: error: plant.arm_m: expected a number",
                   "s.toml:6:12: error: rotor2.tau_up_s must be in [0.005, 0.5] s, got 3"}));
}

TEST(ScenarioErrorsAtOnce, OverrideAndFileErrorsTogether) {
  const auto e = errors(std::string(kPid) + "[rotor2]\ntau_up_s = 3\n", {"plant.nope=1"});
  EXPECT_EQ(e, (std::vector<std::string>{
                   "--set 1:1:1: error: unknown key 'plant.nope'",
                   "s.toml:4:12: error: rotor2.tau_up_s must be in [0.005, 0.5] s, got 3"}));
}

TEST(ScenarioErrorsAtOnce, AreCappedWithACountOfTheRest) {
  std::string text(kPid);
  text += "[plant]\n";
  const int n = 20000;
  for (int i = 0; i < n; ++i) text += "unknown_" + std::to_string(i) + " = 1\n";
  const auto e = errors(text);
  ASSERT_EQ(e.size(), bicopter::kMaxDiagnostics + 1);
  EXPECT_EQ(e[0], "s.toml:4:13: error: unknown key 'plant.unknown_0'");
  // The summary points at the first error it leaves out (keys are read in sorted order).
  const std::string summary =
      ": error: " + std::to_string(n - 100) + " more errors not shown (the first 100 are)";
  EXPECT_EQ(e.back().rfind("s.toml:", 0), 0u) << e.back();
  EXPECT_EQ(e.back().substr(e.back().size() - summary.size()), summary) << e.back();
}

TEST(InputErrorCap, AppliesToEveryReader) {
  std::vector<bicopter::Diagnostic> d;
  for (long i = 1; i <= 250; ++i) d.push_back({{"f.toml", i, 1}, "bad"});
  const bicopter::InputError e(d);
  ASSERT_EQ(e.diagnostics().size(), 101u);
  EXPECT_EQ(e.diagnostics().back().format(),
            "f.toml:101:1: error: 150 more errors not shown (the first 100 are)");
  d.resize(101);  // one more than the cap: shown, not summarised
  EXPECT_EQ(bicopter::InputError(d).diagnostics().back().format(), "f.toml:101:1: error: bad");
}

TEST(SetOverride, RejectsTextAfterALineBreak) {
  for (const char* set : {"plant.arm_m=0.25\nplant.inertia_kg_m2=9", "plant.arm_m=0.25\n# x",
                          "plant.model=linear\r\nx"}) {
    const auto e = errors(kPid, {set});
    ASSERT_EQ(e.size(), 1u) << set;
    EXPECT_NE(e[0].find("error: a --set value is one line"), std::string::npos) << e[0];
  }
  EXPECT_TRUE(errors(kPid, {"plant.arm_m = 0.25 "}).empty());  // blanks around are fine
}

std::string load_error(const std::string& path) {
  try {
    sim::load_scenario(path);
  } catch (const bicopter::InputError& e) {
    return e.diagnostics().front().format();
  }
  return "";
}

TEST(ScenarioFile, NotARegularFileIsRefused) {
  const fs::path dir = fs::temp_directory_path() / ("sim-input-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string link = (dir / "zero.toml").string();
  fs::remove(link);
  fs::create_symlink("/dev/zero", link);
  EXPECT_EQ(load_error(link),
            link + ":1:1: error: cannot open scenario file: not a regular file (a device)");
  const std::string fifo = (dir / "pipe.toml").string();
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(load_error(fifo),
            fifo + ":1:1: error: cannot open scenario file: not a regular file (a FIFO)");
  EXPECT_EQ(load_error(dir.string()),
            dir.string() +
                ":1:1: error: cannot open scenario file: not a regular file (a "
                "directory)");
  const std::string huge = (dir / "huge.toml").string();
  std::ofstream(huge).close();
  fs::resize_file(huge, (std::uintmax_t{64} << 20) + 1);  // sparse
  EXPECT_EQ(load_error(huge),
            huge + ":1:1: error: cannot open scenario file: larger than 64 MiB (67108865 bytes)");
  fs::remove_all(dir);
}

}  // namespace
