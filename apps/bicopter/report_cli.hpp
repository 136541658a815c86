// report_cli.hpp — the command lines of `bicopter reproduce` and `bicopter compare` (the work is
// bicopter/report/report_command.hpp's).
#ifndef BICOPTER_REPORT_CLI_HPP
#define BICOPTER_REPORT_CLI_HPP

#include "command.hpp"

Command register_reproduce(CLI::App& parent);
Command register_compare(CLI::App& parent);

#endif  // BICOPTER_REPORT_CLI_HPP
