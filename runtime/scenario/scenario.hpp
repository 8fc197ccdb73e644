#pragma once
// The scenario library's main header (etalon::scenario, pkg-config etalon-scenario): a scenario file
// (docs/scenario.md) read within one envelope into a RunSpec, and the run flown.
//
//   const etalon::RunSpec spec = etalon::load_scenario("examples/slew_170.json");
//   const etalon::FlownRun run = etalon::fly(spec);   // run.samples, run.max_mu_error, …
//
// load_scenario refuses (std::invalid_argument naming the file, the key and the bound) anything
// outside the envelope or the work budget (scenario_envelope.hpp) before the run; fly() then flies
// it (fly.hpp), a divergence after the start being the run's outcome (FlownRun::diverged).
#include "etalon/runtime/scenario/case_scenario.hpp"
#include "etalon/runtime/scenario/fly.hpp"
#include "etalon/runtime/scenario/run_spec.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace etalon {

// The scenario file at `path` as the run it describes (load_case, case_scenario.hpp).
RunSpec load_scenario(const std::string& path);
// The same for a scenario already read as JSON; `path` names it in messages and anchors a tracking
// program's relative "csv" path.
RunSpec load_scenario(const nlohmann::json& scenario, const std::string& path);

}  // namespace etalon
