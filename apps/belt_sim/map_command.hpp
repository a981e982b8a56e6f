// belt_sim map — operating map and safe envelope of a case table's drive
// (map_command.cpp; docs/operating_map.md).
#pragma once

#include <CLI/CLI.hpp>

#include <memory>

namespace belt_sim {

struct MapArgs;

/// The `map` subcommand, registered on `app`; its parsed values live in
/// the returned handle (keep it until run_map_command).
struct MapCommand {
  CLI::App* app = nullptr;
  std::shared_ptr<MapArgs> args;
};
MapCommand add_map_command(CLI::App& app);

/// Run a parsed `belt_sim map`; the exit status (0 every point ran, 1 some
/// point failed (not gross slip), 2 bad input or an output error).
int run_map_command(const MapCommand& cmd, int argc, char** argv);

}  // namespace belt_sim
