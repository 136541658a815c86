// bicopter_process.hpp — the bicopter program started from an argument vector (no shell, so
// hostile arguments arrive as they are), in a given directory, with extra environment; its
// stdout and stderr go to a log file.
#ifndef TESTS_OUTPUT_BICOPTER_PROCESS_HPP
#define TESTS_OUTPUT_BICOPTER_PROCESS_HPP

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "scratch_dir.hpp"

#ifndef BICOPTER_EXE
#error "BICOPTER_EXE must name the bicopter program"
#endif

extern char** environ;

struct Launch {
  std::string cwd = ".";
  std::string log = "/dev/null";
  std::vector<std::string> env;  ///< NAME=value, replacing the same names in the environment
};

inline pid_t start_bicopter(const std::vector<std::string>& args, const Launch& l) {
  std::vector<std::string> argv = {BICOPTER_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> a;
  for (std::string& s : argv) a.push_back(s.data());
  a.push_back(nullptr);
  std::vector<std::string> env = l.env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string var(*e);
    bool replaced = false;
    for (const std::string& mine : l.env)
      replaced = replaced || var.substr(0, var.find('=') + 1) == mine.substr(0, mine.find('=') + 1);
    if (!replaced) env.push_back(var);
  }
  std::vector<char*> ep;
  for (std::string& s : env) ep.push_back(s.data());
  ep.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, l.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn_file_actions_addchdir_np(&fa, l.cwd.c_str());
  pid_t pid = -1;
  if (posix_spawn(&pid, a[0], &fa, nullptr, a.data(), ep.data()) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

/// The exit code, or 128 + the signal that killed it.
inline int wait_bicopter(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

struct Finished {
  int code;
  std::string output;
};

/// Runs bicopter to the end; its output is in the result (and in `l.log`).
inline Finished run_bicopter(const std::vector<std::string>& args, const Launch& l) {
  const int code = wait_bicopter(start_bicopter(args, l));
  return {code, ScratchDir::read(l.log)};
}

/// Runs bicopter to the end in `cwd`.
inline Finished run_bicopter(const std::vector<std::string>& args, const std::string& cwd) {
  const std::string log = cwd + "/.bicopter-test.log";
  Finished r = run_bicopter(args, Launch{cwd, log, {}});
  unlink(log.c_str());
  return r;
}

#endif  // TESTS_OUTPUT_BICOPTER_PROCESS_HPP
