// The paper-shaped controller as a generated model delivers it: the engine built and validated
// by the compiler (constexpr), so it sits in read-only memory with its evaluation tables and
// the target runs no builder or validation code, only step().
#include "controller.hpp"

#include <cstring>

#include "paper_shaped.hpp"

namespace paper_controller {

namespace {
constexpr paper_shaped::Fast<Scalar> engine = paper_shaped::make_fast<Scalar>();
static_assert(engine.valid(), "the paper-shaped model must validate at compile time");
}  // namespace

__attribute__((noinline)) tsk::Status init() noexcept {
  return engine.valid() ? tsk::Status::Ok : engine.build_status();
}

__attribute__((noinline)) tsk::Status step(Scalar e, Scalar* u) noexcept {
  return engine.evaluate(e, u);
}

Scalar input_from_q16(std::int32_t raw) noexcept {
#if PAPER_SCALAR_FIXED
  return Scalar::from_raw(raw);
#else
  return static_cast<float>(raw) * (1.0f / 65536.0f);
#endif
}

std::uint32_t bits(Scalar u) noexcept {
#if PAPER_SCALAR_FIXED
  return static_cast<std::uint32_t>(u.raw());
#else
  std::uint32_t b = 0;
  std::memcpy(&b, &u, sizeof b);
  return b;
#endif
}

}  // namespace paper_controller
