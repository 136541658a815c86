// file_output.cpp — see file_output.hpp.
#include "bicopter/output/file_output.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <mutex>

#include "bicopter/output/location.hpp"
#include "detail.hpp"

namespace bicopter::output {

FileOutput::FileOutput(const std::string& destination) : destination_(destination) {
  const detail::Place p = detail::prepare(destination, detail::Kind::File);
  std::unique_lock guard(detail::lock());
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    const std::string t = detail::temporary_name(p);
    fd = open(t.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) {
      temp_ = t;
    } else if (errno != EEXIST) {
      throw LocationError(p.parent,
                          std::string("cannot create a file here: ") + std::strerror(errno));
    }
  }
  if (fd < 0) throw LocationError(p.parent, "no free temporary name");
  detail::add_temporary(temp_);
  // The lock tells a later run that this temporary is alive (location.cpp).
  file_ = flock(fd, LOCK_EX | LOCK_NB) == 0 ? fdopen(fd, "w") : nullptr;
  if (file_ == nullptr) {
    const std::string why = std::strerror(errno);
    close(fd);
    detail::discard(temp_);
    detail::drop_temporary(temp_);
    throw LocationError(p.parent, "cannot write a temporary file here: " + why);
  }
}

FileOutput::~FileOutput() {
  std::unique_lock guard(detail::lock());
  if (file_ != nullptr) {
    std::fclose(file_);
    detail::discard(temp_);
    detail::drop_temporary(temp_);
  }
}

void FileOutput::write(std::string_view text) {
  std::shared_lock guard(detail::lock());
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size())
    throw std::runtime_error("cannot write " + temp_ + ": " + std::strerror(errno));
}

void FileOutput::commit() {
  const detail::Place p = detail::place_of(destination_);
  std::unique_lock guard(detail::lock());
  if (std::fflush(file_) != 0 || std::ferror(file_) != 0 || fsync(fileno(file_)) != 0)
    throw std::runtime_error("cannot write " + temp_ + ": " + std::strerror(errno));
  detail::check_file_destination(p);  // re-checked: it may have changed meanwhile
  // rename() replaces a regular file in one step and never follows a symbolic link.
  if (rename(temp_.c_str(), p.path.c_str()) != 0)
    throw LocationError(p.path, std::string("cannot be replaced: ") + std::strerror(errno));
  detail::drop_temporary(temp_);
  std::fclose(file_);  // releases the lock, after the rename
  file_ = nullptr;
}

void replace_file(const std::string& destination, std::string_view content) {
  FileOutput f(destination);
  f.write(content);
  f.commit();
}

}  // namespace bicopter::output
