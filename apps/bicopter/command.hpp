// command.hpp — how a subcommand joins the program. Every command file exposes one
//   Command register_<name>(CLI::App& parent);
// that adds the subcommand with its options (kept alive by the returned run function) and
// returns what runs it once it is the one parsed; main.cpp lists the register functions in one
// table, so adding a command is one line there.
#ifndef BICOPTER_COMMAND_HPP
#define BICOPTER_COMMAND_HPP

#include <CLI/CLI.hpp>
#include <functional>

struct Command {
  CLI::App* app = nullptr;   ///< the subcommand, with its options
  std::function<int()> run;  ///< runs it after parsing; returns the exit code
};

using RegisterCommand = Command (*)(CLI::App& parent);

/// For commands that do their work in a CLI11 callback during parsing (fis, tune): nothing is
/// left to run, and a failure has already left parse() as CLI::RuntimeError with its code.
inline int ran_during_parsing() { return 0; }

#endif  // BICOPTER_COMMAND_HPP
