// bicopter/report/exit_code.hpp — a command's work, run with its failures said on stderr and mapped
// to the exit codes of every command: 0 done; 2 the user's to fix (bad input, an output location
// that may not be used); 1 a tool that failed (gnuplot) or an internal fault.
#ifndef BICOPTER_REPORT_EXIT_CODE_HPP
#define BICOPTER_REPORT_EXIT_CODE_HPP

#include <functional>

namespace bicopter {

int exit_code_of(const std::function<void()>& work);

}  // namespace bicopter

#endif  // BICOPTER_REPORT_EXIT_CODE_HPP
