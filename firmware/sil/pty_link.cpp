#include "pty_link.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace fw::sil {

namespace {
constexpr int kMaxQueued = 2048;  // bytes the client has not read yet before frames drop
}

PtyLink::~PtyLink() {
  if (slave_ >= 0) ::close(slave_);
  if (master_ >= 0) ::close(master_);
}

bool PtyLink::open(std::string& error) {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
    error = std::string("cannot create a pseudo-terminal: ") + std::strerror(errno);
    return false;
  }
  const char* name = ::ptsname(master_);
  if (name == nullptr) {
    error = std::string("ptsname: ") + std::strerror(errno);
    return false;
  }
  slave_path_ = name;
  slave_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
  termios t{};
  if (slave_ < 0 || ::tcgetattr(slave_, &t) != 0) {
    error = slave_path_ + ": " + std::strerror(errno);
    return false;
  }
  ::cfmakeraw(&t);
  if (::tcsetattr(slave_, TCSANOW, &t) != 0) {
    error = slave_path_ + ": " + std::strerror(errno);
    return false;
  }
  const int flags = ::fcntl(master_, F_GETFL);
  ::fcntl(master_, F_SETFL, flags | O_NONBLOCK);
  return true;
}

void PtyLink::write(const std::uint8_t* data, std::size_t size) noexcept {
  ++count_;
  int queued = 0;
  if (::ioctl(slave_, FIONREAD, &queued) != 0 || queued > kMaxQueued) {
    ++dropped_;
    return;
  }
  std::uint8_t frame[64];
  const std::uint8_t* out = data;
  if (corrupt_every_ != 0 && count_ % corrupt_every_ == 0 && size <= sizeof frame && size > 4) {
    std::memcpy(frame, data, size);
    frame[4 + count_ % (size - 4)] ^= static_cast<std::uint8_t>(1u << (count_ % 8));
    out = frame;
    ++corrupted_;
  }
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(master_, out + done, size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;  // full after all: the rest is lost, as on a UART
    }
  }
  if (done == size) ++written_;
}

std::size_t PtyLink::read(std::uint8_t* data, std::size_t size) noexcept {
  const ssize_t n = ::read(master_, data, size);
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

}  // namespace fw::sil
