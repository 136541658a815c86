// bicopter/output/location.hpp — where an output may go, and the error when it may not.
//
// Rules, shared by every command that writes (docs/reproduce.md, "Outputs, exit codes and
// signals"):
//  - a new output is created where nothing exists;
//  - an existing directory is replaced only if this program wrote it (it holds the marker file
//    kMarkerName) or if it is empty;
//  - a file output replaces only a regular file; nothing else (directory, device, FIFO,
//    socket, symbolic link) is ever replaced;
//  - "/", "." and ".." never name an output.
#ifndef BICOPTER_OUTPUT_LOCATION_HPP
#define BICOPTER_OUTPUT_LOCATION_HPP

#include <stdexcept>
#include <string>
#include <string_view>

namespace bicopter::output {

/// The output location cannot be used: the user's to fix (exit code 2), nothing was touched.
/// Its what() reads "PATH: error: REASON".
class LocationError : public std::runtime_error {
 public:
  LocationError(const std::string& path, const std::string& reason)
      : std::runtime_error(path + ": error: " + reason), path_(path), reason_(reason) {}
  const std::string& path() const noexcept { return path_; }
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::string path_, reason_;
};

/// The file that marks a directory as written by bicopter (and so replaceable by it).
inline constexpr const char* kMarkerName = ".bicopter-output";

/// A name taken from content (a scenario's `name`, a profile's file name) made into one path
/// component that stays inside its parent: characters other than letters, digits, '-', '_'
/// and '.' become '_', a leading '.' becomes '_', at most 100 characters; never empty.
std::string safe_component(std::string_view name);

}  // namespace bicopter::output

#endif  // BICOPTER_OUTPUT_LOCATION_HPP
