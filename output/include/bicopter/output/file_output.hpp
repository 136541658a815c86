// bicopter/output/file_output.hpp — a single-file output (a model, a header, a profile, a log).
//
// The content goes to a unique temporary file next to the destination (created with
// O_EXCL|O_NOFOLLOW, locked) that replaces the destination by rename() on commit(): a reader
// never sees half a file, and only a regular file (or nothing) is ever replaced.
#ifndef BICOPTER_OUTPUT_FILE_OUTPUT_HPP
#define BICOPTER_OUTPUT_FILE_OUTPUT_HPP

#include <cstdio>
#include <string>
#include <string_view>

namespace bicopter::output {

class FileOutput {
 public:
  /// Checks `destination` (LocationError) and creates the temporary file.
  explicit FileOutput(const std::string& destination);
  ~FileOutput();  ///< removes the temporary file unless committed
  FileOutput(const FileOutput&) = delete;
  FileOutput& operator=(const FileOutput&) = delete;

  /// The open temporary file, for writing as data arrives (a recording).
  std::FILE* stream() const noexcept { return file_; }
  void write(std::string_view text);  ///< throws std::runtime_error
  /// Flushes, syncs and renames the file into place (std::runtime_error, LocationError).
  void commit();
  const std::string& destination() const noexcept { return destination_; }

 private:
  std::string destination_, temp_;
  std::FILE* file_ = nullptr;
};

/// Writes `content` to `destination` through a FileOutput.
void replace_file(const std::string& destination, std::string_view content);

}  // namespace bicopter::output

#endif  // BICOPTER_OUTPUT_FILE_OUTPUT_HPP
