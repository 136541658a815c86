// Every command that writes, against destinations it must not replace: the user's directory,
// a regular file (for directory outputs), a FIFO, symbolic links. Each exits 2 with a clear
// message and leaves everything as it was; each writes a new output and replaces its own.
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <functional>

#include "bicopter_process.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = BICOPTER_SOURCE_DIR;

struct Command {
  const char* name;
  bool directory;    ///< a directory output (else a file)
  const char* file;  ///< the destination's name (file outputs need their extension)
  std::function<std::vector<std::string>(const std::string& dest, const std::string& scratch)> args;
};

const Command kCommands[] = {
    {"run", true, "out",
     [](const std::string& d, const std::string&) {
       return std::vector<std::string>{
           "run", kSource + "/scenarios/step_10.toml", "--quiet", "--no-plots", "--out", d};
     }},
    {"compare", true, "out",
     [](const std::string& d, const std::string&) {
       return std::vector<std::string>{"compare",
                                       "--root",
                                       kSource,
                                       "--experiments",
                                       "step_10",
                                       "--controller",
                                       kSource + "/controllers/pid.toml",
                                       "--no-plots",
                                       "--quiet",
                                       "--out",
                                       d};
     }},
    {"reproduce", true, "out",
     [](const std::string& d, const std::string&) {
       return std::vector<std::string>{"reproduce",     "--root",  kSource,
                                       "--experiments", "step_10", "--no-plots",
                                       "--quiet",       "--out",   d};
     }},
    {"design --figures", true, "out",
     [](const std::string& d, const std::string& s) {
       return std::vector<std::string>{"design",    kSource + "/models/paper_tsk.design.toml",
                                       "--out",     s + "/model.toml",
                                       "--figures", d,
                                       "--quiet"};
     }},
    {"design --out", false, "model.toml",
     [](const std::string& d, const std::string&) {
       return std::vector<std::string>{"design", kSource + "/models/paper_tsk.design.toml", "--out",
                                       d, "--quiet"};
     }},
    {"design --firmware-header", false, "model.hpp",
     [](const std::string& d, const std::string& s) {
       return std::vector<std::string>{"design",
                                       kSource + "/models/paper_tsk.design.toml",
                                       "--out",
                                       s + "/model.toml",
                                       "--firmware-header",
                                       d,
                                       "--quiet"};
     }},
    {"tune", false, "tuned.toml",
     [](const std::string& d, const std::string&) {
       return std::vector<std::string>{
           "tune", kSource + "/tests/tune/data/short.toml", "--max-evals", "1", "--quiet", "--out",
           d};
     }},
    {"learn --out", false, "learned.toml",
     [](const std::string& d, const std::string& s) {
       return std::vector<std::string>{
           "learn",   kSource + "/tests/learn/data/paper_tsk_track_10.csv",
           "--terms", "3",
           "--out",   d,
           "--model", s + "/learned.fll",
           "--quiet"};
     }},
    {"learn --report", true, "out",
     [](const std::string& d, const std::string& s) {
       return std::vector<std::string>{
           "learn",      kSource + "/tests/learn/data/paper_tsk_track_10.csv",
           "--terms",    "3",
           "--out",      s + "/learned.toml",
           "--model",    s + "/learned.fll",
           "--report",   d,
           "--no-plots", "--quiet"};
     }},
    {"fis convert", false, "out.fis",
     [](const std::string& d, const std::string&) {
       return std::vector<std::string>{"fis", "convert", kSource + "/tests/interop/data/rig.fll",
                                       d};
     }},
    {"fis codegen", false, "out.hpp",
     [](const std::string& d, const std::string&) {
       return std::vector<std::string>{"fis", "codegen", kSource + "/tests/interop/data/rig.fll",
                                       "--out", d};
     }},
    {"fis surface", true, "out",
     [](const std::string& d, const std::string&) {
       return std::vector<std::string>{
           "fis",   "surface", kSource + "/tests/interop/data/rig.fll", "--resolution", "5",
           "--out", d};
     }},
    {"mamdani-fll", false, "out.fll",
     [](const std::string& d, const std::string&) {
       return std::vector<std::string>{"mamdani-fll", kSource + "/scenarios/track_10.toml",
                                       "--set",       "controller.kind=\"mamdani\"",
                                       "--out",       d};
     }},
};

struct Hostile {
  const char* name;
  bool for_directories, for_files;
  std::function<void(const std::string& dest)> make;
};

const Hostile kHostile[] = {
    {"the user's directory", true, true,
     [](const std::string& d) {
       fs::create_directories(d + "/sub");
       ScratchDir::put(d + "/notes.txt", "mine");
       ScratchDir::put(d + "/sub/data.csv", "1,2\n");
     }},
    {"a regular file", true, false, [](const std::string& d) { ScratchDir::put(d, "mine"); }},
    {"a FIFO", true, true, [](const std::string& d) { mkfifo(d.c_str(), 0600); }},
    {"a symbolic link to the user's directory", true, true,
     [](const std::string& d) {
       fs::create_directories(d + ".target");
       ScratchDir::put(d + ".target/notes.txt", "mine");
       fs::create_directory_symlink(d + ".target", d);
     }},
    {"a symbolic link to the user's file", true, true,
     [](const std::string& d) {
       ScratchDir::put(d + ".target", "mine");
       fs::create_symlink(d + ".target", d);
     }},
};

using CommandDestinations = ScratchDir;

TEST_F(CommandDestinations, NothingTheProgramDidNotWriteIsReplaced) {
  fs::create_directories(path("scratch"));
  for (const Command& c : kCommands) {
    for (const Hostile& h : kHostile) {
      if (!(c.directory ? h.for_directories : h.for_files)) continue;
      SCOPED_TRACE(std::string(c.name) + " over " + h.name);
      fs::remove_all(path("place"));
      fs::create_directories(path("place"));
      const std::string dest = path("place/") + c.file;
      h.make(dest);
      const std::string before = ScratchDir::snapshot(path("place"));
      const Finished r = run_bicopter(c.args(dest, path("scratch")), path("scratch"));
      EXPECT_EQ(r.code, 2) << r.output;
      EXPECT_NE(r.output.find(dest + ": error: "), std::string::npos) << r.output;
      EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
      EXPECT_EQ(ScratchDir::snapshot(path("place")), before);
    }
  }
}

TEST_F(CommandDestinations, ANewOutputIsCreatedAndItsOwnIsReplaced) {
  fs::create_directories(path("scratch"));
  for (const Command& c : kCommands) {
    SCOPED_TRACE(c.name);
    fs::remove_all(path("place"));
    const std::string dest = path("place/") + c.file;
    for (int pass = 0; pass < 2; ++pass) {
      const Finished r = run_bicopter(c.args(dest, path("scratch")), path("scratch"));
      ASSERT_EQ(r.code, 0) << r.output;
      EXPECT_EQ(fs::is_directory(dest), c.directory);
      EXPECT_EQ(fs::is_regular_file(dest + "/.bicopter-output"), c.directory);
      for (const auto& e : fs::directory_iterator(path("place")))
        EXPECT_EQ(e.path().string().find(".bicopter-tmp-"), std::string::npos) << e.path();
    }
  }
}

TEST_F(CommandDestinations, LocationsThatCannotBeOutputsExitTwo) {
  put(path("file"), "mine");
  for (const char* d : {"/", ".", "..", "sub/..", "file/run"}) {
    SCOPED_TRACE(d);
    const Finished r = run_bicopter(
        {"run", kSource + "/scenarios/step_10.toml", "--quiet", "--no-plots", "--out", d},
        dir_.string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(": error: "), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  }
  EXPECT_EQ(entries(), std::vector<std::string>{"file"});
}

}  // namespace
