#include "bicopter/report/tuning_record.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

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

std::string bench_label(const std::string& bench_file) {
  return bench_file.empty() ? "reference" : std::filesystem::path(bench_file).stem().string();
}

// "; not checked: a@b, c@d" for the command's --drop-constraint options: "all constraints met"
// must not hide the ones the tuning left out.
std::string dropped_constraints(const std::string& command) {
  static const std::string kOption = "--drop-constraint ";
  std::string dropped;
  for (std::size_t at = command.find(kOption); at != std::string::npos;
       at = command.find(kOption, at + 1)) {
    const std::size_t begin = at + kOption.size();
    dropped +=
        (dropped.empty() ? "" : ", ") + command.substr(begin, command.find(' ', begin) - begin);
  }
  return dropped.empty() ? "" : "; not checked: " + dropped;
}

}  // namespace

bool TuningRecord::tuned_on(const std::string& bench_file) const {
  return tuned && bench_label(bench == kReferenceBench ? "" : bench) == bench_label(bench_file);
}

std::string TuningRecord::summary() const {
  if (!tuned) return "not tuned by `bicopter tune` (hand-designed settings)";
  const std::size_t comma = spec.find(',');
  const std::size_t paren = evals.find(" after");
  return "`bicopter tune " + spec.substr(0, comma) + "` on " + bench + ": " + algorithm + "; " +
         evals.substr(0, paren) + " evaluations; cost " + cost + dropped_constraints(command);
}

TuningRecord read_tuning_record(const std::string& profile) {
  TuningRecord r;
  std::ifstream in(profile);
  std::string line;
  bool written_by_tune = false;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {
    if (line.find("written by `bicopter tune`") != std::string::npos) written_by_tune = true;
    const struct {
      const char* label;
      std::string* field;
    } fields[] = {{"# command:", &r.command},     {"# spec:", &r.spec},   {"# bench:", &r.bench},
                  {"# algorithm:", &r.algorithm}, {"# evals:", &r.evals}, {"# cost:", &r.cost}};
    for (const auto& f : fields) {
      const std::string label = f.label;
      if (line.rfind(label, 0) != 0) continue;
      const std::size_t start = line.find_first_not_of(' ', label.size());
      *f.field = start == std::string::npos ? "" : line.substr(start);
    }
  }
  r.tuned = written_by_tune && !r.spec.empty() && !r.evals.empty();
  const std::size_t arrow = r.cost.find("->");
  if (r.tuned && arrow != std::string::npos)
    r.tuned_cost = std::strtod(r.cost.c_str() + arrow + 2, nullptr);
  if (r.bench.empty()) r.bench = kReferenceBench;  // headers from before the bench line
  if (r.bench == "reference (built in)") r.bench = kReferenceBench;
  r.cost = short_cost(r.cost);
  return r;
}

}  // namespace bicopter
