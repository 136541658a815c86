// keys_command.hpp — `bicopter keys`: every scenario key with its type and default value.
#ifndef BICOPTER_KEYS_COMMAND_HPP
#define BICOPTER_KEYS_COMMAND_HPP

#include "command.hpp"

Command register_keys(CLI::App& parent);

#endif  // BICOPTER_KEYS_COMMAND_HPP
