// detail.hpp — what the output layer's parts share: one lock, the registry of temporaries and
// running tools (for the signal watcher), and the checks of a destination.
#ifndef BICOPTER_OUTPUT_DETAIL_HPP
#define BICOPTER_OUTPUT_DETAIL_HPP

#include <sys/types.h>

#include <shared_mutex>
#include <string>

namespace bicopter::output::detail {

// Writes inside temporaries hold it shared; commits, tool starts and reaps and the signal
// watcher hold it exclusively. The watcher never releases it: it ends the process.
std::shared_mutex& lock();

// Under the exclusive lock.
void add_temporary(const std::string& path);
void drop_temporary(const std::string& path);
void add_child(pid_t pid);
void drop_child(pid_t pid);

// A destination split into its absolute path, parent directory and last component, after
// refusing "", "/", "." and ".." (LocationError).
struct Place {
  std::string path, parent, name;
};
Place place_of(const std::string& destination);

enum class Found { Nothing, Ours, Empty, Foreign, RegularFile, Symlink, Other };
Found examine(const std::string& path);
void check_directory_destination(const Place& p);  // LocationError unless Nothing, Ours, Empty
void check_file_destination(const Place& p);       // LocationError unless Nothing, RegularFile

// Creates the parent directories (LocationError when that is impossible).
void make_parent(const Place& p);
// Before an output is made: the destination checked, its parent created, stale temporaries
// removed.
enum class Kind { Directory, File };
Place prepare(const std::string& destination, Kind kind);
// A fresh temporary path for `p` (not yet created).
std::string temporary_name(const Place& p);
// The prefix of every temporary for this destination: ".<name>.bicopter-tmp-".
std::string temporary_prefix(const Place& p);
// Removes temporaries for `p` that a killed run left (unlocked, owned by us, ours by marker,
// or empty).
void remove_stale_temporaries(const Place& p);
// A fresh random suffix for a temporary name.
std::string random_suffix();
// Removes a temporary file, or a temporary directory with its marker last, so a kill part-way
// still leaves it recognisable.
void discard(const std::string& path) noexcept;

}  // namespace bicopter::output::detail

#endif  // BICOPTER_OUTPUT_DETAIL_HPP
