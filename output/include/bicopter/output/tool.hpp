// bicopter/output/tool.hpp — runs an external program (gnuplot) without a shell.
//
// The program gets an argument vector (found on PATH), an explicit working directory, stdin
// from /dev/null, stdout and stderr into a log, default signal dispositions, and a time limit
// after which it is killed. A signal stopping bicopter stops it too (interrupt.hpp).
#ifndef BICOPTER_OUTPUT_TOOL_HPP
#define BICOPTER_OUTPUT_TOOL_HPP

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

namespace bicopter::output {

struct ToolRun {
  enum class Outcome { Ok, NotFound, Failed, TimedOut };
  Outcome outcome = Outcome::Failed;
  std::string log;           ///< the end of what the program printed (at most 2000 bytes)
  std::string what() const;  ///< e.g. "exited with status 1", "killed after 60 s"
  int status = 0;            ///< waitpid status when it ran
};

/// Runs argv[0] with `argv` in `working_dir`; its output goes to `log_file` (read into the
/// result, then removed). Throws std::runtime_error only if it cannot be started for another
/// reason than not being found.
ToolRun run_tool(const std::vector<std::string>& argv, const std::string& working_dir,
                 const std::string& log_file, std::chrono::milliseconds limit);

/// A tool ran and failed: the output it was drawing for is not committed (exit code 1).
class ToolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace bicopter::output

#endif  // BICOPTER_OUTPUT_TOOL_HPP
