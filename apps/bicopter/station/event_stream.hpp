// station/event_stream.hpp — the events the station pushes to its pages (Server-Sent Events).
//
// One producer (the link thread) publishes JSON texts; every connected page reads them in
// order from its own position. The last kKeep events are kept, so a page that falls behind
// skips ahead instead of holding the producer (the telemetry never waits for a browser).
#ifndef BICOPTER_STATION_EVENT_STREAM_HPP
#define BICOPTER_STATION_EVENT_STREAM_HPP

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>

namespace bicopter::station {

class EventStream {
 public:
  static constexpr std::size_t kKeep = 512;

  void publish(std::string json);
  /// Appends the SSE text of every event from `next` on to `out` (waiting up to `wait` for
  /// one) and advances `next`; returns the number of events.
  std::size_t read(std::uint64_t& next, std::string& out, std::chrono::milliseconds wait);
  std::uint64_t end() const;  ///< the position after the newest event

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::string> events_;
  std::uint64_t first_ = 0;  ///< position of events_.front()
};

}  // namespace bicopter::station

#endif  // BICOPTER_STATION_EVENT_STREAM_HPP
