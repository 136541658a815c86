// `bicopter rig` stays responsive whatever the port does: against a pseudo-terminal flooded
// with telemetry frames as fast as the kernel takes them (a wrong baud rate streams bytes
// without pause too), --duration and SIGINT/SIGTERM end the session within 1 s; a hang-up
// of the other end ends it within 1 s; the CSV rows received so far are kept every time.
// --send refuses control characters.
// The deadlines are behaviour (the session ends), not speed: a hung rig never ends at all.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "child_process.hpp"
#include "link/telemetry.hpp"

#ifndef BICOPTER_EXE
#error "BICOPTER_EXE must name the bicopter program"
#endif

namespace {

using Clock = std::chrono::steady_clock;
using fw::test::Child;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// A pseudo-terminal whose master end a thread fills with consecutive telemetry frames until
// stopped or hung up; the slave is held open in raw mode, as a serial adapter's would be.
class FloodingPty {
 public:
  FloodingPty() {
    // Close-on-exec: a copy inherited by rig would keep the master open after hang_up().
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) return;
    ::fcntl(master_, F_SETFD, FD_CLOEXEC);
    slave_path_ = ::ptsname(master_);
    slave_ = ::open(slave_path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    termios t{};
    if (slave_ < 0 || ::tcgetattr(slave_, &t) != 0) return;
    ::cfmakeraw(&t);
    ::tcsetattr(slave_, TCSANOW, &t);
    ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
    writer_ = std::thread([this] { flood(); });
  }
  ~FloodingPty() {
    hang_up();
    if (slave_ >= 0) ::close(slave_);
  }
  const std::string& slave_path() const { return slave_path_; }
  std::uint64_t bytes_written() const { return written_; }

  /// Ends the flood; the line stays open and quiet.
  void stop_flood() {
    stop_ = true;
    if (writer_.joinable()) writer_.join();
  }
  /// Closes the master end: the slave side sees POLLHUP and reads 0 (or fails with EIO while
  /// the kernel is still hanging it up).
  void hang_up() {
    stop_flood();
    if (master_ >= 0) ::close(master_);
    master_ = -1;
  }

 private:
  void flood() {
    std::vector<std::uint8_t> block;
    fw::Telemetry t;
    std::uint8_t frame[fw::kTelemetryFrameSize];
    while (!stop_) {
      block.clear();
      for (int i = 0; i < 256; ++i) {
        ++t.seq;
        t.time_ms += 20;
        const std::size_t n = fw::encode_telemetry(t, frame);
        block.insert(block.end(), frame, frame + n);
      }
      std::size_t done = 0;
      while (!stop_ && done < block.size()) {
        const ssize_t n = ::write(master_, block.data() + done, block.size() - done);
        if (n > 0) {
          done += static_cast<std::size_t>(n);
          written_ += static_cast<std::uint64_t>(n);
        } else {
          pollfd p{master_, POLLOUT, 0};
          ::poll(&p, 1, 10);
        }
      }
    }
  }

  int master_ = -1, slave_ = -1;
  std::string slave_path_;
  std::thread writer_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> written_{0};
};

std::string temp_path(const char* name) {
  return std::string(::testing::TempDir()) + "/" + name + "_" + std::to_string(::getpid());
}

std::size_t csv_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) ++n;
  return n > 0 ? n - 1 : 0;  // without the header
}

Child start_rig(const std::string& port, const std::string& csv,
                const std::vector<std::string>& extra) {
  std::vector<std::string> args = {BICOPTER_EXE, "rig",         "--port", port,     "--csv",
                                   csv,          "--heartbeat", "0",      "--quiet"};
  args.insert(args.end(), extra.begin(), extra.end());
  return fw::test::spawn(args);
}

// Waits until rig has taken some of the flood (its CSV grows under the temporary name).
void wait_for_traffic(const FloodingPty& pty) {
  const std::uint64_t before = pty.bytes_written();
  const Clock::time_point t0 = Clock::now();
  while (pty.bytes_written() < before + 100000 && seconds_since(t0) < 5.0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
}

TEST(RigPty, FloodEndsAtDuration) {
  FloodingPty pty;
  ASSERT_FALSE(pty.slave_path().empty());
  const std::string csv = temp_path("rig_flood_duration.csv");
  const Clock::time_point t0 = Clock::now();
  Child rig = start_rig(pty.slave_path(), csv, {"--duration", "0.5"});
  ASSERT_GT(rig.pid, 0);
  const std::string summary = fw::test::read_until(rig.out, "\n", 5000);
  const int code = fw::test::wait_exit(rig.pid, 5000);
  const double elapsed = seconds_since(t0);
  ::close(rig.out);
  EXPECT_EQ(code, 0) << summary;
  EXPECT_LT(elapsed, 0.5 + 1.0) << summary;
  // A flood: more than the fastest baud rate rig supports (2 Mbaud, 200 kB/s) carries in 0.5 s.
  EXPECT_GT(pty.bytes_written(), 100000u);
  EXPECT_GT(csv_rows(csv), 100u) << summary;
  std::remove(csv.c_str());
}

class RigSignal : public ::testing::TestWithParam<int> {};

TEST_P(RigSignal, FloodEndsWithinOneSecondOfTheSignal) {
  FloodingPty pty;
  ASSERT_FALSE(pty.slave_path().empty());
  const std::string csv = temp_path("rig_flood_signal.csv");
  Child rig = start_rig(pty.slave_path(), csv, {});
  ASSERT_GT(rig.pid, 0);
  wait_for_traffic(pty);
  const Clock::time_point t0 = Clock::now();
  ASSERT_EQ(::kill(rig.pid, GetParam()), 0);
  const int code = fw::test::wait_exit(rig.pid, 5000);
  const double elapsed = seconds_since(t0);
  const std::string summary = fw::test::read_until(rig.out, "\n", 1000);
  ::close(rig.out);
  EXPECT_EQ(code, 0) << summary;  // the way to end a session without --duration
  EXPECT_LT(elapsed, 1.0) << summary;
  EXPECT_NE(summary.find("rig: frames_ok="), std::string::npos) << summary;
  EXPECT_GT(csv_rows(csv), 100u) << summary;
  std::remove(csv.c_str());
}

INSTANTIATE_TEST_SUITE_P(SigintAndSigterm, RigSignal, ::testing::Values(SIGINT, SIGTERM));

// Hung up in the middle of the flood, or after the line has been quiet for a while (then the
// hang-up is complete before rig reads: POLLHUP and reads of 0, no EIO).
class RigHangUp : public ::testing::TestWithParam<bool> {};

TEST_P(RigHangUp, EndsTheSessionAndKeepsTheCsv) {
  FloodingPty pty;
  ASSERT_FALSE(pty.slave_path().empty());
  const std::string csv = temp_path("rig_hangup.csv");
  Child rig = start_rig(pty.slave_path(), csv, {"--duration", "60"});
  ASSERT_GT(rig.pid, 0);
  wait_for_traffic(pty);
  if (GetParam()) {
    pty.stop_flood();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  const Clock::time_point t0 = Clock::now();
  pty.hang_up();
  const int code = fw::test::wait_exit(rig.pid, 5000);
  const double elapsed = seconds_since(t0);
  const std::string summary = fw::test::read_until(rig.out, "\n", 1000);
  ::close(rig.out);
  EXPECT_EQ(code, 0) << summary;
  EXPECT_LT(elapsed, 1.0) << summary;
  EXPECT_NE(summary.find("(port closed)"), std::string::npos) << summary;
  EXPECT_GT(csv_rows(csv), 100u) << summary;
  std::remove(csv.c_str());
}

INSTANTIATE_TEST_SUITE_P(DuringTheFloodAndOnAQuietLine, RigHangUp, ::testing::Bool());

// A --send body with a control character is bad input (exit 2, nothing opened or sent): a
// newline in it would be a second command the user never wrote as one.
TEST(RigSend, RefusesControlCharacters) {
  FloodingPty pty;
  ASSERT_FALSE(pty.slave_path().empty());
  const std::string csv = temp_path("rig_send.csv");
  for (const char* body : {"arm\ndisarm", "arm\x1b[A", "traj\t0 10 1.7"}) {
    Child rig = start_rig(pty.slave_path(), csv, {"--duration", "5", "--send", body});
    ASSERT_GT(rig.pid, 0);
    const int code = fw::test::wait_exit(rig.pid, 3000);
    ::close(rig.out);
    EXPECT_EQ(code, 2) << body;
    std::ifstream written(csv);
    EXPECT_FALSE(written.good()) << body;  // refused before the session began
  }
}

}  // namespace
