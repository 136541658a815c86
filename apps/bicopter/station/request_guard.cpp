#include "station/request_guard.hpp"

#include <cstdio>
#include <random>

#include "link/command.hpp"

namespace bicopter::station {

std::string new_token() {
  std::random_device source;  // getrandom(2) on Linux
  std::string token;
  for (int i = 0; i < 4; ++i) {
    char word[9];
    std::snprintf(word, sizeof word, "%08x", static_cast<unsigned>(source()));
    token += word;
  }
  return token;
}

namespace {

// Compares in time independent of where the strings differ.
bool same_secret(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff |= static_cast<unsigned char>(a[i]) ^ static_cast<unsigned char>(b[i]);
  return diff == 0;
}

}  // namespace

RequestGuard::RequestGuard(std::string token, const std::string& bind_address, int port)
    : token_(std::move(token)) {
  const std::string p = ":" + std::to_string(port);
  hosts_ = {"127.0.0.1" + p, "localhost" + p};
  if (bind_address != "127.0.0.1" && bind_address != "localhost")
    hosts_.push_back(bind_address + p);
}

Verdict RequestGuard::check_read(const std::string& host) const {
  for (const std::string& h : hosts_)
    if (host == h) return {};
  return {403, "refused: the Host header does not name this station"};
}

Verdict RequestGuard::check_origin(const std::string& host, const std::string& origin) const {
  Verdict v = check_read(host);
  if (v.status != 200) return v;
  bool own_origin = false;
  for (const std::string& h : hosts_) own_origin = own_origin || origin == "http://" + h;
  if (!own_origin) return {403, "refused: the request does not come from the station's page"};
  return {};
}

Verdict RequestGuard::check_write(const std::string& host, const std::string& origin,
                                  const std::string& token) const {
  Verdict v = check_origin(host, origin);
  if (v.status != 200) return v;
  if (token.empty()) return {401, "refused: the session token is missing"};
  if (!same_secret(token, token_)) return {401, "refused: wrong session token"};
  return {};
}

std::string command_problem(const std::string& body) {
  if (body.empty()) return "empty command";
  for (const char c : body)
    if (c < 0x20 || c > 0x7e) return "the command holds a control or non-ASCII byte";
  char line[fw::kMaxLine + 8];
  if (fw::frame_command(body.c_str(), line, sizeof line) == 0)
    return "longer than " + std::to_string(fw::kMaxLine - 3) + " characters";
  return {};
}

}  // namespace bicopter::station
