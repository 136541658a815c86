// station/rig_link.hpp — the station's side of the firmware link: one reader thread.
//
// The thread reads the serial port, decodes frames with the firmware's codec (link/telemetry),
// publishes every telemetry, rule-degrees and parameter frame and every acknowledgement as an
// event for the pages, counts lost
// and corrupted frames and writes the recording when one runs. Commands are framed with the
// link's CRC-8 and written as they come; the firmware validates each one. The link never sends
// anything on its own: a `ping` goes out only when a page asks for it (heartbeats are the
// page's, so the firmware's link timeout trips when the page is gone).
#ifndef BICOPTER_STATION_RIG_LINK_HPP
#define BICOPTER_STATION_RIG_LINK_HPP

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "link/telemetry.hpp"
#include "serial_port.hpp"
#include "station/event_stream.hpp"
#include "telemetry_csv.hpp"

namespace bicopter::station {

class RigLink {
 public:
  explicit RigLink(EventStream& events) : events_(events) {}
  ~RigLink();
  RigLink(const RigLink&) = delete;
  RigLink& operator=(const RigLink&) = delete;

  /// Opens the port (false with `error` when it cannot) and starts the reader thread.
  bool open(const std::string& path, int baud, std::string& error);
  /// Stops the thread and commits a recording in progress (its error is returned, "" if none).
  std::string close();

  /// Frames and writes one command line; false when the port refuses it.
  bool send(const std::string& body);
  bool writable() const noexcept { return port_.is_terminal(); }
  /// Sends `get NAME` for every parameter of the firmware's table; the values come back as
  /// "param" events. False when the port refused a line.
  bool read_params();

  /// Starts recording to `path` (throws like output::FileOutput) / stops and commits it.
  void start_recording(const std::string& path);
  /// The committed file and its rows, "" when nothing was recording; throws on a failed commit.
  std::string stop_recording(long& rows);

  /// {"frames":..,"bad_crc":..,...} — the counters, for the status request.
  std::string counters_json() const;

 private:
  void run();
  void on_frame(const fw::Frame& f);

  EventStream& events_;
  SerialPort port_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::mutex write_mutex_;  ///< one command line at a time on the wire
  mutable std::mutex state_mutex_;
  fw::FrameDecoder decoder_;  ///< reader thread only; stats copied under state_mutex_
  fw::DecoderStats stats_{};
  bool have_frame_ = false, closed_ = false;
  fw::Telemetry last_{};
  std::uint32_t lost_ = 0, acks_ = 0, sent_ = 0, send_errors_ = 0;
  std::uint32_t lost_degrees_ = 0;  ///< rule-degrees frames missing behind a TSK telemetry frame
  bool degrees_seen_ = false;       ///< the last telemetry frame's degrees arrived
  std::unique_ptr<TelemetryCsv> recording_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace bicopter::station

#endif  // BICOPTER_STATION_RIG_LINK_HPP
