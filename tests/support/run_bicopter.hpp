// run_bicopter.hpp — runs the built `bicopter` program (BICOPTER_EXE) with arguments, for the
// command-line tests: exit code and the combined stdout and stderr.
#ifndef TESTS_SUPPORT_RUN_BICOPTER_HPP
#define TESTS_SUPPORT_RUN_BICOPTER_HPP

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#ifndef BICOPTER_EXE
#error "BICOPTER_EXE must name the bicopter program"
#endif

struct Result {
  int code;
  std::string output;
};

inline Result run(const std::string& args) {
  const std::string cmd = std::string(BICOPTER_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p) != nullptr) out += buf.data();
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

#endif  // TESTS_SUPPORT_RUN_BICOPTER_HPP
