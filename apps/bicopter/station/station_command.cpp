#include "station/station_command.hpp"

#include <httplib.h>
#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "baud_option.hpp"
#include "bicopter/diagnostic.hpp"
#include "bicopter/report/exit_code.hpp"
#include "station/event_stream.hpp"
#include "station/firmware_tables.hpp"
#include "station/request_guard.hpp"
#include "station/rig_link.hpp"
#include "station/sil_process.hpp"
#include "station/web_assets.hpp"

namespace bicopter {
namespace {

namespace fs = std::filesystem;
using station::RigLink;

// The rig, the SIL program or the socket cannot be used: said on stderr, exit code 1.
struct Unavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", c);
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

struct Run {
  std::string name;  ///< as given on the command line
  fs::path trace;
};

// A run is a directory holding trace.csv, or a CSV file (a recording, a trace).
std::vector<Run> find_runs(const std::vector<std::string>& args) {
  std::vector<Run> runs;
  std::vector<bicopter::Diagnostic> problems;
  for (const std::string& a : args) {
    std::error_code ec;
    const fs::path p = fs::is_directory(a, ec) ? fs::path(a) / "trace.csv" : fs::path(a);
    if (!fs::is_regular_file(p, ec)) {
      problems.push_back({{a, 1, 1},
                          fs::is_directory(a, ec) ? "no trace.csv in this run directory"
                                                  : "no such run or CSV file"});
      continue;
    }
    runs.push_back({a, p});
  }
  if (!problems.empty()) throw bicopter::InputError(problems);
  return runs;
}

std::string recording_name(const std::string& dir) {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char name[64];
  std::strftime(name, sizeof name, "station-%Y%m%d-%H%M%S.csv", &utc);
  return (fs::path(dir) / name).string();
}

void answer(httplib::Response& res, int status, const std::string& json) {
  res.status = status;
  res.set_content(json, "application/json");
}

// A body with its length is sent as it is: cpp-httplib compresses set_content() bodies with
// brotli at its default (highest) quality, 0.8 s for a 330 kB trace, for nothing on loopback.
void send_uncompressed(httplib::Response& res, std::string body, const char* type) {
  auto shared = std::make_shared<const std::string>(std::move(body));
  res.set_content_provider(
      shared->size(), type,
      [shared](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
        return sink.write(shared->data() + offset, length);
      });
}

void refuse(httplib::Response& res, int status, const std::string& reason) {
  answer(res, status, "{\"error\":" + json_string(reason) + "}");
}

constexpr const char* kParamsReadPath = "/api/params/read";

class Station {
 public:
  Station(const StationOptions& o, std::vector<Run> runs) : o_(o), runs_(std::move(runs)) {}

  void open_rig() {
    std::string error, device = o_.port;
    if (o_.sil) {
      std::vector<std::string> args = {"--speed", std::to_string(o_.sil_speed)};
      if (o_.sil_corrupt > 0)
        args.insert(args.end(), {"--corrupt", std::to_string(o_.sil_corrupt)});
      sil_ = std::make_unique<station::SilProcess>();
      const std::string program =
          o_.sil_program.empty() ? station::default_sil_program() : o_.sil_program;
      device = sil_->start(program, args, error);
      if (device.empty()) throw Unavailable(error);
    }
    if (device.empty()) return;
    link_ = std::make_unique<RigLink>(events_);
    if (!link_->open(device, o_.baud, error))
      throw Unavailable("cannot open " + device + ": " + error);
    source_ = o_.sil ? "SIL rig on " + device : device;
  }

  int serve() {
    const int port = o_.http_port == 0
                         ? server_.bind_to_any_port(o_.listen)
                         : (server_.bind_to_port(o_.listen, o_.http_port) ? o_.http_port : -1);
    if (port < 0)
      throw Unavailable("cannot listen on " + o_.listen + ":" + std::to_string(o_.http_port));
    guard_ = std::make_unique<station::RequestGuard>(station::new_token(), o_.listen, port);
    routes();
    std::printf("station: http://%s:%d/\nstation: token %s\n", o_.listen.c_str(), port,
                guard_->token().c_str());
    if (!source_.empty()) std::printf("station: rig %s\n", source_.c_str());
    std::fflush(stdout);
    server_.listen_after_bind();
    return 0;
  }

  void stop() {
    stopping_ = true;
    server_.stop();
  }

  /// Stops the link and commits a recording in progress; false when that fails.
  bool finish() {
    if (!link_) return true;
    const std::string error = link_->close();
    if (!error.empty()) std::fprintf(stderr, "bicopter station: %s\n", error.c_str());
    return error.empty();
  }

 private:
  std::string info_json() const {
    std::string runs = "[";
    for (std::size_t i = 0; i < runs_.size(); ++i)
      runs += (i ? "," : "") + std::string("{\"id\":") + std::to_string(i) +
              ",\"name\":" + json_string(runs_[i].name) + "}";
    runs += "]";
    return "{\"live\":" + std::string(link_ ? "true" : "false") +
           ",\"writable\":" + (link_ && link_->writable() ? "true" : "false") +
           ",\"source\":" + json_string(source_) + ",\"runs\":" + runs +
           ",\"params\":" + station::params_json() +
           ",\"controllers\":" + station::controllers_json() + "}";
  }

  // The Host check of every request, the Origin check of every POST and the token check of
  // every POST but the parameter read (which changes nothing on the rig).
  httplib::Server::HandlerResponse screen(const httplib::Request& req, httplib::Response& res) {
    res.set_header("Cache-Control", "no-store");
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_header("X-Frame-Options", "DENY");
    const std::string host = req.get_header_value("Host");
    const std::string origin = req.get_header_value("Origin");
    const station::Verdict v =
        req.method == "GET" || req.method == "HEAD" ? guard_->check_read(host)
        : req.path == kParamsReadPath
            ? guard_->check_origin(host, origin)
            : guard_->check_write(host, origin, req.get_header_value("X-Station-Token"));
    if (v.status == 200) return httplib::Server::HandlerResponse::Unhandled;
    refuse(res, v.status, v.reason);
    return httplib::Server::HandlerResponse::Handled;
  }

  void routes() {
    server_.set_pre_routing_handler(
        [this](const httplib::Request& req, httplib::Response& res) { return screen(req, res); });
    for (std::size_t i = 0; i < station::kWebAssetCount; ++i) {
      const station::WebAsset& a = station::kWebAssets[i];
      const std::string path = std::string(a.path) == "/index.html" ? "/" : a.path;
      server_.Get(path, [&a](const httplib::Request&, httplib::Response& res) {
        send_uncompressed(res, std::string(reinterpret_cast<const char*>(a.data), a.size),
                          a.content_type);
      });
    }
    server_.Get("/api/info", [this](const httplib::Request&, httplib::Response& res) {
      answer(res, 200, info_json());
    });
    server_.Get("/api/counters", [this](const httplib::Request&, httplib::Response& res) {
      answer(res, link_ ? 200 : 409, link_ ? link_->counters_json() : "{}");
    });
    server_.Get(R"(/api/runs/(\d+))", [this](const httplib::Request& req, httplib::Response& res) {
      const std::size_t id = std::stoul(req.matches[1]);
      if (id >= runs_.size()) return refuse(res, 404, "no such run");
      std::ifstream in(runs_[id].trace, std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      if (!in) return refuse(res, 500, "cannot read " + runs_[id].trace.string());
      send_uncompressed(res, text.str(), "text/csv; charset=utf-8");
    });
    server_.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
      res.set_header("X-Accel-Buffering", "no");
      res.set_chunked_content_provider(
          "text/event-stream",
          [this, next = events_.end()](std::size_t, httplib::DataSink& sink) mutable {
            std::string out;
            if (events_.read(next, out, std::chrono::milliseconds(250)) == 0)
              out = ": idle\n\n";  // a comment line: finds a closed connection
            return !stopping_ && sink.write(out.data(), out.size());
          });
    });
    server_.Post("/api/command", [this](const httplib::Request& req, httplib::Response& res) {
      if (!link_ || !link_->writable()) return refuse(res, 409, "no rig to command");
      const std::string problem = station::command_problem(req.body);
      if (!problem.empty()) return refuse(res, 400, problem);
      if (!link_->send(req.body)) return refuse(res, 502, "the port refused the command");
      answer(res, 202, "{\"sent\":" + json_string(req.body) + "}");
    });
    server_.Post(kParamsReadPath, [this](const httplib::Request&, httplib::Response& res) {
      if (!link_ || !link_->writable()) return refuse(res, 409, "no rig to read");
      if (!link_->read_params()) return refuse(res, 502, "the port refused the read");
      answer(res, 202, "{\"sent\":\"get\"}");
    });
    server_.Post("/api/alive", [this](const httplib::Request&, httplib::Response& res) {
      if (!link_ || !link_->writable()) return refuse(res, 409, "no rig to command");
      if (!link_->send("ping")) return refuse(res, 502, "the port refused the heartbeat");
      answer(res, 202, "{\"sent\":\"ping\"}");
    });
    server_.Post("/api/record/start", [this](const httplib::Request&, httplib::Response& res) {
      if (!link_) return refuse(res, 409, "no rig to record");
      const std::string path = recording_name(o_.record_dir);
      link_->start_recording(path);  // throws: answered by the exception handler
      answer(res, 200, "{\"recording\":" + json_string(path) + "}");
    });
    server_.Post("/api/record/stop", [this](const httplib::Request&, httplib::Response& res) {
      if (!link_) return refuse(res, 409, "no rig to record");
      long rows = 0;
      const std::string path = link_->stop_recording(rows);
      answer(res, 200,
             "{\"saved\":" + json_string(path) + ",\"rows\":" + std::to_string(rows) + "}");
    });
    server_.set_exception_handler(
        [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
          try {
            std::rethrow_exception(ep);
          } catch (const std::exception& e) {
            refuse(res, 500, e.what());
          }
        });
  }

  const StationOptions& o_;
  std::vector<Run> runs_;
  station::EventStream events_;
  std::unique_ptr<station::SilProcess> sil_;
  std::unique_ptr<RigLink> link_;
  std::string source_;
  httplib::Server server_;
  std::unique_ptr<station::RequestGuard> guard_;
  std::atomic<bool> stopping_{false};
};

}  // namespace

Command register_station(CLI::App& parent) {
  auto options = std::make_shared<StationOptions>();
  StationOptions& o = *options;
  CLI::App* cmd = parent.add_subcommand(
      "station",
      "A ground station in the browser: live plots of the rig (--port or --sil), arming, "
      "parameters, trajectories, recording, and replay of trace.csv files (RUN...).");
  cmd->add_option("runs", o.runs, "run directories (holding trace.csv) or CSV files to replay");
  cmd->add_option("--port", o.port, "the rig's serial device, e.g. /dev/ttyUSB0");
  add_baud_option(cmd, o.baud);
  cmd->add_flag("--sil", o.sil, "fly the SIL rig (bicopter-sil on a pseudo-terminal)")
      ->excludes(cmd->get_option("--port"));
  cmd->add_option("--sil-program", o.sil_program,
                  "the bicopter-sil program (default: next to this program or on PATH)");
  cmd->add_option("--sil-speed", o.sil_speed,
                  "simulated seconds per real second for the SIL rig (default 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--sil-corrupt", o.sil_corrupt,
                  "the SIL rig flips one bit in every Nth frame (default 0: never)");
  cmd->add_option("--listen", o.listen, "address to listen on (default 127.0.0.1: this machine)");
  cmd->add_option("--http-port", o.http_port, "TCP port (default 8470; 0: any free port)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--record-dir", o.record_dir,
                  "directory for recordings, station-YYYYMMDD-HHMMSS.csv (default .)");
  return {cmd, [options] { return station_command(*options); }};
}

int station_command(const StationOptions& o) {
  // The signals go to one waiting thread (so the server threads never see them), which stops
  // the server; the recording in progress is then committed, as a finished one would be.
  sigset_t signals;
  sigemptyset(&signals);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&signals, s);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::unique_ptr<Station> station;
  std::atomic<bool> done{false};
  const auto said = [](const std::function<void()>& work) {
    int unavailable = 0;
    const int code = exit_code_of([&] {
      try {
        work();
      } catch (const Unavailable& e) {
        std::fprintf(stderr, "bicopter station: %s\n", e.what());
        unavailable = 1;
      }
    });
    return unavailable != 0 ? unavailable : code;
  };
  int status = said([&] {
    std::error_code ec;
    if (!fs::is_directory(o.record_dir, ec))
      throw bicopter::InputError(
          {{{o.record_dir, 1, 1}, "the recording directory is not a directory"}});
    station = std::make_unique<Station>(o, find_runs(o.runs));
    station->open_rig();
  });
  if (status != 0) return status;
  std::thread watcher([&] {
    const timespec tick{0, 100'000'000};
    while (!done) {
      if (sigtimedwait(&signals, nullptr, &tick) > 0) {
        station->stop();
        return;
      }
    }
  });
  status = said([&] { station->serve(); });
  done = true;
  watcher.join();
  if (!station->finish() && status == 0) status = 1;
  return status;
}

}  // namespace bicopter
