// baud_option.hpp — the `--baud N` option of the commands that open a serial port.
#ifndef BICOPTER_BAUD_OPTION_HPP
#define BICOPTER_BAUD_OPTION_HPP

#include <CLI/CLI.hpp>

#include "serial_port.hpp"

namespace bicopter {

/// Adds `--baud` to `cmd`, accepting only rates the termios interface can set.
inline CLI::Option* add_baud_option(CLI::App* cmd, int& baud) {
  return cmd->add_option("--baud", baud, "baud rate (default 115200)")
      ->check([](const std::string& v) {
        try {
          return SerialPort::supported_baud(std::stoi(v)) ? std::string()
                                                          : "unsupported baud rate " + v;
        } catch (const std::exception&) {
          return "not a baud rate: " + v;
        }
      });
}

}  // namespace bicopter

#endif  // BICOPTER_BAUD_OPTION_HPP
