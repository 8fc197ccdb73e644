#pragma once
// A user's own case from a scenario file (docs/scenario.md):
//   etalon simulate SCENARIO --csv FILE [--json FILE] [--duration S]
//       the runtime closed loop (continuous law, Boost.Odeint, or the OnboardController at
//       "controller": {"rate_hz": N}); CSV columns as `crosscheck --csv`, the exact transient in ref*;
//   etalon crosscheck SCENARIO [--json FILE] [--csv DIR] [--duration S]
//       the case closed on Simbody against the exact transient.
// The file is read and the case built before anything runs; a malformed file exits 2 naming the
// field. Outputs are written only after the run, through a temporary file renamed into place, so a
// refused or failed run leaves no output file. Exit status: 0 within "mu_tolerance", 1 not,
// 2 bad input, 70 internal error.
#include <CLI/CLI.hpp>

#include <string>

namespace etalon::app {

// Adds `simulate`; its callback runs the case and throws CLI::RuntimeError(status) (as `design`).
CLI::App* add_simulate_command(CLI::App& app);

// `crosscheck SCENARIO`: returns the exit status; std::invalid_argument for bad input.
int crosscheck_case(const std::string& scenario, const std::string& json_path,
                    const std::string& csv_dir, double duration);

}  // namespace etalon::app
