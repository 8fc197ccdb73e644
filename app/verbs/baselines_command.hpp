#pragma once
// `etalon baselines [--json FILE]`: the registered classical baselines (runtime/flight/baseline.hpp),
// in the order every "every baseline" output uses, one line each: the name a scenario or campaign
// file gives ("baseline:<id>"), a one-line description and the citation. --json FILE writes
//   {"baselines": [{"name": "baseline:quaternion_pd", "id": …, "description": …, "citation": …,
//                   "hysteresis": bool}, …]}
// Exit status 0; 2 for an unwritable --json.
#include <CLI/CLI.hpp>

namespace etalon::app {

// Adds the `baselines` subcommand; its callback prints the list (errors: CLI::RuntimeError(status)).
CLI::App* add_baselines_command(CLI::App& app);

}  // namespace etalon::app
