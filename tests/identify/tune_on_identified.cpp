#include "tune_on_identified.hpp"

#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "round_trip.hpp"
#include "sil/trial.hpp"
#include "sim/bench_file.hpp"
#include "tune/evaluate.hpp"
#include "tune/spec.hpp"

namespace tune_on_identified {

namespace {

std::string write_bench(const sim::SimConfig& config, const std::string& path,
                        const std::string& description) {
  std::ofstream out(path);
  sim::write_bench(config, {"tune_on_identified", description, {}, {}}, out);
  if (!out.flush()) throw std::runtime_error("cannot write " + path);
  return path;
}

// The check's spec on `bench`, with the check's dropped constraints (the same on every bench).
tune::Spec load(const Check& check, const std::string& bench) {
  tune::Spec spec = tune::load_spec(check.spec, "", bench);
  for (const std::string& d : check.dropped) {
    const std::size_t at = d.find('@');
    tune::drop_constraint(spec, d.substr(0, at), at == std::string::npos ? "" : d.substr(at + 1),
                          {"dropped", 1, 1});
  }
  return spec;
}

// The identified quantities, as the bench keys they set (identify/unknowns.hpp).
struct Quantity {
  const char* name;
  void (*copy)(const sim::SimConfig& from, sim::SimConfig& to);
};
constexpr Quantity kQuantities[] = {
    {"inertia", [](const sim::SimConfig& f,
                   sim::SimConfig& t) { t.plant.inertia_kg_m2 = f.plant.inertia_kg_m2; }},
    {"stiffness",
     [](const sim::SimConfig& f, sim::SimConfig& t) {
       t.plant.restoring_n_m_per_rad = f.plant.restoring_n_m_per_rad;
     }},
    {"viscous damping",
     [](const sim::SimConfig& f, sim::SimConfig& t) {
       t.plant.bearing_damping_n_m_s_per_rad = f.plant.bearing_damping_n_m_s_per_rad;
       t.plant.aero_damping_scale = f.plant.aero_damping_scale;
     }},
    {"Coulomb friction",
     [](const sim::SimConfig& f, sim::SimConfig& t) {
       t.plant.coulomb_torque_n_m = f.plant.coulomb_torque_n_m;
     }},
    {"rotor lag",
     [](const sim::SimConfig& f, sim::SimConfig& t) {
       for (int i = 0; i < 2; ++i) {
         t.rotor[i].tau_up_s = f.rotor[i].tau_up_s;
         t.rotor[i].tau_down_s = f.rotor[i].tau_down_s;
       }
     }},
    {"rotor 2's gain",
     [](const sim::SimConfig& f, sim::SimConfig& t) {
       t.rotor[1].max_thrust_n = f.rotor[1].max_thrust_n;
     }},
    {"gyro bias",
     [](const sim::SimConfig& f, sim::SimConfig& t) { t.imu.gyro_bias_dps = f.imu.gyro_bias_dps; }},
};

Attribution attribute(const Check& check, const std::string& quantity, const sim::SimConfig& bench,
                      const std::string& path, const Outcome& o) {
  const tune::Spec spec = load(check, write_bench(bench, path, quantity + " identified"));
  const tune::Evaluator cost(spec, 0);
  return {quantity, cost.evaluate(o.on_true.best), cost.evaluate(o.on_identified.best)};
}

// "cost (terms + penalty: violations)".
std::string breakdown(const tune::Evaluation& e) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "%.4f (%.4f + %.4f", e.cost, e.objective, e.penalty);
  std::string s = buf;
  for (const std::string& v : e.violations) s += (&v == &e.violations.front() ? ": " : ", ") + v;
  return s + ")";
}

double rel_pct(double fitted, double truth) { return 100.0 * (fitted - truth) / truth; }

void print_values(const char* what, const tune::Spec& spec, const std::vector<double>& x) {
  std::printf("  %s:", what);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::string& key = spec.parameters[i].key;
    std::printf(" %s=%.5g", key.substr(key.rfind('.') + 1).c_str(), x[i]);
  }
  std::printf("\n");
}

void print_dropped(const char* what, const Check& check, const tune::Evaluation& e) {
  if (check.dropped.empty()) return;
  std::printf("  %s, not checked:", what);
  for (const std::string& d : check.dropped) std::printf(" %s %.4g", d.c_str(), worst(e, d));
  std::printf("\n");
}

}  // namespace

double worst(const tune::Evaluation& e, const std::string& metric_at_scenario) {
  const std::size_t at = metric_at_scenario.find('@');
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  for (const tune::ScenarioOutcome& sc : e.scenarios) {
    const auto m = sc.worst_high.find(metric_at_scenario.substr(0, at));
    if (sc.name == metric_at_scenario.substr(at + 1) && m != sc.worst_high.end()) return m->second;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

Outcome run(const Check& check, const std::string& dir) {
  Outcome o;
  const round_trip::Case c = round_trip::record(check.rig_seed, check.rig_index, check.log_s, dir);
  o.identified = identify::identify(c.start, c.log, check.identification);
  const identify::Identification& r = o.identified;
  const round_trip::Truth t = round_trip::truth_of(c, r.trim_pulse_us);
  const sim::SimConfig& f = r.fitted.config;
  std::printf(
      "rig: seed %llu draw %d, %.0f s log; identified: J %+.2f %%, k %+.2f %%, viscous %+.2f %%, "
      "Coulomb %.2f/%.2f mN·m, lag %+.2f %%, mismatch %+.2f/%+.2f %%, held-out fit %.1f/%.1f %%\n",
      static_cast<unsigned long long>(check.rig_seed), check.rig_index, check.log_s,
      rel_pct(f.plant.inertia_kg_m2, t.inertia),
      rel_pct(f.plant.restoring_n_m_per_rad, t.stiffness), rel_pct(r.viscous_damping, t.viscous),
      1e3 * f.plant.coulomb_torque_n_m, 1e3 * t.coulomb, rel_pct(f.rotor[0].tau_up_s, t.tau_up),
      100 * r.thrust_mismatch, 100 * t.mismatch, r.theta.fit_percent, r.rate.fit_percent);

  // The true bench is the rig as the SIL flew it: with the firmware's mapping, estimator and
  // sensor settings, which the start bench of the identification carries too.
  const sim::SimConfig truth = fw::sil::firmware_matched(c.rig);
  const std::string true_bench = write_bench(truth, dir + "/true_bench.toml", "the drawn rig");
  const std::string identified_bench =
      write_bench(f, dir + "/identified_bench.toml", "identified from " + c.csv);
  const tune::Spec on_true = load(check, true_bench);
  const tune::Spec on_identified = load(check, identified_bench);
  const tune::Evaluator true_cost(on_true, 0), identified_cost(on_identified, 0);
  o.on_true = tune::optimise(on_true, true_cost);
  o.on_identified = tune::optimise(on_identified, identified_cost);
  o.true_tuned = o.on_true.final;
  o.identified_tuned = true_cost.evaluate(o.on_identified.best);

  std::printf(
      "tuning %s: %s %d evaluations, then %s up to %d, seed %llu; not checked:", check.spec.c_str(),
      on_true.global_algorithm.c_str(), on_true.global_evals, on_true.algorithm.c_str(),
      on_true.max_evals, static_cast<unsigned long long>(on_true.seed));
  for (const std::string& d : check.dropped) std::printf(" %s", d.c_str());
  std::printf("%s\n", check.dropped.empty() ? " none" : "");
  print_values("tuned on the true bench", on_true, o.on_true.best);
  print_values("tuned on the identified bench", on_identified, o.on_identified.best);
  std::printf(
      "cost on the true bench: start %.4f, tuned on it %s, tuned on the identified bench "
      "%s (%.4f there); ratio %.4f\n",
      o.on_true.initial.cost, breakdown(o.true_tuned).c_str(),
      breakdown(o.identified_tuned).c_str(), o.on_identified.final.cost, o.ratio());
  print_dropped("start on the true bench", check, o.on_true.initial);
  print_dropped("tuned on the true bench", check, o.true_tuned);
  print_dropped("tuned on the identified bench, on the true bench", check, o.identified_tuned);
  print_dropped("start on the identified bench", check, o.on_identified.initial);
  print_dropped("tuned on the identified bench, there", check, o.on_identified.final);

  std::printf(
      "the true bench with one identified quantity: cost of the controller tuned on the true "
      "bench; on the identified bench\n");
  int n = 0;
  for (const Quantity& q : kQuantities) {
    sim::SimConfig b = truth;
    q.copy(f, b);
    o.attribution.push_back(
        attribute(check, q.name, b, dir + "/quantity_" + std::to_string(n++) + ".toml", o));
  }
  sim::SimConfig all = truth;
  for (const Quantity& q : kQuantities) q.copy(f, all);
  o.attribution.push_back(attribute(check, "all", all, dir + "/quantity_all.toml", o));
  for (const Attribution& a : o.attribution)
    std::printf("  %-18s %s; %s\n", a.quantity.c_str(), breakdown(a.true_tuned).c_str(),
                breakdown(a.identified_tuned).c_str());
  return o;
}

}  // namespace tune_on_identified
