// station/sil_process.hpp — `bicopter-sil` (the firmware flying the simulator) as a child.
//
// start() runs the program, reads the pseudo-terminal it prints ("pty /dev/pts/N") and returns
// that path; the destructor stops the child (SIGTERM, then SIGKILL after a second) and reaps it.
#ifndef BICOPTER_STATION_SIL_PROCESS_HPP
#define BICOPTER_STATION_SIL_PROCESS_HPP

#include <sys/types.h>

#include <string>
#include <vector>

namespace bicopter::station {

class SilProcess {
 public:
  SilProcess() = default;
  ~SilProcess();
  SilProcess(const SilProcess&) = delete;
  SilProcess& operator=(const SilProcess&) = delete;

  /// Starts `program args...`; the pty path, or "" with `error` set.
  std::string start(const std::string& program, const std::vector<std::string>& args,
                    std::string& error);

 private:
  pid_t pid_ = -1;
  int out_ = -1;
};

/// The default program: `bicopter-sil` next to this executable, in the build tree's
/// firmware/ directory, or on PATH.
std::string default_sil_program();

}  // namespace bicopter::station

#endif  // BICOPTER_STATION_SIL_PROCESS_HPP
