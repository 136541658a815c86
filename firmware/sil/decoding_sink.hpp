// sil/decoding_sink.hpp — the host end of the link in-process: a ByteSink that decodes the
// firmware's frames with the link codec (fw::FrameDecoder) as `bicopter rig` does.
#ifndef FW_SIL_DECODING_SINK_HPP
#define FW_SIL_DECODING_SINK_HPP

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/ports.hpp"
#include "link/telemetry.hpp"

namespace fw::sil {

class DecodingSink final : public ByteSink {
 public:
  void write(const std::uint8_t* data, std::size_t size) noexcept override {
    for (std::size_t i = 0; i < size; ++i) {
      decoder_.feed(data[i]);
      Frame f;
      while (decoder_.take(f)) {
        Telemetry t;
        Ack a;
        if (decode_telemetry(f, t)) {
          last_telemetry_ = t;
          ++telemetry_frames_;
        } else if (decode_ack(f, a)) {
          acks_.push_back(a);  // host-side test code: a failed allocation may terminate
        }
      }
    }
  }
  const std::vector<Ack>& acks() const noexcept { return acks_; }
  const Telemetry& last_telemetry() const noexcept { return last_telemetry_; }
  std::size_t telemetry_frames() const noexcept { return telemetry_frames_; }
  const DecoderStats& stats() const noexcept { return decoder_.stats(); }

 private:
  FrameDecoder decoder_;
  std::vector<Ack> acks_;
  Telemetry last_telemetry_{};
  std::size_t telemetry_frames_ = 0;
};

}  // namespace fw::sil

#endif  // FW_SIL_DECODING_SINK_HPP
