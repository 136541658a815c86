// trial_driver SCENARIO N [trace|metrics] — runs N trials of a scenario back to back into one
// reused result (metrics only by default), for instruction counts under callgrind:
//   valgrind --tool=callgrind --toggle-collect=sim_trial_once trial_driver SCENARIO N
// counts only inside the trials (not loading the scenario or building the controller); the
// cost of one trial is (Ir(N2) − Ir(N1))/(N2 − N1), which cancels anything paid once.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "sim/loop.hpp"
#include "sim/scenario.hpp"

namespace {
sim::TrialResult g_result;
}

extern "C" {
__attribute__((noinline)) double sim_trial_once(const sim::SimConfig* c, sim::Controller* k,
                                                int trace) {
  sim::run_trial(*c, *k, trace != 0 ? sim::Recording::Trace : sim::Recording::MetricsOnly,
                 g_result);
  return g_result.truth.rmse_deg;
}
}

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4 ||
      (argc == 4 && std::strcmp(argv[3], "trace") != 0 && std::strcmp(argv[3], "metrics") != 0)) {
    std::fprintf(stderr, "usage: trial_driver SCENARIO N [trace|metrics]\n");
    return 2;
  }
  const sim::Scenario s = sim::load_scenario(argv[1]);
  const int n = std::atoi(argv[2]);
  const int trace = argc == 4 && std::strcmp(argv[3], "trace") == 0;
  const std::unique_ptr<sim::Controller> controller = sim::make_controller(s);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += sim_trial_once(&s.config, controller.get(), trace);
  std::printf("sum of RMSE %a\n", sum);
  return 0;
}
