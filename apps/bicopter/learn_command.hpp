// learn_command.hpp — `bicopter learn RECORDING... --inputs e[,de[,ie]] --out PROFILE --model
// MODEL`: a TSK learned from recorded flights (docs/learn.md).
#ifndef BICOPTER_LEARN_COMMAND_HPP
#define BICOPTER_LEARN_COMMAND_HPP

#include "command.hpp"

Command register_learn(CLI::App& parent);

#endif  // BICOPTER_LEARN_COMMAND_HPP
