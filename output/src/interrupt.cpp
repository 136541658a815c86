// interrupt.cpp — the registry of temporaries and tools, and the watcher that cleans up on a
// signal (interrupt.hpp).
#include "bicopter/output/interrupt.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <thread>

#include "detail.hpp"

namespace bicopter::output {

namespace detail {

namespace {

struct Registry {
  std::shared_mutex lock;
  std::set<std::string> temporaries;
  std::set<pid_t> children;
};

// Never destroyed: the watcher may use it while another thread runs exit().
Registry& registry() {
  static Registry* r = new Registry;
  return *r;
}

}  // namespace

std::shared_mutex& lock() { return registry().lock; }
void add_temporary(const std::string& path) { registry().temporaries.insert(path); }
void drop_temporary(const std::string& path) { registry().temporaries.erase(path); }
void add_child(pid_t pid) { registry().children.insert(pid); }
void drop_child(pid_t pid) { registry().children.erase(pid); }

}  // namespace detail

namespace {

[[noreturn]] void stop(int signal_number) {
  detail::Registry& r = detail::registry();
  r.lock.lock();  // a commit in progress finishes first; no write or commit starts after this
  for (pid_t pid : r.children) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  for (const std::string& t : r.temporaries) detail::discard(t);
  std::fprintf(stderr,
               "bicopter: stopped by SIG%s: temporary output removed, previous output left as "
               "it was\n",
               sigabbrev_np(signal_number) != nullptr ? sigabbrev_np(signal_number) : "?");
  std::fflush(stderr);
  _exit(128 + signal_number);
}

}  // namespace

void stop_on_signals() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t set;
    sigemptyset(&set);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
      int s = 0;
      while (sigwait(&set, &s) != 0) {
      }
      stop(s);
    }).detach();
  });
}

}  // namespace bicopter::output
