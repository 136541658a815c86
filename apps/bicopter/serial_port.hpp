// serial_port.hpp — a serial device opened raw (termios) for `bicopter rig`; POSIX only.
//
// open() configures a terminal device for binary traffic: raw mode (no echo, no line editing,
// no CR/LF translation, no flow control), 8N1, the given baud rate, non-blocking reads, and
// discards whatever was waiting in the input queue. A device that is not a terminal (a FIFO,
// a recorded byte stream in a file) is read as it is and never written to.
#ifndef BICOPTER_SERIAL_PORT_HPP
#define BICOPTER_SERIAL_PORT_HPP

#include <cstddef>
#include <cstdint>
#include <string>

namespace bicopter {

class SerialPort {
 public:
  SerialPort() = default;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  ~SerialPort();

  /// Opens `path` at `baud`; false with a message in `error` when it cannot.
  bool open(const std::string& path, int baud, std::string& error);
  bool is_terminal() const noexcept { return terminal_; }
  int fd() const noexcept { return fd_; }

  /// Reads what is available (0 when nothing is); -1 when the device is gone (EOF of a FIFO or
  /// a file, EIO). A hung-up terminal may also read 0: poll() then reports POLLHUP.
  long read_some(std::uint8_t* data, std::size_t size) noexcept;
  /// Writes everything, waiting up to 0.5 s in all while the output queue is full; false on an
  /// error or when the queue stays full.
  bool write_all(const char* data, std::size_t size) noexcept;

  /// True if `baud` is a rate the termios interface can set.
  static bool supported_baud(int baud) noexcept;

 private:
  int fd_ = -1;
  bool terminal_ = false;
};

}  // namespace bicopter

#endif  // BICOPTER_SERIAL_PORT_HPP
