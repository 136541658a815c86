// The station's event stream: every reader sees every event in order, a reader that fell
// behind skips to the oldest kept event, and a reader that is up to date waits.
#include "station/event_stream.hpp"

#include <gtest/gtest.h>

#include <string>
#include <thread>

namespace {

using bicopter::station::EventStream;
using namespace std::chrono_literals;

TEST(EventStream, ReadersSeeEveryEventInOrder) {
  EventStream s;
  std::uint64_t a = s.end(), b = s.end();
  s.publish("1");
  s.publish("2");
  std::string out;
  EXPECT_EQ(s.read(a, out, 0ms), 2u);
  EXPECT_EQ(out, "data: 1\n\ndata: 2\n\n");
  s.publish("3");
  out.clear();
  EXPECT_EQ(s.read(b, out, 0ms), 3u);
  EXPECT_EQ(out, "data: 1\n\ndata: 2\n\ndata: 3\n\n");
  out.clear();
  EXPECT_EQ(s.read(a, out, 0ms), 1u);
  EXPECT_EQ(out, "data: 3\n\n");
}

TEST(EventStream, ALateReaderSkipsToTheOldestKeptEvent) {
  EventStream s;
  std::uint64_t late = 0;
  for (std::size_t i = 0; i < EventStream::kKeep + 10; ++i) s.publish(std::to_string(i));
  std::string out;
  EXPECT_EQ(s.read(late, out, 0ms), EventStream::kKeep);
  EXPECT_EQ(out.substr(0, 10), "data: 10\n\n");
  EXPECT_EQ(late, EventStream::kKeep + 10);
}

TEST(EventStream, AnUpToDateReaderWaitsForTheNextEvent) {
  EventStream s;
  std::uint64_t next = s.end();
  std::string out;
  EXPECT_EQ(s.read(next, out, 1ms), 0u);
  EXPECT_TRUE(out.empty());
  std::thread producer([&] { s.publish("x"); });
  EXPECT_EQ(s.read(next, out, 5000ms), 1u);
  producer.join();
  EXPECT_EQ(out, "data: x\n\n");
}

}  // namespace
