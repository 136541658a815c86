// design_command.hpp — `bicopter design`: control curves in, TSK model out (design/).
#ifndef BICOPTER_DESIGN_COMMAND_HPP
#define BICOPTER_DESIGN_COMMAND_HPP

#include "command.hpp"

Command register_design(CLI::App& parent);

#endif  // BICOPTER_DESIGN_COMMAND_HPP
