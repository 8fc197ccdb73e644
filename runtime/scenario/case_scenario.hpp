#pragma once
// A whole case from a scenario file (docs/scenario.md): the keys a case adds to the design keys of
// design_scenario.hpp, and the runnable case `etalon simulate` and `etalon crosscheck SCENARIO`
// build from it. Everything is checked while the file is read and the case is built, before
// anything runs; every failure is std::invalid_argument naming the file and the field.
#include "etalon/runtime/scenario/design_scenario.hpp"
#include "etalon/runtime/scenario/fly.hpp"
#include "etalon/runtime/scenario/scenario_fields.hpp"
#include "etalon/runtime/scenario/run_spec.hpp"
#include "etalon/runtime/scenario/scenario_envelope.hpp"
#include "etalon/runtime/simulation/simulation.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>

namespace etalon {

// The case keys, for the unknown-key message.
inline constexpr const char* case_keys_known =
    "description, gains, initial, controller, duration, output_interval, mu_tolerance, actuator, gyro, model, "
    "attitude_sensor";

// Reads `key` if it is a case key or the object/string form of "program" or "disturbance" (true),
// else leaves it to the design keys (false). Program objects are built here (a tracking stream is
// read and checked for consistency here, its "csv" path relative to the scenario file).
bool read_case_key(const FileError& err, const std::string& key, const nlohmann::json& value,
                   ScenarioSpec& spec);

// A scenario file's run (RunSpec) and the file's values it came from (the design keys, the
// program's description, the tracking stream: what `design`, describe() and the outputs' input
// set read).
// The refusals of a scenario's values alone and together, whatever the file is for (a whole case,
// or the design keys `etalon design` reads): the start's two forms, the program's keys, each inertia
// tensor (the plant's and the law's model) within the envelope, the gyro, attitude sensor and
// actuator rate limit only on the sampled controller, a fix rate dividing the controller's, a
// baseline's sensor and torque forms. std::invalid_argument naming the file and the key.
void require_consistent_scenario(const FileError& err, const ScenarioSpec& spec);

struct ScenarioCase : RunSpec {
  ScenarioSpec spec;
  WorkEstimate work{};  // the run's estimated work (scenario_envelope.hpp), within the budget
};
// The inputs of its run, which no output may be: `path` and spec.stream_csv (if a tracking program).

// Reads and checks the file and builds the case. The keys law, gains, inertia, program, duration
// and a start ("initial", or "angle_deg" with "axis") are required. duration_override > 0
// replaces the file's duration (a short CI run of a long case; refusals name it "--duration"). A
// tracking stream must cover [0, duration]. Every value must be within the envelope and the run
// within the work budget of scenario_envelope.hpp (estimated here, before it runs); a sampled
// run's output_interval a whole number of steps, its step within the onboard bound at the start.
ScenarioCase load_case(const std::string& path, double duration_override = 0);
// The same for the file's JSON already read (campaign_file.hpp: one case per law of a campaign).
ScenarioCase load_case_json(const std::string& path, const nlohmann::json& j, double duration_override = 0);

// One line describing the case.
std::string describe(const ScenarioCase& c);

// Flies the case (fly.hpp); a refusal of the runtime at the start that the reader let through (the
// two disagree) is std::invalid_argument naming the file and the key it comes from ("refused
// during the run: …"), as every other refusal of the file.
FlownRun fly_case(const ScenarioCase& c, const FlyOptions& options = {});
// That refusal: std::invalid_argument naming the file, the key `what` comes from and `what`.
[[noreturn]] void refused_during_run(const ScenarioCase& c, const std::string& what);

}  // namespace etalon
