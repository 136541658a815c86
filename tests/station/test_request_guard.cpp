// Who may read the station and who may drive the rig: the Host, Origin and token checks, and
// the command bodies the station refuses to forward.
#include "station/request_guard.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace {

using bicopter::station::command_problem;
using bicopter::station::RequestGuard;

const std::string kToken = "0123456789abcdef0123456789abcdef";

TEST(RequestGuard, HostMustNameTheStation) {
  const RequestGuard g(kToken, "127.0.0.1", 8470);
  const struct {
    const char* host;
    int status;
  } cases[] = {
      {"127.0.0.1:8470", 200},
      {"localhost:8470", 200},
      {"127.0.0.1:8471", 403},
      {"evil.example:8470", 403},  // DNS rebinding: a foreign name resolving to loopback
      {"", 403},
      {"127.0.0.1", 403},
      {"localhost:8470.evil", 403},
  };
  for (const auto& c : cases) EXPECT_EQ(g.check_read(c.host).status, c.status) << c.host;
}

TEST(RequestGuard, WritesNeedTheOwnOriginAndTheTokenReadsTheOrigin) {
  const RequestGuard g(kToken, "127.0.0.1", 8470);
  const struct {
    const char *host, *origin, *token;
    int status;
  } cases[] = {
      {"127.0.0.1:8470", "http://127.0.0.1:8470", kToken.c_str(), 200},
      {"localhost:8470", "http://localhost:8470", kToken.c_str(), 200},
      {"127.0.0.1:8470", "", kToken.c_str(), 403},  // no Origin: not from a page of ours
      {"127.0.0.1:8470", "null", kToken.c_str(), 403},
      {"127.0.0.1:8470", "http://evil.example", kToken.c_str(), 403},
      {"127.0.0.1:8470", "http://127.0.0.1:9999", kToken.c_str(), 403},
      {"127.0.0.1:8470", "https://127.0.0.1:8470", kToken.c_str(), 403},
      {"127.0.0.1:8470", "http://127.0.0.1:8470", "", 401},
      {"127.0.0.1:8470", "http://127.0.0.1:8470", "0123456789abcdef0123456789abcdee", 401},
      {"127.0.0.1:8470", "http://127.0.0.1:8470", "0123456789abcdef", 401},
      {"evil.example:8470", "http://127.0.0.1:8470", kToken.c_str(), 403},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(g.check_write(c.host, c.origin, c.token).status, c.status)
        << c.host << " " << c.origin << " " << c.token;
    // A parameter read needs the page's own Host and Origin, not the token.
    EXPECT_EQ(g.check_origin(c.host, c.origin).status, c.status == 401 ? 200 : c.status)
        << c.host << " " << c.origin;
  }
}

TEST(RequestGuard, AnotherBindAddressIsAllowedBesideLoopback) {
  const RequestGuard g(kToken, "192.168.1.5", 8000);
  EXPECT_EQ(g.check_read("192.168.1.5:8000").status, 200);
  EXPECT_EQ(g.check_read("127.0.0.1:8000").status, 200);
  EXPECT_EQ(g.check_write("192.168.1.5:8000", "http://192.168.1.5:8000", kToken).status, 200);
  EXPECT_EQ(g.check_write("192.168.1.5:8000", "http://192.168.1.6:8000", kToken).status, 403);
}

TEST(RequestGuard, TokensAreFreshHexNumbers) {
  std::set<std::string> seen;
  for (int i = 0; i < 100; ++i) {
    const std::string t = bicopter::station::new_token();
    ASSERT_EQ(t.size(), 32u);
    EXPECT_EQ(t.find_first_not_of("0123456789abcdef"), std::string::npos) << t;
    seen.insert(t);
  }
  EXPECT_EQ(seen.size(), 100u);
}

TEST(CommandProblem, OnlyOnePrintableLineIsForwarded) {
  const struct {
    std::string body;
    bool forwarded;
  } cases[] = {
      {"arm", true},
      {"traj 0 10 1.7", true},
      {"set kp 12.5", true},
      {std::string(61, 'a'), true},
      {std::string(62, 'a'), false},  // with "*HH" longer than a line
      {"", false},
      {"arm\ndisarm", false},  // a second line
      {"arm\r", false},
      {std::string("arm\0x", 5), false},
      {"caf\xc3\xa9", false},
      {"\x7f", false},
  };
  for (const auto& c : cases)
    EXPECT_EQ(command_problem(c.body).empty(), c.forwarded) << "[" << c.body << "]";
}

}  // namespace
