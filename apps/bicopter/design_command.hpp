// design_command.hpp — `bicopter design`: control curves in, TSK model out (design/).
#ifndef BICOPTER_DESIGN_COMMAND_HPP
#define BICOPTER_DESIGN_COMMAND_HPP

#include <CLI/CLI.hpp>

/// Adds the `design` subcommand; it runs from its callback and sets `exit_code`.
CLI::App* add_design_command(CLI::App& app, int& exit_code);

#endif  // BICOPTER_DESIGN_COMMAND_HPP
