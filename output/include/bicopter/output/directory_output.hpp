// bicopter/output/directory_output.hpp — a directory output (a run, a report, figures).
//
// The directory is built under a unique temporary name next to its destination
// (.<name>.bicopter-tmp-XXXXXXXXXXXX, marked and locked) and put in place by commit() in one
// atomic step (renameat2 RENAME_EXCHANGE when an old output exists), after which the old one
// is removed. A kill at any point leaves either the old output or the new complete one;
// temporaries left by SIGKILL are recognised by name, marker and lock and removed by the next
// output to the same destination.
#ifndef BICOPTER_OUTPUT_DIRECTORY_OUTPUT_HPP
#define BICOPTER_OUTPUT_DIRECTORY_OUTPUT_HPP

#include <string>
#include <string_view>

namespace bicopter::output {

class DirectoryOutput {
 public:
  /// Checks `destination` (LocationError if it may not be replaced or created) and creates the
  /// temporary directory. Call before the long work, so a bad location fails at once.
  explicit DirectoryOutput(const std::string& destination);
  ~DirectoryOutput();  ///< removes the temporary directory unless committed
  DirectoryOutput(const DirectoryOutput&) = delete;
  DirectoryOutput& operator=(const DirectoryOutput&) = delete;

  const std::string& path() const noexcept { return temp_; }  ///< write here
  const std::string& destination() const noexcept { return destination_; }
  /// `path()/relative`, refusing absolute names and ".." (logic_error: a program bug).
  std::string file(std::string_view relative) const;
  /// Puts the finished directory in place, replacing the old output (LocationError if the
  /// destination changed into something that may not be replaced since the constructor ran).
  void commit();

 private:
  std::string destination_, temp_;
  int lock_fd_ = -1;
  bool committed_ = false;
};

/// Writes a file inside an output under construction (throws std::runtime_error). Waits, and
/// never returns, while a signal is removing the temporaries.
void write_file(const std::string& path, std::string_view content);
/// Creates a directory and its parents inside an output under construction.
void make_directories(const std::string& path);

}  // namespace bicopter::output

#endif  // BICOPTER_OUTPUT_DIRECTORY_OUTPUT_HPP
