#include "serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace bicopter {
namespace {

speed_t speed_of(int baud) noexcept {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 576000: return B576000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    case 1500000: return B1500000;
    case 2000000: return B2000000;
    default: return B0;
  }
}

// A full output queue is waited for at most 10 x 50 ms: a device that stopped reading fails
// the write instead of stalling the session (and its --duration and signal checks).
constexpr int kWriteWaits = 10;
constexpr int kWriteWaitMs = 50;

}  // namespace

bool SerialPort::supported_baud(int baud) noexcept { return speed_of(baud) != B0; }

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

bool SerialPort::open(const std::string& path, int baud, std::string& error) {
  if (!supported_baud(baud)) {
    error = "unsupported baud rate " + std::to_string(baud);
    return false;
  }
  fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd_ < 0 && (errno == EACCES || errno == EISDIR || errno == EROFS)) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);  // a read-only recording
  }
  if (fd_ < 0) {
    error = std::strerror(errno);
    return false;
  }
  termios t{};
  if (::tcgetattr(fd_, &t) != 0) {
    if (errno == ENOTTY) return true;  // a FIFO or a file: read as it is
    error = std::string("tcgetattr: ") + std::strerror(errno);
    return false;
  }
  terminal_ = true;
  ::cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
  t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  if (::cfsetispeed(&t, speed_of(baud)) != 0 || ::cfsetospeed(&t, speed_of(baud)) != 0 ||
      ::tcsetattr(fd_, TCSANOW, &t) != 0) {
    error = std::string("cannot configure the port: ") + std::strerror(errno);
    return false;
  }
  ::tcflush(fd_, TCIFLUSH);  // stale bytes from before we listened
  return true;
}

long SerialPort::read_some(std::uint8_t* data, std::size_t size) noexcept {
  const ssize_t n = ::read(fd_, data, size);
  if (n > 0) return static_cast<long>(n);
  if (n == 0) return terminal_ ? 0 : -1;  // a terminal in raw mode with VMIN 0: nothing yet
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0;
  return -1;  // EIO: the other end hung up (a pseudo-terminal's master closed)
}

bool SerialPort::write_all(const char* data, std::size_t size) noexcept {
  if (!terminal_) return false;
  std::size_t done = 0;
  int waits = 0;
  while (done < size) {
    const ssize_t n = ::write(fd_, data + done, size - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EINTR) && waits++ < kWriteWaits) {
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, kWriteWaitMs) < 0 && errno != EINTR) return false;
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace bicopter
