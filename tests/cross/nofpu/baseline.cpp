// The controller's interface with nothing behind it: the size image linked with this instead
// of controller.cpp is the harness alone (see controller.hpp).
#include "controller.hpp"

namespace paper_controller {

__attribute__((noinline)) tsk::Status init() noexcept { return tsk::Status::Ok; }

__attribute__((noinline)) tsk::Status step(Scalar e, Scalar* u) noexcept {
  u[0] = e;
  u[1] = e;
  return tsk::Status::Ok;
}

}  // namespace paper_controller
