// tsk/status.hpp — the one error channel of the library.
//
// Every fallible call returns a Status; nothing throws, nothing allocates. Evaluation statuses
// (NoRuleFired, NonFiniteInput, NotValidated, NonFiniteOutput) always come with the documented
// fallback outputs written, so a caller that ignores the status still gets finite numbers.
#ifndef TSK_STATUS_HPP
#define TSK_STATUS_HPP

#include <cstdint>

namespace tsk {

enum class Status : std::uint8_t {
  Ok = 0,
  // Evaluation outcomes (outputs hold their fallback values).
  NoRuleFired,      ///< no rule reached the firing threshold for at least one output
  NonFiniteInput,   ///< an input was NaN or infinite
  NonFiniteOutput,  ///< a consequent overflowed (huge coefficients); the output fell back
  NotValidated,     ///< evaluate() before a successful validate()
  // Definition errors (reported by builders and validate()).
  CapacityExceeded,    ///< more inputs, outputs, terms or rules than the template capacity
  IndexOutOfRange,     ///< a rule or term names an input, term or output that does not exist
  InvalidParameter,    ///< NaN parameter, negative width, height or weight outside [0, 1]...
  UnsortedParameters,  ///< breakpoints not in ascending order (a <= b <= c <= d)
  EmptyDefinition,     ///< no input, no output or no term
  EmptyRuleBase,       ///< no rule, or a rule without condition or consequent
  UnsupportedTerm,     ///< the fast path takes piecewise-linear terms only
  NotAPartition,       ///< fast path: term supports are not ordered left to right
};

/// True for the statuses that describe a usable evaluation result.
constexpr bool ok(Status s) noexcept { return s == Status::Ok; }

/// A short, stable, human-readable name (for logs and telemetry).
constexpr const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::Ok: return "ok";
    case Status::NoRuleFired: return "no rule fired";
    case Status::NonFiniteInput: return "non-finite input";
    case Status::NonFiniteOutput: return "non-finite output";
    case Status::NotValidated: return "not validated";
    case Status::CapacityExceeded: return "capacity exceeded";
    case Status::IndexOutOfRange: return "index out of range";
    case Status::InvalidParameter: return "invalid parameter";
    case Status::UnsortedParameters: return "unsorted parameters";
    case Status::EmptyDefinition: return "empty definition";
    case Status::EmptyRuleBase: return "empty rule base";
    case Status::UnsupportedTerm: return "unsupported term";
    case Status::NotAPartition: return "not an ordered partition";
  }
  return "unknown status";
}

}  // namespace tsk

#endif  // TSK_STATUS_HPP
