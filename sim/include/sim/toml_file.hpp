// sim/toml_file.hpp — TOML input (scenarios, profiles, models, designs, tuning specs, paper
// results) parsed with one set of rules: the file must be a regular file of at most
// bicopter::kMaxInputFileBytes (64 MiB), and malformed TOML is an InputError at its line and
// column. A UTF-8 byte order mark is skipped (toml++ does).
#ifndef SIM_TOML_FILE_HPP
#define SIM_TOML_FILE_HPP

#include <string>

#include <toml++/toml.h>

#include "sim/diagnostics.hpp"

namespace sim {

/// Parses the file at `path`; `what` names it in messages ("scenario file"). Throws
/// InputError at 1:1 ("cannot open scenario file: not a regular file (a device)", or "...: No
/// such file or directory", "...: larger than 64 MiB"), or at the place of malformed TOML.
toml::table parse_toml_file(const std::string& path, const std::string& what);

/// Parses `text` named `name` in messages; throws InputError for malformed TOML.
toml::table parse_toml_text(const std::string& text, const std::string& name);

}  // namespace sim

#endif  // SIM_TOML_FILE_HPP
