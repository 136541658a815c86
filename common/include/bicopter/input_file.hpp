// input_file.hpp — reads one input file whole, bounded: the one way every reader (FLL, FIS,
// FLD, data tables, and the simulator's TOML files) takes a file from the user.
//
// Refuses what is not a regular file after following symbolic links (a directory, a device
// such as /dev/zero, a FIFO, a socket), so a reader never blocks on a FIFO or reads an
// endless device until memory runs out, and refuses files larger than a limit. Header-only
// and POSIX, so the interop and simulator libraries share it without depending on each other.
#ifndef BICOPTER_INPUT_FILE_HPP
#define BICOPTER_INPUT_FILE_HPP

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <string>

namespace bicopter {

/// The largest input file a reader takes: 64 MiB, over a hundred times the largest file the
/// project ships or writes (design and tuning logs included), and small enough to hold in
/// memory together with what a reader builds from it.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

/// "64 MiB" for whole mebibytes, else "N bytes".
inline std::string size_text(std::size_t bytes) {
  return bytes % (std::size_t{1} << 20) == 0 ? std::to_string(bytes >> 20) + " MiB"
                                             : std::to_string(bytes) + " bytes";
}

/// Reads the file at `path` into `text`. Returns an empty string on success, else the reason,
/// for a message "cannot open FILE: reason": "No such file or directory" (the system's), "not a
/// regular file (a directory)", "larger than 64 MiB (N bytes)", "read error (...)".
inline std::string read_input_file(const std::string& path, std::string& text,
                                   std::size_t limit = kMaxInputFileBytes) {
  text.clear();
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused just below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return std::strerror(errno);
  struct stat st {};
  std::string why;
  if (::fstat(fd, &st) != 0) {
    why = std::string("read error (") + std::strerror(errno) + ")";
  } else if (!S_ISREG(st.st_mode)) {
    why = S_ISDIR(st.st_mode)                          ? "not a regular file (a directory)"
          : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "not a regular file (a device)"
          : S_ISFIFO(st.st_mode)                       ? "not a regular file (a FIFO)"
                                                       : "not a regular file";
  } else if (static_cast<unsigned long long>(st.st_size) > limit) {
    why = "larger than " + size_text(limit) + " (" + std::to_string(st.st_size) + " bytes)";
  } else {
    // The size may change while reading (or be 0, as for /proc files): read up to the limit
    // and one byte more, whatever fstat said.
    char buf[65536];
    for (;;) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        why = std::string("read error (") + std::strerror(errno) + ")";
        break;
      }
      if (n == 0) break;
      text.append(buf, static_cast<std::size_t>(n));
      if (text.size() > limit) {
        why = "larger than " + size_text(limit);
        break;
      }
    }
  }
  ::close(fd);
  if (!why.empty()) text.clear();
  return why;
}

}  // namespace bicopter

#endif  // BICOPTER_INPUT_FILE_HPP
