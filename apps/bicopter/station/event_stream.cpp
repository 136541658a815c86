#include "station/event_stream.hpp"

namespace bicopter::station {

void EventStream::publish(std::string json) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(std::move(json));
    if (events_.size() > kKeep) {
      events_.pop_front();
      ++first_;
    }
  }
  changed_.notify_all();
}

std::size_t EventStream::read(std::uint64_t& next, std::string& out,
                              std::chrono::milliseconds wait) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait_for(lock, wait, [&] { return first_ + events_.size() > next; });
  if (next < first_) next = first_;
  std::size_t n = 0;
  for (; next < first_ + events_.size(); ++next, ++n) {
    out += "data: ";
    out += events_[next - first_];
    out += "\n\n";
  }
  return n;
}

std::uint64_t EventStream::end() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return first_ + events_.size();
}

}  // namespace bicopter::station
