#pragma once
// A user's own case from a scenario file (docs/scenario.md):
//   etalon simulate SCENARIO [--csv FILE] [--json FILE] [--duration S]
//       the runtime closed loop (continuous law, Boost.Odeint, or the OnboardController at
//       "controller": {"rate_hz": N}); CSV columns as `crosscheck --csv`, the exact transient in ref*;
//   etalon crosscheck SCENARIO [--json FILE] [--csv DIR] [--duration S]
//       the case closed on Simbody against the exact transient.
// The file is read, the case built and its envelope and work budget checked (scenario_envelope.hpp)
// before anything runs; a malformed file exits 2 naming the field. The output paths are checked
// before the run and the outputs written as a set after it (output_files.hpp), so a refused or
// failed run leaves no output file. Exit status: 0 within "mu_tolerance", 1 not or diverged (a
// loop that met a state outside its range or did not stay finite: "status": "diverged", no CSV),
// 2 bad input, 70 internal error. A classical baseline ("law": "baseline:…") has no exact transient:
// its run is set beside its small-angle prediction, labelled so, and exits 0 when it flies to the
// end (1 diverged); its crosscheck compares Simbody with the runtime loop (the second implementation)
// and with the prediction.
#include <CLI/CLI.hpp>

#include <string>

namespace etalon {
struct FlownRun;
}  // namespace etalon

namespace etalon::app {

// The samples of a run as CSV, the columns of sample_columns (flight_record.hpp; docs/scenario.md):
// a paper law's t, q0..q3, w1..w3, s, om0, mu0..mu3, ref0..ref3, u1..u3, a baseline's t, q0..q3,
// w1..w3, nu0..nu3, sign, phi_deg, phi_lin_deg, u1..u3; std::runtime_error if it cannot be written.
void write_samples_csv(const FlownRun& run, const std::string& path);

// Adds `simulate`; its callback runs the case and throws CLI::RuntimeError(status) (as `design`).
CLI::App* add_simulate_command(CLI::App& app);

// `crosscheck SCENARIO`: returns the exit status; std::invalid_argument for bad input.
// has_json, has_csv: the options were given (an empty path given is refused).
// engine: "simbody", "mujoco" or "all" (crosscheck_command.hpp).
int crosscheck_case(const std::string& scenario, const std::string& json_path, bool has_json,
                    const std::string& csv_dir, bool has_csv, double duration, const std::string& engine);

}  // namespace etalon::app
