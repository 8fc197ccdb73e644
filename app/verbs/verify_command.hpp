#pragma once
// `etalon verify [--law ID] [--witness-points N] [--json FILE]`: each law's closed loop proved by
// computer algebra (closed_loop_proof.hpp) and its steps against the derivation (errata.hpp), then
// each scalar law that names its quaternion-gain law as that law at p_v = q_v = 0 (2.10). One row
// per law on stdout, the report in --json. Exit 1 if a proof, a step or a special case fails.
#include "app/cli/progress.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace etalon::app {

struct VerifyOptions {
  std::string law, json;   // law: "" for every law of the catalogue
  int witness_points = 16;
  const CLI::Option* json_option = nullptr;
};

CLI::App* add_verify_command(CLI::App& app, VerifyOptions& options);
int run_verify(const VerifyOptions& options, Verbosity verbosity);

}  // namespace etalon::app
