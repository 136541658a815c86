#include "learn_data.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "bicopter/diagnostic.hpp"
#include "control/error_signals.hpp"
#include "control/tsk_law.hpp"
#include "flight_log_csv.hpp"
#include "telemetry_log.hpp"

namespace bicopter {

namespace {

// One control period of the flight: where it is, e, the commands, and whether it is a sample.
struct Row {
  long line = 0;
  double e = 0.0, duty[2] = {};
  bool keep = true;
  const double* signals = nullptr;  ///< the controller's own ė and ∫e, when recorded
};

// ė and ∫e as the TSK controller forms them with the model defaults (control/error_signals.hpp:
// no rate filter, ∫e clamped to ±20 deg·s and held while a command saturates), over every
// period of the flight; the samples are the kept periods.
void add_rows(CommandRecording& r, const std::vector<Row>& rows) {
  const control::TskSettings<double> defaults{};
  control::ErrorSignals<double> signals;
  bool saturated = false;
  for (const Row& row : rows) {
    signals.update(row.e, r.period_s, defaults.rate_filter_s, defaults.integral_limit_deg_s,
                   !saturated);
    saturated = false;
    for (double u : row.duty) saturated = saturated || u <= 0.0 || u >= 100.0;
    if (!row.keep) continue;
    r.line.push_back(row.line);
    r.e_deg.push_back(row.e);
    r.de_deg_s.push_back(row.signals ? row.signals[0] : signals.rate);
    r.ie_deg_s.push_back(row.signals ? row.signals[1] : signals.integral);
    for (int j = 0; j < 2; ++j) r.duty_pct[j].push_back(row.duty[j]);
  }
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream in(line);
  while (std::getline(in, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

CommandRecording read_trace(const std::string& path, std::ifstream& in,
                            const std::vector<std::string>& header) {
  const char* wanted[] = {"t_s",
                          "error_est_deg",
                          "duty1_pct",
                          "duty2_pct",
                          "forced",
                          "ctrl_error_rate_deg_s",
                          "ctrl_error_integral_deg_s"};
  std::map<std::string, std::size_t> at;
  DiagnosticList d;
  for (const char* name : wanted) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      d.add({path, 1, 1}, std::string("missing column '") + name + "' of a trace.csv");
    else
      at[name] = static_cast<std::size_t>(it - header.begin());
  }
  d.throw_if_any();
  CommandRecording r;
  r.source = path;
  r.kind = "trace";
  std::vector<Row> rows;
  std::vector<double> times;
  std::vector<std::array<double, 2>> signals;
  std::string line;
  long number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> f = fields_of(line);
    if (f.size() != header.size()) {
      if (d.has_room())
        d.add({path, number, 1}, std::to_string(f.size()) + " fields, the header has " +
                                     std::to_string(header.size()));
      continue;
    }
    std::map<std::string, double> v;
    bool ok = true;
    for (const auto& [name, i] : at) {
      char* end = nullptr;
      const double x = std::strtod(f[i].c_str(), &end);
      if (f[i].empty() || *end != '\0' || !std::isfinite(x)) {
        ok = false;
        long column = 1;
        for (std::size_t c = 0; c < i; ++c) column += static_cast<long>(f[c].size()) + 1;
        if (d.has_room()) d.add({path, number, column}, "malformed " + name + " '" + f[i] + "'");
      }
      v[name] = x;
    }
    if (!ok) continue;
    times.push_back(v["t_s"]);
    rows.push_back(
        {number, v["error_est_deg"], {v["duty1_pct"], v["duty2_pct"]}, v["forced"] == 0.0});
    signals.push_back({v["ctrl_error_rate_deg_s"], v["ctrl_error_integral_deg_s"]});
  }
  d.throw_if_any();
  if (times.size() > 1) {
    std::vector<double> steps;
    for (std::size_t k = 1; k < times.size(); ++k) steps.push_back(times[k] - times[k - 1]);
    std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2),
                     steps.end());
    r.period_s = steps[steps.size() / 2];
  }
  if (!(r.period_s > 0.0))
    throw InputError({{{path, 2, 1}, "t_s does not advance: no control period"}});
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].signals = signals[k].data();
  add_rows(r, rows);
  return r;
}

CommandRecording read_telemetry(const std::string& path) {
  const std::vector<TelemetryRow> rows = read_telemetry_csv(path);
  const Flight flight = flight_of(rows, path);
  if (flight.log.size() == 0)
    throw InputError({{{path, 2, 1},
                       "no armed flight in the log (no row with state 1 outside a landing or "
                       "motor test)"}});
  CommandRecording r;
  r.source = path;
  r.kind = "telemetry";
  r.period_s = flight.log.period_s;
  std::vector<Row> kept;
  for (const TelemetryRow& row : rows) {
    if (row.line < flight.first_line || row.line > flight.last_line) continue;
    const fw::Telemetry& t = row.telemetry;
    const double excitation = static_cast<double>(t.excitation_pct);
    kept.push_back(
        {row.line,
         static_cast<double>(t.ref_deg) - static_cast<double>(t.theta_deg),
         {static_cast<double>(t.u1_pct) - excitation, static_cast<double>(t.u2_pct) + excitation},
         !kept.empty()});  // flight_of's run has no lost frame
  }
  add_rows(r, kept);
  return r;
}

}  // namespace

CommandRecording read_command_recording(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({{{path, 0, 0}, "cannot open the recording"}});
  std::string line;
  if (!std::getline(in, line)) throw InputError({{{path, 1, 1}, "empty file: no header line"}});
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = fields_of(line);
  const auto has = [&](const char* name) {
    return std::find(header.begin(), header.end(), name) != header.end();
  };
  if (has("duty1_pct")) return read_trace(path, in, header);
  if (has("u1_pct")) return read_telemetry(path);
  throw InputError({{{path, 1, 1},
                     "neither a trace.csv of bicopter run (no duty1_pct column) nor a telemetry "
                     "log of bicopter rig (no u1_pct column)"}});
}

}  // namespace bicopter
