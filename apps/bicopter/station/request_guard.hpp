// station/request_guard.hpp — who may read the station and who may drive the rig.
//
// Every request must name the station itself in its Host header (a page on another site that
// resolves its own name to 127.0.0.1 — DNS rebinding — is refused). A state-changing request
// must also come from the station's own page (the Origin header, which browsers always send
// on a cross-origin POST and which a page cannot forge) and carry the session's token, a
// random 128-bit number printed only in the terminal. The page adds its own confirmation
// dialog; the firmware still validates and may refuse every command.
#ifndef BICOPTER_STATION_REQUEST_GUARD_HPP
#define BICOPTER_STATION_REQUEST_GUARD_HPP

#include <string>
#include <vector>

namespace bicopter::station {

/// 32 lower-case hex digits from the system's random source.
std::string new_token();

struct Verdict {
  int status = 200;  ///< 200 allowed, else the HTTP status to answer with
  std::string reason;
};

class RequestGuard {
 public:
  /// `bind_address` and `port` are where the server listens; loopback names are always allowed.
  RequestGuard(std::string token, const std::string& bind_address, int port);

  Verdict check_read(const std::string& host) const;
  /// A request from the station's own page that changes nothing on the rig (a parameter
  /// read): Host and Origin, no token.
  Verdict check_origin(const std::string& host, const std::string& origin) const;
  Verdict check_write(const std::string& host, const std::string& origin,
                      const std::string& token) const;
  const std::vector<std::string>& hosts() const noexcept { return hosts_; }
  const std::string& token() const noexcept { return token_; }

 private:
  std::string token_;
  std::vector<std::string> hosts_;  ///< "name:port" the station answers to
};

/// Why a command body may not be forwarded ("" when it may): empty, too long for one framed
/// line, or holding a byte outside printable ASCII (which could split it into two lines).
std::string command_problem(const std::string& body);

}  // namespace bicopter::station

#endif  // BICOPTER_STATION_REQUEST_GUARD_HPP
