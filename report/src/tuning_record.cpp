#include "bicopter/report/tuning_record.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace bicopter {

namespace {

constexpr const char* kReferenceBench = "the reference bench";

// "76.37152370738173 (start) -> 42.18117393473058 (tuned), all constraints met" → rounded.
std::string short_cost(const std::string& line) {
  const std::size_t arrow = line.find("->");
  const std::size_t comma = line.find(',', arrow == std::string::npos ? 0 : arrow);
  if (arrow == std::string::npos || comma == std::string::npos) return line;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f → %.2f", std::strtod(line.c_str(), nullptr),
                std::strtod(line.c_str() + arrow + 2, nullptr));
  return buf + line.substr(comma);
}

// The values of the command's --drop-constraint options, in order.
std::vector<std::string> dropped_constraints(const std::string& command) {
  std::istringstream in(command);
  std::vector<std::string> dropped;
  for (std::string word; in >> word;) {
    if (word == "--drop-constraint" && in >> word) dropped.push_back(word);
  }
  return dropped;
}

}  // namespace

const char* const kReferenceBenchLabel = "reference";

std::string bench_label(const std::string& bench_file) {
  return bench_file.empty() ? kReferenceBenchLabel
                            : std::filesystem::path(bench_file).stem().string();
}

bool TuningRecord::tuned_on(const std::string& bench_file) const {
  return tuned && bench_label(bench == kReferenceBench ? "" : bench) == bench_label(bench_file);
}

std::string TuningRecord::summary() const {
  if (!tuned) return "not tuned by `bicopter tune` (hand-designed settings)";
  const std::size_t paren = evals.find(" after");
  // "all constraints met" must not hide the ones the tuning left out.
  std::string unchecked;
  for (const std::string& d : dropped) unchecked += (unchecked.empty() ? "" : ", ") + d;
  return "`bicopter tune " + spec_file + "` on " + bench + ": " + algorithm + "; " +
         evals.substr(0, paren) + " evaluations; cost " + cost +
         (unchecked.empty() ? "" : "; not checked: " + unchecked);
}

TuningRecord read_tuning_record(const std::string& profile) {
  TuningRecord r;
  std::ifstream in(profile);
  std::string line;
  bool written_by_tune = false;
  for (long number = 1; std::getline(in, line) && line.rfind('#', 0) == 0; ++number) {
    if (line.rfind("# bench:", 0) == 0) r.bench_line = number;
    if (line.find("written by `bicopter tune`") != std::string::npos) written_by_tune = true;
    const struct {
      const char* label;
      std::string* field;
    } fields[] = {
        {"# command:", &r.command}, {"# spec:", &r.spec},           {"# bench:", &r.bench},
        {"# model:", &r.model},     {"# algorithm:", &r.algorithm}, {"# evals:", &r.evals},
        {"# cost:", &r.cost}};
    for (const auto& f : fields) {
      const std::string label = f.label;
      if (line.rfind(label, 0) != 0) continue;
      const std::size_t start = line.find_first_not_of(' ', label.size());
      *f.field = start == std::string::npos ? "" : line.substr(start);
    }
  }
  r.tuned = written_by_tune && !r.spec.empty() && !r.evals.empty();
  r.spec_file = r.spec.substr(0, r.spec.find(','));
  r.dropped = dropped_constraints(r.command);
  const std::size_t arrow = r.cost.find("->");
  if (r.tuned && arrow != std::string::npos)
    r.tuned_cost = std::strtod(r.cost.c_str() + arrow + 2, nullptr);
  if (r.bench.empty()) r.bench = kReferenceBench;  // headers from before the bench line
  if (r.bench == "reference (built in)") r.bench = kReferenceBench;
  r.cost = short_cost(r.cost);
  return r;
}

}  // namespace bicopter
