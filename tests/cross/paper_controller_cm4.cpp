// The paper-shaped controller as Cortex-M4F firmware would hold it: a float
// tsk::PartitionEngine in static storage (constant-initialised, so no constructor runs), built
// once at start-up from paper_shaped's compile-time float tables (no double arithmetic on the
// target), then evaluated on a sweep of inputs whose results go to a volatile sink, so the
// evaluation code is really linked. tests/cross/check_cm4.sh links this for the target and
// rejects the image if it contains heap, exception or double-precision helpers.
#include <cstddef>

#include "paper_shaped.hpp"
#include "tsk.hpp"

namespace cm4_controller {

paper_shaped::Fast<float> engine;

// Out of line and under their own names, so the check can measure the controller's code.
__attribute__((noinline)) tsk::Status init() noexcept { return paper_shaped::build(engine); }

__attribute__((noinline)) tsk::Status step(float e, float* u) noexcept {
  return engine.evaluate(e, u);
}

}  // namespace cm4_controller

volatile float g_input = 0.0f;  // stands for the sensor the real loop reads
volatile float g_sink = 0.0f;
volatile unsigned g_status = 0;

int main() {
  if (cm4_controller::init() != tsk::Status::Ok) return 1;
  float u[paper_shaped::kOutputs] = {};
  for (;;) {
    // -31 .. 31 degrees in 0.05 degree steps, plus whatever the "sensor" says.
    for (int k = -620; k <= 620; ++k) {
      const float e = static_cast<float>(k) * 0.05f + g_input;
      g_status = static_cast<unsigned>(cm4_controller::step(e, u));
      g_sink = u[0];
      g_sink = u[1];
    }
  }
}
