// sim/toml_file.hpp — the one TOML reading layer of every TOML reader (scenarios and benches,
// controller profiles, models, designs, tuning specs, paper results).
//
// A file must be a regular file of at most bicopter::kMaxInputFileBytes (64 MiB); malformed TOML
// is an InputError at its line and column; a UTF-8 byte order mark is skipped (toml++ does). A
// TomlReader then collects every error of the file (wrong types, unknown keys with "did you
// mean", the reader's own checks) before one InputError reports them all, and remembers where
// each key was set, so a check made later (a controller's validation) points at the key.
#ifndef SIM_TOML_FILE_HPP
#define SIM_TOML_FILE_HPP

#include <map>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "bicopter/diagnostic.hpp"
#include "sim/fields.hpp"
#include "sim/issue.hpp"
#include "sim/key_places.hpp"

namespace sim {

/// Parses the file at `path`; `what` names it in messages ("scenario file"). Throws
/// InputError at 1:1 ("cannot open scenario file: not a regular file (a device)", or "...: No
/// such file or directory", "...: larger than 64 MiB"), or at the place of malformed TOML.
/// `text`, when given, receives the file's bytes (for a content hash).
toml::table parse_toml_file(const std::string& path, const std::string& what,
                            std::string* text = nullptr);

/// Parses `text` named `name` in messages; throws InputError for malformed TOML.
toml::table parse_toml_text(const std::string& text, const std::string& name);

/// " (did you mean 'plant.inertia_kg_m2'?)" for the known key that `key` most likely means: one
/// with the same last name in another table, else one at most two edits away; else "".
std::string did_you_mean(const std::string& key, const std::vector<std::string>& known);

/// Validation issues as diagnostics at the place their key was set (a file's line:col, or the
/// "--set N" argument that set it); an issue about a table ("controller.lqr") at the first key
/// set in it. An issue whose key was not set is reported at `fallback` 1:1, with "(value not
/// set in the file: check related keys)" when it names a field of a file that records places.
void report_issues(bicopter::DiagnosticList& out, const Issues& issues, const KeyPlaces& places,
                   const std::string& fallback);

/// One pass over one TOML file: places, typed fields, unknown keys, every error collected.
class TomlReader {
 public:
  explicit TomlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const noexcept { return file_; }
  /// The file whose nodes are read next (a controller profile after its scenario): places and
  /// diagnostics of all of them gather in one reader.
  void set_file(std::string file) { file_ = std::move(file); }
  bicopter::SourcePlace place(const toml::node& n) const;

  void error(bicopter::SourcePlace p, std::string message) {
    diagnostics_.add(std::move(p), std::move(message));
  }
  void error(const toml::node& n, std::string message) { error(place(n), std::move(message)); }
  /// False once the diagnostics are capped: a caller can skip composing a costly message.
  bool has_room() const noexcept { return diagnostics_.has_room(); }
  bool ok() const noexcept { return diagnostics_.empty(); }
  bicopter::DiagnosticList& diagnostics() noexcept { return diagnostics_; }
  void throw_if_any() const { diagnostics_.throw_if_any(); }

  /// "unknown key 'KEY' in WHERE" (WHERE may be empty) and a suggestion from `known`; a short
  /// list of known keys (at most 10) is given when none is close.
  void unknown_key(const toml::node& n, const std::string& key, const std::string& where,
                   const std::vector<std::string>& known);

  /// Sets the field of `fields` named `key` from `value` and records its place under
  /// `path_prefix + key`; reports a wrong type ("PREFIXKEY: expected a number") or an unknown
  /// key in `where`. A field without a setter names a key the caller reads itself, so that
  /// an unknown key's suggestion can be that one. False when the value was not taken.
  bool set(const Fields& fields, const std::string& key, const toml::node& value,
           const std::string& where, const std::string& path_prefix = "");
  /// Sets `field` from table `t` if `t` has its key (false if absent or refused).
  bool get(const toml::table& t, const Field& field, const std::string& path_prefix = "");

  /// Remembers that `key` was set at `at` (a later set of the same key wins).
  void record(const std::string& key, bicopter::SourcePlace at) { places_[key] = std::move(at); }
  const KeyPlaces& places() const noexcept { return places_; }

 private:
  std::string file_;
  bicopter::DiagnosticList diagnostics_;
  KeyPlaces places_;
};

}  // namespace sim

#endif  // SIM_TOML_FILE_HPP
