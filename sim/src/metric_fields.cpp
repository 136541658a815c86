#include "sim/metric_fields.hpp"

#include <stdexcept>
#include <string>

#include "sim/montecarlo.hpp"

namespace sim {

const MetricField* find_metric(std::string_view name) noexcept {
  for (const MetricField& f : kMetricFields) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

const MetricField& metric_field(std::string_view name) {
  const MetricField* f = find_metric(name);
  if (f == nullptr) throw std::logic_error("no metric named '" + std::string(name) + "'");
  return *f;
}

double metric_value(const Metrics& m, std::string_view name) {
  return m.*metric_field(name).member;
}

MetricsSummary summarise(const std::vector<Metrics>& trials) {
  MetricsSummary out;
  for (const MetricField& f : kMetricFields) {
    const Summary s = summarise(trials, f.member);
    out.mean.*f.member = s.mean;
    out.std.*f.member = s.std;
  }
  return out;
}

}  // namespace sim
