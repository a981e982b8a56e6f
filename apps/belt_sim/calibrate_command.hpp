// belt_sim calibrate: fit named loss parameters of a case table to its
// reference losses (docs/model/calibration.md).
#pragma once

#include <CLI/CLI.hpp>

namespace belt_sim {

/// Register the `calibrate` subcommand on `app`; returns it (parsed() tells
/// whether it was given).
CLI::App* add_calibrate_command(CLI::App& app);

/// Run the parsed `calibrate` subcommand; returns the exit status
/// (0 done, 2 bad input or output error). argc/argv: the command line, recorded in
/// calibration.yaml.
int run_calibrate_command(int argc, char** argv);

}  // namespace belt_sim
