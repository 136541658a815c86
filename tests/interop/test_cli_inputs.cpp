// `fis eval` on inputs that are not model or data files, and on an oversized grid: a one-line
// diagnostic on stderr, nothing on stdout, exit code 2 (never a crash or a hang).
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>

#include "support.hpp"

namespace fs = std::filesystem;
using namespace interop_test;

namespace {

const std::string kTool = BICOPTER_FIS_EXE;
const std::string kData = BICOPTER_INTEROP_DATA;

struct Case {
  const char* name;
  std::string args;      // after "fis eval"; DIR stands for a temporary directory
  const char* expected;  // the whole of stderr's first line, DIR substituted
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string substitute(std::string s, const std::string& dir) {
  for (auto p = s.find("DIR"); p != std::string::npos; p = s.find("DIR", p + dir.size())) {
    s.replace(p, 3, dir);
  }
  return s;
}

class EvalInputs : public ::testing::TestWithParam<Case> {};

TEST_P(EvalInputs, ExitWith2AndOneDiagnostic) {
  const std::string dir = temp_dir(std::string("cli-inputs-") + GetParam().name);
  fs::create_directories(dir + "/data.fld");
  fs::remove(dir + "/zero.fll");
  fs::create_symlink("/dev/zero", dir + "/zero.fll");
  fs::remove(dir + "/pipe.fld");
  ::mkfifo((dir + "/pipe.fld").c_str(), 0600);
  const Proc r = run(quote(kTool) + " fis eval " + substitute(GetParam().args, dir));
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')), substitute(GetParam().expected, dir));
}

const std::string kModel = kData + "/demo.fll";

INSTANTIATE_TEST_SUITE_P(
    All, EvalInputs,
    ::testing::Values(
        Case{"data_device", quote(kModel) + " --data /dev/zero",
             "/dev/zero: error: cannot open file: not a regular file (a device)"},
        Case{"data_directory", quote(kModel) + " --data DIR/data.fld",
             "DIR/data.fld: error: cannot open file: not a regular file (a directory)"},
        Case{"data_fifo", quote(kModel) + " --data DIR/pipe.fld",
             "DIR/pipe.fld: error: cannot open file: not a regular file (a FIFO)"},
        Case{"model_symlink_to_device", "DIR/zero.fll",
             "DIR/zero.fll: error: cannot open file: not a regular file (a device)"},
        Case{"values_over_the_maximum", quote(kModel) + " --values 2000000000",
             "--values: Value 2000000000 not in range 1 to 1000000"}));

}  // namespace
