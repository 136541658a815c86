// tune_command.hpp — the `tune` subcommand: tunes a controller profile over a spec's scenarios.
//
// Like the `fis` subcommands it does its work in its CLI11 callback, during parse(); on bad
// input it prints "file:line:col: error: ..." and throws CLI::RuntimeError(2), on an internal
// failure CLI::RuntimeError(1). Nothing is written unless the whole run succeeds.
#ifndef BICOPTER_TUNE_COMMAND_HPP
#define BICOPTER_TUNE_COMMAND_HPP

#include "command.hpp"

Command register_tune(CLI::App& parent);

#endif  // BICOPTER_TUNE_COMMAND_HPP
