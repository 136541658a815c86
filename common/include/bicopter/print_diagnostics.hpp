// bicopter/print_diagnostics.hpp — what every command does with bad input before exit code 2.
#ifndef BICOPTER_PRINT_DIAGNOSTICS_HPP
#define BICOPTER_PRINT_DIAGNOSTICS_HPP

#include "bicopter/diagnostic.hpp"

namespace bicopter {

/// Prints each diagnostic of `e` on stderr, one `file:line:col: error: ...` per line.
void print_diagnostics(const InputError& e);

}  // namespace bicopter

#endif  // BICOPTER_PRINT_DIAGNOSTICS_HPP
