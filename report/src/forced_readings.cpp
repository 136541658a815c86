#include "bicopter/report/forced_readings.hpp"

#include <cmath>
#include <vector>

namespace bicopter {

namespace {

std::string deg(double v) { return format_number("%.2f", v); }

// The worst run of one reading, on the estimate (the paper's figure came from its IMU) and on
// the true angle.
struct Worst {
  double estimate_deg = 0.0, truth_deg = 0.0;
  void add(const ExperimentOutcome& o) {
    estimate_deg = std::fmax(estimate_deg, o.result.estimate.max_abs_error_deg);
    truth_deg = std::fmax(truth_deg, o.result.truth.max_abs_error_deg);
  }
};

std::string verdict(const Worst& over, const Worst& add, double bound) {
  const bool o = over.estimate_deg <= bound, a = add.estimate_deg <= bound;
  const std::string numbers = "worst maximum deviation on the estimate " + deg(over.estimate_deg) +
                              "° (override) and " + deg(add.estimate_deg) +
                              "° (additive) against the paper's " + deg(bound) + "°";
  if (a && !o) return "The paper's bound supports the **additive** reading: " + numbers + ".";
  if (o && !a) return "The paper's bound supports the **override** reading: " + numbers + ".";
  if (o && a) return "Both readings stay within the paper's bound on this bench: " + numbers + ".";
  const char* closer = add.estimate_deg < over.estimate_deg ? "additive" : "override";
  return std::string("Neither reading reaches the paper's bound on this bench; the ") + closer +
         " reading comes closer: " + numbers + ".";
}

}  // namespace

std::string additive_twin(const std::string& override_id) { return override_id + "_additive"; }

void add_forced_readings_section(Document& doc, const std::vector<TitledRun>& runs,
                                 double bound_deg) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> verdicts;
  for (const TitledRun& t : runs) {
    Worst over, add;
    for (const ExperimentOutcome& o : t.run->outcomes) {
      if (o.spec.kind != ExperimentKind::Robustness) continue;
      const ExperimentOutcome* a = t.run->find(additive_twin(o.spec.id));
      if (a == nullptr) continue;
      over.add(o);
      add.add(*a);
      rows.push_back({t.title, o.spec.id, deg(o.result.estimate.max_abs_error_deg),
                      deg(o.result.truth.max_abs_error_deg),
                      deg(a->result.estimate.max_abs_error_deg),
                      deg(a->result.truth.max_abs_error_deg), deg(bound_deg)});
    }
    if (!rows.empty() && rows.back().front() == t.title)
      verdicts.push_back("**" + t.title + "**: " + verdict(over, add, bound_deg));
  }
  if (rows.empty()) return;
  doc.heading(2, "The forced-rotor test, in both readings");
  doc.paragraph(
      "The paper forces one rotor to 90 % and the other to 10 % for 500 ms. Its text allows two "
      "readings. **Override**: the split replaces the controller's command for the duration "
      "(base ± 0.8 × authority, 1300 ± 32 µs on the default command mapping). **Additive**: the "
      "split, as an offset from the 50 % base (+40 % and −40 %), is added to the command of a "
      "controller "
      "that keeps running, and the sum is clamped to [0, 100] %. In both the controller keeps "
      "integrating what it sees. Maximum deviation |θd − θ| over the run, on the estimate (the "
      "paper's figure came from its IMU) and on the true angle:");
  doc.table({"suite", "run", "override: estimate [°]", "override: true [°]",
             "additive: estimate [°]", "additive: true [°]", "paper [°]"},
            rows);
  doc.bullets(verdicts);
}

}  // namespace bicopter
