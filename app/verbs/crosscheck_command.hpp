#pragma once
// `etalon crosscheck [--engine simbody|mujoco|all] [--law ID]... [--json FILE] [--csv DIR]
// [--duration S]`: the built-in cases (verify/crosscheck.hpp), each law's generated kernel closed
// around Simbody's (default) or MuJoCo's rigid body against the exact transient of its reference
// form; one row per case, one CSV per case in --csv DIR. `all`: each case on the runtime loop and
// both engines, each against the exact transient, and Simbody against MuJoCo (verify/every_engine.hpp),
// a CSV per case and engine. Their work is checked against the budget before they run
// (scenario_envelope.hpp; MuJoCo's steps, crosscheck.hpp). Exit 1 if a case exceeds the tolerance.
// `etalon crosscheck SCENARIO ...`: a scenario file's own case instead (case_commands.hpp).
#include "app/cli/progress.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace etalon::app {

struct CrosscheckOptions {
  std::vector<std::string> laws;   // by id or equations; empty: every law
  std::string json, csv, scenario;   // scenario: a scenario file, "" for the built-in cases
  std::string engine = "simbody";    // simbody, mujoco or all
  double duration = 0;               // simulated seconds per case; 0: the cases' own (300 s)
  const CLI::Option *json_option = nullptr, *csv_option = nullptr;
};

CLI::App* add_crosscheck_command(CLI::App& app, CrosscheckOptions& options);
int run_crosscheck(const CrosscheckOptions& options, Verbosity verbosity);

}  // namespace etalon::app
