// Names from content and hostile paths: they never leave the output root, never run a
// command (through a shell or gnuplot) and never add lines to generated code.
#include <filesystem>
#include <sstream>

#include "bicopter_process.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = BICOPTER_SOURCE_DIR;
const std::string kStep = kSource + "/scenarios/step_10.toml";

using Injection = ScratchDir;

// A TOML basic string holding `s` (quotes, backslashes and newlines escaped).
std::string toml_string(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += c == '\n' ? std::string("\\n") : std::string(1, c);
  }
  return q + "\"";
}

TEST_F(Injection, AScenarioNameNeverFormsAPathOutsideRuns) {
  fs::create_directories(path("work"));
  fs::create_directories(path("victim"));
  put(path("victim/keep.txt"), "mine");
  for (const char* name : {"../../victim", "../victim", "/abs/victim", "..", ".", "a\nb"}) {
    SCOPED_TRACE(name);
    fs::remove_all(path("work/runs"));
    const Finished r = run_bicopter(
        {"run", kStep, "--quiet", "--no-plots", "--set", std::string("name=") + toml_string(name)},
        path("work"));
    ASSERT_EQ(r.code, 0) << r.output;
    ASSERT_EQ(entries("work/runs").size(), 1u);
    const std::string made = entries("work/runs").front();
    EXPECT_TRUE(fs::is_regular_file(path("work/runs/" + made + "/metrics.json"))) << made;
    EXPECT_EQ(entries("work"), std::vector<std::string>{"runs"});
    EXPECT_EQ(entries("victim"), std::vector<std::string>{"keep.txt"});
    EXPECT_EQ(read(path("victim/keep.txt")), "mine");
  }
}

TEST_F(Injection, NamesAndPathsRunNoCommandWhilePlotting) {
  fs::create_directories(path("work"));
  const std::string hostile[] = {"';touch X;'", "`touch X`", "$(touch X)", "a\n!touch X\n",
                                 "'; !touch X; '"};
  for (const std::string& h : hostile) {
    SCOPED_TRACE(h);
    // In the scenario's name (the figures' titles) ...
    Finished r = run_bicopter(
        {"run", kStep, "--quiet", "--set", "name=" + toml_string(h), "--out", path("work/by_name")},
        path("work"));
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(fs::is_regular_file(path("work/by_name/angle.svg")));
    // ... and in the output path (gnuplot's working directory).
    const std::string out = path("work/dir " + h);
    r = run_bicopter({"run", kStep, "--quiet", "--out", out}, path("work"));
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(fs::is_regular_file(out + "/angle.png"));
    fs::remove_all(out);
    for (const char* where : {"", "work", "work/by_name"})
      EXPECT_FALSE(fs::exists(path(std::string(where) + "/X"))) << where;
  }
}

// The lines of a generated file that are not comments, and the comments that do not start
// with "//" on their line.
std::vector<std::string> code_lines(const std::string& text) {
  std::vector<std::string> code;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("//", 0) != 0) code.push_back(line);
  }
  return code;
}

TEST_F(Injection, APathWithANewlineAddsNoLineToGeneratedCode) {
  const std::string evil = "x\n#error injected\n#include \"/etc/passwd\" \\";
  fs::create_directories(path(evil));
  const std::string model = path(evil + "/rig.fll");
  fs::copy_file(kSource + "/tests/interop/data/rig.fll", model);
  const std::string header = path(evil + "/h.hpp");
  Finished r =
      run_bicopter({"fis", "codegen", model, "--out", header, "--namespace", "rig"}, dir_.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const std::string& line : code_lines(read(header))) {
    EXPECT_EQ(line.find("#error"), std::string::npos) << line;
    EXPECT_EQ(line.find("passwd"), std::string::npos) << line;
  }
  EXPECT_NE(read(header).find("x\\n#error injected"), std::string::npos);  // shown, escaped

  const std::string firmware = path(evil + "/paper_tsk_model.hpp");
  r = run_bicopter({"design", kSource + "/models/paper_tsk.design.toml", "--out",
                    path(evil + "/m.toml"), "--firmware-header", firmware, "--quiet"},
                   dir_.string());
  ASSERT_EQ(r.code, 0) << r.output;
  for (const std::string& line : code_lines(read(firmware))) {
    EXPECT_EQ(line.find("#error"), std::string::npos) << line;
  }
  // The model file is TOML: its comments must not gain lines either.
  std::istringstream m(read(path(evil + "/m.toml")));
  for (std::string line; std::getline(m, line);) EXPECT_NE(line.rfind("#error", 0), 0u) << line;
}

TEST_F(Injection, TheNamespaceMustBeAnIdentifierThatIsNotAKeyword) {
  const std::string model = kSource + "/tests/interop/data/rig.fll";
  const struct {
    const char* ns;
    int code;
  } cases[] = {{"rig_model", 0}, {"_r2", 0},  {"int", 2}, {"namespace", 2}, {"and", 2},
               {"1rig", 2},      {"a::b", 2}, {"a b", 2}, {"x\n#error", 2}, {"r-1", 2}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.ns);
    const Finished r = run_bicopter(
        {"fis", "codegen", model, "--out", path("h.hpp"), "--namespace", c.ns}, dir_.string());
    EXPECT_EQ(r.code, c.code) << r.output;
    if (c.code == 2) {
      EXPECT_NE(r.output.find("--namespace must be a C++ identifier"), std::string::npos)
          << r.output;
      EXPECT_FALSE(fs::exists(path("h.hpp")));
    } else {
      EXPECT_NE(read(path("h.hpp")).find(std::string("namespace ") + c.ns + " {"),
                std::string::npos);
      fs::remove(path("h.hpp"));
    }
  }
}

}  // namespace
