// sil/pty_link.hpp — the firmware's serial port as a pseudo-terminal (POSIX), for SIL.
//
// open() creates a master/slave pair (posix_openpt, grantpt, unlockpt, ptsname), puts the
// slave in raw mode and keeps it open, so the line discipline never edits the binary frames
// and the master stays usable while no client is attached. `bicopter rig --port <slave>` is
// the other end. As a ByteSink it writes whole frames or nothing: when the client has not
// read the last 2 KiB the frame is dropped (bytes on a UART nobody listens to are lost too),
// so a client never receives a torn frame. Optionally every Nth frame gets one bit flipped,
// to exercise the client's rejection of corrupted frames.
#ifndef FW_SIL_PTY_LINK_HPP
#define FW_SIL_PTY_LINK_HPP

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/ports.hpp"

namespace fw::sil {

class PtyLink final : public ByteSink {
 public:
  PtyLink() = default;
  PtyLink(const PtyLink&) = delete;
  PtyLink& operator=(const PtyLink&) = delete;
  ~PtyLink();

  /// Creates the pair; false with a message in `error`.
  bool open(std::string& error);
  const std::string& slave_path() const noexcept { return slave_path_; }

  /// Flip one bit in every `n`th frame written (0: never).
  void corrupt_every(std::uint32_t n) noexcept { corrupt_every_ = n; }

  void write(const std::uint8_t* data, std::size_t size) noexcept override;
  /// Reads what the client sent (0 when nothing); never blocks.
  std::size_t read(std::uint8_t* data, std::size_t size) noexcept;

  std::uint64_t frames_written() const noexcept { return written_; }
  std::uint64_t frames_dropped() const noexcept { return dropped_; }
  std::uint64_t frames_corrupted() const noexcept { return corrupted_; }

 private:
  int master_ = -1, slave_ = -1;
  std::string slave_path_;
  std::uint32_t corrupt_every_ = 0;
  std::uint64_t count_ = 0, written_ = 0, dropped_ = 0, corrupted_ = 0;
};

}  // namespace fw::sil

#endif  // FW_SIL_PTY_LINK_HPP
