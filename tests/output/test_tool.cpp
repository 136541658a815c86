// Tools run from an argument vector in a given directory, with a time limit.
#include <chrono>
#include <filesystem>

#include "bicopter/output/tool.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;
namespace out = bicopter::output;

namespace {

using Tool = ScratchDir;

TEST_F(Tool, ArgumentsReachTheProgramLiterallyInItsWorkingDirectory) {
  fs::create_directories(path("work"));
  const std::string hostile = "';touch X;' $(touch Y) `touch Z`";
  const out::ToolRun r = out::run_tool({"sh", "-c", "pwd; printf '%s' \"$1\"", "sh", hostile},
                                       path("work"), path("log"), std::chrono::seconds(10));
  ASSERT_EQ(r.outcome, out::ToolRun::Outcome::Ok) << r.what() << r.log;
  EXPECT_EQ(r.log, fs::canonical(path("work")).string() + "\n" + hostile);
  for (const char* f : {"X", "Y", "Z", "work/X", "work/Y", "work/Z"})
    EXPECT_FALSE(fs::exists(path(f))) << f;
  EXPECT_FALSE(fs::exists(path("log")));  // read into the result, then removed
}

TEST_F(Tool, AMissingProgramIsNotFound) {
  const out::ToolRun r =
      out::run_tool({"bicopter-no-such-program"}, path(""), path("log"), std::chrono::seconds(10));
  EXPECT_EQ(r.outcome, out::ToolRun::Outcome::NotFound);
}

TEST_F(Tool, AFailureKeepsTheEndOfItsOutput) {
  const out::ToolRun r = out::run_tool({"sh", "-c", "echo line 1 error >&2; exit 3"}, path(""),
                                       path("log"), std::chrono::seconds(10));
  EXPECT_EQ(r.outcome, out::ToolRun::Outcome::Failed);
  EXPECT_EQ(r.what(), "exited with status 3");
  EXPECT_EQ(r.log, "line 1 error\n");
}

TEST_F(Tool, AHungProgramIsKilledAtTheLimit) {
  const auto start = std::chrono::steady_clock::now();
  const out::ToolRun r =
      out::run_tool({"sleep", "30"}, path(""), path("log"), std::chrono::milliseconds(300));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.outcome, out::ToolRun::Outcome::TimedOut);
  EXPECT_GE(s, 0.3);
  EXPECT_LT(s, 5.0);  // not the 30 s it asked for
}

}  // namespace
