// fis_command.hpp — the `fis` subcommand (eval, convert, surface, codegen) for CLI11 programs.
//
// Each subcommand does its work in its CLI11 callback, during parse(). On an error it prints
// "file:line:col: error: ..." to stderr and throws CLI::RuntimeError(2), so the program's
// usual `catch (const CLI::ParseError& e) { return app.exit(e); }` exits with code 2 and
// prints nothing more.
#ifndef BICOPTER_INTEROP_FIS_COMMAND_HPP
#define BICOPTER_INTEROP_FIS_COMMAND_HPP

#include <CLI/CLI.hpp>

namespace bicopter::interop {

/// Registers `fis` under `parent` and returns it.
CLI::App* add_fis_command(CLI::App& parent);

}  // namespace bicopter::interop

#endif  // BICOPTER_INTEROP_FIS_COMMAND_HPP
