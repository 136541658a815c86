// tune/profile.hpp — the tuned controller profile: start profile + tuned values, written
// atomically.
#ifndef TUNE_PROFILE_HPP
#define TUNE_PROFILE_HPP

#include <string>
#include <vector>

#include "tune/spec.hpp"

namespace tune {

/// The shortest decimal text that reads back as exactly `v` (always with a '.' or exponent).
std::string exact_number(double v);

/// The profile text: `header` (each line prefixed "# "), then the start profile's [controller...]
/// tables with the tuned keys set to `values` (added where the start profile lacks them). A
/// relative controller.model is rewritten relative to `output_path`'s directory.
std::string tuned_profile(const Spec& spec, const std::vector<double>& values,
                          const std::vector<std::string>& header, const std::string& output_path);

/// Writes `text` to a temporary file beside `path` and renames it into place (throws on failure).
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace tune

#endif  // TUNE_PROFILE_HPP
