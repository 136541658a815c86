// telemetry_csv.hpp — a telemetry recording in CSV, written through the output layer: the
// log of `bicopter rig --csv` and the recordings of `bicopter station`.
//
// Host time first, so PlotJuggler takes it as the time axis; one header line of names. Rows go to a
// temporary file that replaces the destination only on commit() (bicopter/output/file_output.hpp):
// a reader never sees half a recording under its final name, and only a regular file is ever
// replaced.
#ifndef BICOPTER_TELEMETRY_CSV_HPP
#define BICOPTER_TELEMETRY_CSV_HPP

#include <memory>
#include <string>

#include "link/telemetry.hpp"

namespace bicopter::output {
class FileOutput;
}

namespace bicopter {

class TelemetryCsv {
 public:
  /// Creates the temporary file for `destination` (output::LocationError, std::runtime_error).
  explicit TelemetryCsv(const std::string& destination);
  ~TelemetryCsv();  ///< an uncommitted recording is removed
  TelemetryCsv(const TelemetryCsv&) = delete;
  TelemetryCsv& operator=(const TelemetryCsv&) = delete;

  static const char* header() noexcept;
  void row(double host_time_s, const fw::Telemetry& t);
  /// Puts the file in place; throws like output::FileOutput::commit().
  void commit();
  const std::string& destination() const noexcept;
  long rows() const noexcept { return rows_; }

 private:
  std::unique_ptr<output::FileOutput> out_;
  long rows_ = 0;
};

}  // namespace bicopter

#endif  // BICOPTER_TELEMETRY_CSV_HPP
