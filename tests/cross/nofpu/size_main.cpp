// The size image: the controller built once, then evaluated forever on a "sensor" input and
// written to a volatile sink, so that init and evaluation are linked and nothing else is. The
// input and outputs pass as bit patterns (memcpy), so the harness itself converts nothing.
#include <cstring>

#include "controller.hpp"

volatile std::uint32_t g_input_bits = 0;
volatile std::uint32_t g_sink = 0;

namespace {

void sink(paper_controller::Scalar u) {
  std::uint32_t b = 0;
  std::memcpy(&b, &u, sizeof b);
  g_sink = b;
}

}  // namespace

int main() {
  if (paper_controller::init() != tsk::Status::Ok) return 1;
  paper_controller::Scalar u[paper_controller::kOutputs] = {};
  for (;;) {
    const std::uint32_t b = g_input_bits;
    paper_controller::Scalar e{};
    std::memcpy(static_cast<void*>(&e), &b, sizeof e);  // Scalar is trivially copyable
    g_sink = static_cast<std::uint32_t>(paper_controller::step(e, u));
    sink(u[0]);
    sink(u[1]);
  }
}
