// tool.cpp — see tool.hpp.
#include "bicopter/output/tool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <thread>

#include "detail.hpp"

extern char** environ;

namespace bicopter::output {

namespace {

// posix_spawn's C structures, released on every path.
struct SpawnSetup {
  posix_spawn_file_actions_t actions{};
  posix_spawnattr_t attributes{};
  SpawnSetup(const std::string& working_dir, const std::string& log_file) {
    posix_spawn_file_actions_init(&actions);
    posix_spawnattr_init(&attributes);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, log_file.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0666);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    posix_spawn_file_actions_addchdir_np(&actions, working_dir.c_str());
    // The child starts with no signal blocked (the watcher blocks them here) and the default
    // handlers for the ones bicopter handles.
    sigset_t none, defaults;
    sigemptyset(&none);
    sigemptyset(&defaults);
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaddset(&defaults, s);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

std::string tail_of(const std::string& path) {
  constexpr off_t kKeep = 2000;
  const int fd = open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return {};
  const off_t size = lseek(fd, 0, SEEK_END);
  lseek(fd, size > kKeep ? size - kKeep : 0, SEEK_SET);
  char buf[kKeep];
  const ssize_t n = read(fd, buf, sizeof buf);
  close(fd);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
}

}  // namespace

std::string ToolRun::what() const {
  switch (outcome) {
    case Outcome::Ok: return "succeeded";
    case Outcome::NotFound: return "not found";
    case Outcome::TimedOut: return "did not finish in time and was killed";
    case Outcome::Failed: break;
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by SIG") + sigabbrev_np(WTERMSIG(status));
  return "failed";
}

ToolRun run_tool(const std::vector<std::string>& argv, const std::string& working_dir,
                 const std::string& log_file, std::chrono::milliseconds limit) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const SpawnSetup setup(working_dir, log_file);
  ToolRun r;
  pid_t pid = 0;
  {
    // Registered before the watcher can look, so a signal always finds the child.
    std::unique_lock guard(detail::lock());
    const int e =
        posix_spawnp(&pid, args[0], &setup.actions, &setup.attributes, args.data(), environ);
    if (e == ENOENT) {
      unlink(log_file.c_str());
      r.outcome = ToolRun::Outcome::NotFound;
      return r;
    }
    if (e != 0) throw std::runtime_error(argv[0] + ": cannot start: " + std::strerror(e));
    detail::add_child(pid);
  }
  const auto deadline = std::chrono::steady_clock::now() + limit;
  for (bool done = false; !done;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::unique_lock guard(detail::lock());
    const bool late = std::chrono::steady_clock::now() > deadline;
    if (late) kill(pid, SIGKILL);
    if (waitpid(pid, &r.status, late ? 0 : WNOHANG) == pid) {
      detail::drop_child(pid);
      done = true;
      r.outcome = late                                                ? ToolRun::Outcome::TimedOut
                  : WIFEXITED(r.status) && WEXITSTATUS(r.status) == 0 ? ToolRun::Outcome::Ok
                                                                      : ToolRun::Outcome::Failed;
    }
  }
  r.log = tail_of(log_file);
  unlink(log_file.c_str());
  return r;
}

}  // namespace bicopter::output
