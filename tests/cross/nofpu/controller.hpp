// The paper-shaped controller (tests/support/paper_shaped.hpp) as an FPU-less target holds it,
// in the scalar chosen at compile time: -DPAPER_SCALAR_FIXED=1 for tsk::q16_16, else soft-float
// float. The measurement and size images call only these functions; controller.cpp defines
// them with the engine, baseline.cpp with nothing, so that an image with the controller minus
// the same image with the baseline is exactly what the controller costs. input_from_q16 and
// bits are for the measurement image only.
#ifndef TSK_TESTS_CROSS_NOFPU_CONTROLLER_HPP
#define TSK_TESTS_CROSS_NOFPU_CONTROLLER_HPP

#include <cstdint>

#include "tsk.hpp"

namespace paper_controller {

#if PAPER_SCALAR_FIXED
using Scalar = tsk::q16_16;
inline constexpr const char* kScalarName = "q16_16";
#else
using Scalar = float;
inline constexpr const char* kScalarName = "float";
#endif
constexpr unsigned kOutputs = 2;

tsk::Status init() noexcept;
tsk::Status step(Scalar e, Scalar* u) noexcept;

/// The input whose Q16.16 representation is `raw` (exact in both scalars for |raw| < 2^24).
Scalar input_from_q16(std::int32_t raw) noexcept;
/// The output's bits: the raw Q16.16 integer, or the IEEE single-precision pattern.
std::uint32_t bits(Scalar u) noexcept;

}  // namespace paper_controller

#endif  // TSK_TESTS_CROSS_NOFPU_CONTROLLER_HPP
