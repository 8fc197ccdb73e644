#pragma once
// A scenario file of `--scenario` whose law is a classical baseline ("law": "baseline:…"): it has no
// exact transient and no proof, so it is not an example of the paper's laws. The report flies it as
// `etalon simulate` and `etalon crosscheck` do (against its small-angle prediction, and Simbody
// against the runtime loop) and shows it in a table of its own, marked as a baseline.
#include "etalon/runtime/scenario/case_scenario.hpp"
#include "verify/scenario_crosscheck.hpp"

#include <optional>
#include <string>
#include <vector>

namespace etalon::report {

struct BaselineExample {
  std::string path;   // the file as named (the caller's string: HTML only, escaped)
  ScenarioCase c;
  std::optional<FlownRun> run;           // empty: the run failed (`failure`)
  std::optional<BaselineCrosscheck> simbody, mujoco;  // empty: an engine's loop failed
  std::string failure;
  bool passed() const { return run && simbody && simbody->passed() && mujoco && mujoco->passed(); }
};

// Flies the case both ways; a failure of either is recorded, not thrown (std::invalid_argument, a
// caller's input, still is).
void fly_baseline_example(BaselineExample& e);

// The table: file (already made printable by the caller), law, final error, max torque, settling
// flown and predicted, max |φ − φ_lin|, sign switches, max |φ_Simbody − φ_runtime|, verdict.
std::string baseline_examples_html(const std::vector<BaselineExample>& examples,
                                   const std::vector<std::string>& printable_paths);

}  // namespace etalon::report
