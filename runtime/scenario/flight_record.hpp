#pragma once
// One flown run as its outputs give it, one source for `etalon simulate` (--csv, --json) and the
// Python module's fly(): the samples as named columns, the divergence the outputs report, and the
// figures as the JSON record.
#include "etalon/runtime/scenario/fly.hpp"
#include "etalon/runtime/scenario/run_spec.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace etalon {

// The samples of a run, column by column. A paper law: t, q0..q3 (λ), w1..w3 (ω_X), s, om0,
// mu0..mu3 (the law's error variable), ref0..ref3 (its exact transient), u1..u3 (U_X). A baseline:
// t, q0..q3, w1..w3, nu0..nu3 (ν* on the integrated sign), sign, phi_deg, phi_lin_deg (the
// small-angle prediction), u1..u3.
struct SampleColumns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  // values[c][k]: column names[c] at sample k
};
SampleColumns sample_columns(const FlownRun& run);

// The divergence the outputs report: the run's own (FlownRun::diverged), or else the first figure,
// sample or exact-transient value that is not finite (state "final_error_deg", …, "the sample at
// t = 3", "exact transient"); none for a run that stayed finite to its end.
std::optional<RunDivergence> reported_divergence(const FlownRun& run);

// The controller as the records echo it: "continuous", or {"rate_hz": f} (with "torque":
// "mid_interval" when not the default form).
nlohmann::json controller_json(const RunSpec& spec);

// The record of a divergence: scenario, law, equations, controller, "status": "diverged", the
// state, time, message, likely cause and (when finite) the value.
nlohmann::json divergence_json(const RunSpec& spec, const RunDivergence& d);

// The run's record (`etalon simulate --json`): its figures and "status": "ok",
// "tolerance_exceeded" (max |μ − μ_exact| above spec.mu_tolerance) or, with reported_divergence,
// the divergence record. "scenario" is spec.path.
nlohmann::json flight_record_json(const RunSpec& spec, const FlownRun& run);

// The settling time as the records give it: the end time when φ is still above the level there.
double settled_time(const FlownRun& run) noexcept;

}  // namespace etalon
