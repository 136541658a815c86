// directory_output.cpp — see directory_output.hpp.
#include "bicopter/output/directory_output.hpp"

#include <fcntl.h>
#include <stdio.h>  // renameat2
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "bicopter/output/location.hpp"
#include "detail.hpp"

namespace bicopter::output {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMarkerText =
    "This directory was written by bicopter, which may replace it with a new output.\n";

// Writes a whole file with open(O_NOFOLLOW); false (errno set) on failure.
bool write_all(const std::string& path, std::string_view content) {
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) return false;
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = errno;
      close(fd);
      errno = e;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return close(fd) == 0;
}

bool unsupported(int e) { return e == EINVAL || e == ENOSYS || e == ENOTSUP; }

}  // namespace

DirectoryOutput::DirectoryOutput(const std::string& destination) : destination_(destination) {
  const detail::Place p = detail::prepare(destination, detail::Kind::Directory);
  std::unique_lock guard(detail::lock());
  for (int attempt = 0; attempt < 100 && temp_.empty(); ++attempt) {
    const std::string t = detail::temporary_name(p);
    if (mkdir(t.c_str(), 0777) == 0) {
      temp_ = t;
    } else if (errno != EEXIST) {
      throw LocationError(p.parent,
                          std::string("cannot create a directory here: ") + std::strerror(errno));
    }
  }
  if (temp_.empty()) throw LocationError(p.parent, "no free temporary name");
  detail::add_temporary(temp_);
  lock_fd_ = open(temp_.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (lock_fd_ < 0 || flock(lock_fd_, LOCK_EX | LOCK_NB) != 0 ||
      !write_all(temp_ + "/" + kMarkerName, kMarkerText)) {
    const std::string why = std::strerror(errno);
    detail::discard(temp_);
    detail::drop_temporary(temp_);
    if (lock_fd_ >= 0) close(lock_fd_);
    throw LocationError(p.parent, "cannot write a temporary directory here: " + why);
  }
}

DirectoryOutput::~DirectoryOutput() {
  std::unique_lock guard(detail::lock());
  if (!committed_) {
    detail::discard(temp_);
    detail::drop_temporary(temp_);
  }
  if (lock_fd_ >= 0) close(lock_fd_);
}

std::string DirectoryOutput::file(std::string_view relative) const {
  const fs::path r(relative);
  bool escapes = r.empty() || r.is_absolute();
  for (const fs::path& part : r) escapes = escapes || part == "..";
  if (escapes) throw std::logic_error("output file name leaves its directory: " + r.string());
  return temp_ + "/" + r.string();
}

void DirectoryOutput::commit() {
  const detail::Place p = detail::place_of(destination_);
  std::unique_lock guard(detail::lock());
  // Re-checked: the destination may have changed during the run.
  detail::check_directory_destination(p);
  const char* from = temp_.c_str();
  const char* to = p.path.c_str();
  if (detail::examine(p.path) == detail::Found::Nothing) {
    if (renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_NOREPLACE) != 0) {
      if (!unsupported(errno) || rename(from, to) != 0)
        throw LocationError(p.path, std::string("cannot be created: ") + std::strerror(errno));
    }
    committed_ = true;
    detail::drop_temporary(temp_);
    return;
  }
  // One step: the new directory takes the old one's place, the old one takes the temporary
  // name (still marked, so a kill now leaves it for the next run to remove).
  if (renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_EXCHANGE) != 0) {
    if (!unsupported(errno))
      throw LocationError(p.path, std::string("cannot be replaced: ") + std::strerror(errno));
    // A file system without RENAME_EXCHANGE: move the old output aside under a temporary name,
    // then put the new one in place (a kill between the two leaves both, under their
    // temporary names, and no output).
    const std::string aside = detail::temporary_name(p);
    if (rename(to, aside.c_str()) != 0 || rename(from, to) != 0)
      throw LocationError(p.path, std::string("cannot be replaced: ") + std::strerror(errno));
    detail::drop_temporary(temp_);
    temp_ = aside;
    detail::add_temporary(temp_);
  }
  committed_ = true;
  detail::discard(temp_);  // the old output
  detail::drop_temporary(temp_);
}

void write_file(const std::string& path, std::string_view content) {
  std::shared_lock guard(detail::lock());
  if (!write_all(path, content))
    throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

void make_directories(const std::string& path) {
  std::shared_lock guard(detail::lock());
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw std::runtime_error("cannot create " + path + ": " + ec.message());
}

}  // namespace bicopter::output
