// firmware_command.hpp — `bicopter firmware`: a controller profile as the firmware's data.
#ifndef BICOPTER_FIRMWARE_COMMAND_HPP
#define BICOPTER_FIRMWARE_COMMAND_HPP

#include "command.hpp"

Command register_firmware(CLI::App& parent);

#endif  // BICOPTER_FIRMWARE_COMMAND_HPP
