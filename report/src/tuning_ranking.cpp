#include "bicopter/report/tuning_ranking.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "bicopter/diagnostic.hpp"
#include "tune/spec.hpp"

namespace bicopter {

namespace {

namespace fs = std::filesystem;

// The definition of the cost `r` reached: its spec under `root` on its bench, less the
// constraints its command dropped; nullopt (with `why`) when the spec is not there.
std::optional<tune::CostDefinition> definition_of(const TuningRecord& r, const std::string& profile,
                                                  const std::string& root, std::string& why) {
  const fs::path spec = fs::path(root) / r.spec_file;
  std::error_code ec;
  if (!fs::exists(spec, ec)) {
    why = "its spec " + r.spec_file + " is not in " + root;
    return std::nullopt;
  }
  const bool reference = r.tuned_on("");
  tune::Spec s = tune::load_spec(spec.string(), "",
                                 reference ? std::string() : (fs::path(root) / r.bench).string());
  for (const std::string& d : r.dropped) {
    const std::size_t at = d.find('@');
    tune::drop_constraint(s, d.substr(0, at), at == std::string::npos ? "" : d.substr(at + 1),
                          {profile, 1, 1});
  }
  return tune::cost_definition(s);
}

// "its signal and constraints": the parts where `d` differs from `shared`.
std::string differences(const tune::CostDefinition& d, const tune::CostDefinition& shared) {
  const struct {
    const char* name;
    bool differs;
  } parts[] = {{"signal", d.signal != shared.signal},
               {"scenarios or weights", d.scenarios != shared.scenarios},
               {"cost terms", d.terms != shared.terms},
               {"constraints", d.constraints != shared.constraints}};
  std::vector<std::string> names;
  for (const auto& p : parts) {
    if (p.differs) names.emplace_back(p.name);
  }
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return s;
}

}  // namespace

std::vector<TuningRank> rank_tunings(const std::vector<std::string>& profiles,
                                     const std::string& bench_file, const std::string& root) {
  std::vector<TuningRank> out;
  std::vector<std::optional<tune::CostDefinition>> definitions;
  for (const std::string& p : profiles) {
    TuningRank t;
    t.record = read_tuning_record(p);
    t.on_bench = t.record.tuned_on(bench_file);
    std::optional<tune::CostDefinition> d;
    if (t.on_bench)
      d = definition_of(t.record, p, root, t.not_ranked);
    else if (t.record.tuned)
      t.not_ranked = "another bench";
    out.push_back(std::move(t));
    definitions.push_back(std::move(d));
  }
  // The shared cost: the definition most profiles have (the first of equals on a tie).
  std::optional<tune::CostDefinition> shared;
  std::ptrdiff_t most = 0;
  for (const auto& d : definitions) {
    if (!d) continue;
    const std::ptrdiff_t n = std::count(definitions.begin(), definitions.end(), d);
    if (n > most) {
      most = n;
      shared = d;
    }
  }
  std::vector<std::size_t> ranked;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!definitions[i]) continue;
    if (definitions[i] == shared)
      ranked.push_back(i);
    else
      out[i].not_ranked = "another cost: its " + differences(*definitions[i], *shared) +
                          " differ from the ranked profiles'";
  }
  auto cost = [&](std::size_t i) {
    const double c = out[i].record.tuned_cost;
    return std::isnan(c) ? HUGE_VAL : c;
  };
  std::stable_sort(ranked.begin(), ranked.end(),
                   [&](std::size_t a, std::size_t b) { return cost(a) < cost(b); });
  for (std::size_t k = 0; k < ranked.size(); ++k) out[ranked[k]].rank = k + 1;
  return out;
}

}  // namespace bicopter
