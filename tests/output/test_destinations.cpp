// Which destinations an output may replace, and that nothing else is touched.
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <functional>

#include "bicopter/output/directory_output.hpp"
#include "bicopter/output/file_output.hpp"
#include "bicopter/output/location.hpp"
#include "scratch_dir.hpp"

namespace fs = std::filesystem;
namespace out = bicopter::output;

namespace {

using Destinations = ScratchDir;

// What is at the destination before the output is made.
struct Existing {
  const char* name;
  std::function<void(const std::string&)> make;
  bool directory_may_replace, file_may_replace;
};

void nothing(const std::string&) {}
void user_directory(const std::string& p) {
  fs::create_directories(p);
  ScratchDir::put(p + "/notes.txt", "the user's own file");
}
void empty_directory(const std::string& p) { fs::create_directories(p); }
void our_directory(const std::string& p) {
  out::DirectoryOutput d(p);
  out::write_file(d.file("old.txt"), "old output");
  d.commit();
}
void regular_file(const std::string& p) { ScratchDir::put(p, "a file"); }
void fifo(const std::string& p) { ASSERT_EQ(mkfifo(p.c_str(), 0600), 0); }
void symlink_to_directory(const std::string& p) {
  user_directory(p + ".target");
  fs::create_directory_symlink(p + ".target", p);
}
void symlink_to_file(const std::string& p) {
  regular_file(p + ".target");
  fs::create_symlink(p + ".target", p);
}

const Existing kExisting[] = {
    {"nothing", nothing, true, true},
    {"the user's directory", user_directory, false, false},
    {"an empty directory", empty_directory, true, false},
    {"a directory bicopter wrote", our_directory, true, false},
    {"a regular file", regular_file, false, true},
    {"a FIFO", fifo, false, false},
    {"a symbolic link to a directory", symlink_to_directory, false, false},
    {"a symbolic link to a file", symlink_to_file, false, false},
};

// A scratch directory holding only `e` at its "out"; a snapshot of it.
std::string only(const Existing& e, const fs::path& dir) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  e.make((dir / "out").string());
  return ScratchDir::snapshot(dir);
}

TEST_F(Destinations, ADirectoryReplacesOnlyNothingAnEmptyOrItsOwnDirectory) {
  for (const Existing& e : kExisting) {
    SCOPED_TRACE(e.name);
    const std::string dest = path("out");
    const std::string before = only(e, dir_);
    try {
      out::DirectoryOutput d(dest);
      out::write_file(d.file("new.txt"), "new output");
      d.commit();
      EXPECT_TRUE(e.directory_may_replace);
      EXPECT_EQ(read(dest + "/new.txt"), "new output");
      EXPECT_FALSE(fs::exists(dest + "/old.txt"));
      EXPECT_TRUE(fs::is_regular_file(dest + "/" + out::kMarkerName));
    } catch (const out::LocationError& error) {
      EXPECT_FALSE(e.directory_may_replace) << error.what();
      EXPECT_EQ(ScratchDir::snapshot(dir_), before);
      EXPECT_NE(std::string(error.what()).find(dest + ": error: "), std::string::npos);
    }
    // Nothing is left beside the output but what was there.
    for (const std::string& name : entries())
      EXPECT_EQ(name.find(".bicopter-tmp-"), std::string::npos) << name;
  }
}

TEST_F(Destinations, AFileReplacesOnlyNothingOrARegularFile) {
  for (const Existing& e : kExisting) {
    SCOPED_TRACE(e.name);
    const std::string dest = path("out");
    const std::string before = only(e, dir_);
    try {
      out::replace_file(dest, "new content");
      EXPECT_TRUE(e.file_may_replace);
      EXPECT_EQ(read(dest), "new content");
      EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dest)));
    } catch (const out::LocationError& error) {
      EXPECT_FALSE(e.file_may_replace) << error.what();
      EXPECT_EQ(ScratchDir::snapshot(dir_), before);
    }
    for (const std::string& name : entries())
      EXPECT_EQ(name.find(".bicopter-tmp-"), std::string::npos) << name;
  }
}

TEST_F(Destinations, RootCurrentAndParentDirectoriesAreNeverOutputs) {
  for (const char* d : {"/", ".", "..", "./", "x/..", "", "x/../.."}) {
    SCOPED_TRACE(d);
    EXPECT_THROW(out::DirectoryOutput{d}, out::LocationError);
    EXPECT_THROW(out::FileOutput{d}, out::LocationError);
  }
}

TEST_F(Destinations, AParentThatIsAFileIsALocationError) {
  put(path("f"), "x");
  EXPECT_THROW(out::DirectoryOutput{path("f/run")}, out::LocationError);
  EXPECT_THROW(out::FileOutput{path("f/model.fll")}, out::LocationError);
  EXPECT_EQ(read(path("f")), "x");
}

TEST_F(Destinations, AnUncommittedOutputLeavesTheOldOneAndNoTemporary) {
  our_directory(path("out"));
  {
    out::DirectoryOutput d(path("out"));
    out::write_file(d.file("new.txt"), "new");
    EXPECT_EQ(entries().size(), 2u);  // out and its temporary
  }
  EXPECT_EQ(entries(), std::vector<std::string>{"out"});
  EXPECT_EQ(read(path("out/old.txt")), "old output");
  put(path("model"), "old model");
  {
    out::FileOutput f(path("model"));
    f.write("half");
  }
  EXPECT_EQ(read(path("model")), "old model");
  EXPECT_EQ(entries(), (std::vector<std::string>{"model", "out"}));
}

TEST_F(Destinations, TemporariesOfAKilledRunAreRemovedByTheNextOneButLiveOnesAreNot) {
  // What SIGKILL leaves: a marked temporary directory, an empty one, a temporary file.
  fs::create_directories(path(".out.bicopter-tmp-deadrun00001"));
  put(path(".out.bicopter-tmp-deadrun00001/") + out::kMarkerName, "");
  put(path(".out.bicopter-tmp-deadrun00001/trace.csv"), "partial");
  fs::create_directories(path(".out.bicopter-tmp-deadrun00002"));
  put(path(".model.bicopter-tmp-deadrun00003"), "partial");
  // Not ours: an unmarked directory of the same pattern holding files is left alone.
  fs::create_directories(path(".out.bicopter-tmp-usersfiles01"));
  put(path(".out.bicopter-tmp-usersfiles01/keep"), "keep");
  out::DirectoryOutput live(path("out"));  // holds its lock
  {
    out::DirectoryOutput second(path("out"));
    second.commit();
  }
  out::replace_file(path("model"), "m");
  std::vector<std::string> want = {".out.bicopter-tmp-usersfiles01",
                                   fs::path(live.path()).filename().string(), "model", "out"};
  std::sort(want.begin(), want.end());
  EXPECT_EQ(entries(), want);
  live.commit();
  EXPECT_EQ(entries(),
            (std::vector<std::string>{".out.bicopter-tmp-usersfiles01", "model", "out"}));
}

TEST_F(Destinations, FileNamesInsideAnOutputCannotLeaveIt) {
  out::DirectoryOutput d(path("out"));
  EXPECT_THROW(d.file("../escape"), std::logic_error);
  EXPECT_THROW(d.file("/etc/passwd"), std::logic_error);
  EXPECT_THROW(d.file("a/../../b"), std::logic_error);
  EXPECT_EQ(d.file("a/b.csv"), d.path() + "/a/b.csv");
}

TEST_F(Destinations, WritesInsideAnOutputDoNotFollowSymbolicLinks) {
  put(path("victim"), "victim");
  out::DirectoryOutput d(path("out"));
  fs::create_symlink(path("victim"), d.file("trace.csv"));
  EXPECT_THROW(out::write_file(d.file("trace.csv"), "x"), std::runtime_error);
  EXPECT_EQ(read(path("victim")), "victim");
}

}  // namespace
