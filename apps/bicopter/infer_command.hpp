// infer_command.hpp — the `infer` subcommand: the bench parameters the datasheets leave open,
// inferred from the paper's reported figures.
//
// `bicopter infer [--bench START.toml] [--targets data/paper_results.toml] --out BENCH.toml`
// fits inertia, damping, stiffness, rotor lag, rotor mismatch, command authority and vibration
// within their priors so that the paper's e-only controller, designed for each candidate by
// the control-curve method, gives the paper's calibration figures on the estimate
// (infer/infer.hpp, docs/infer.md); it writes the bench file and a markdown report with every
// figure's residual and what the figures pin down. Bad input is `file:line:col: error: ...` and
// exit 2; the destinations are checked before the fit, nothing is written unless the whole run
// succeeds, and only the program's own outputs are ever replaced.
#ifndef BICOPTER_INFER_COMMAND_HPP
#define BICOPTER_INFER_COMMAND_HPP

#include "command.hpp"

Command register_infer(CLI::App& parent);

#endif  // BICOPTER_INFER_COMMAND_HPP
