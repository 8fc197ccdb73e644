#pragma once
// A whole case from a scenario file (docs/scenario.md): the keys a case adds to the design keys of
// design_scenario.hpp, and the runnable case `etalon simulate` and `etalon crosscheck SCENARIO`
// build from it. Everything is checked while the file is read and the case is built, before
// anything runs; every failure is std::invalid_argument naming the file and the field.
#include "etalon/runtime/scenario/design_scenario.hpp"
#include "etalon/runtime/scenario/scenario_fields.hpp"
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

struct ScenarioCase {
  std::string path;            // the scenario file
  ScenarioSpec spec;
  LoopSetup setup;             // law, gains, the law's inertia; setup.plant: where the plant differs
  std::shared_ptr<const ProgramMotion> program;
  ExternalTorque torque;       // M_X applied to the body and told to the law (empty: none)
  BodyState initial;
  double duration = 0;         // s (the file's, or the command line's override)
  double output_interval = 1;  // s
  double rate_hz = 0;          // 0: continuous law
  double mu_tolerance = 1e-7;
  std::string regime;          // crosscheck label: the scalar regime, "matrix", "quaternion"
  GyroErrors gyro;             // the sampled controller's gyro ("gyro"; none: the exact rate)
  std::uint64_t gyro_seed = 1;
  // "attitude_sensor": fixes every fix_every control steps (0: none), their noise, the fix gain,
  // the bias-estimate gain (0: no estimate), the sensor's seed.
  std::size_t fix_every = 0;
  double fix_noise_rad = 0, fix_gain = 1, fix_bias_gain = 0;
  std::uint64_t fix_seed = 2;
  // A classical baseline ("law": "baseline:…") flies instead of setup.law (baseline_loop.hpp); setup
  // then holds (5.7)-(5.12) with p0 = 2ζω_n, q0 = ω_n², the same linear specification, which the
  // checks before the run (work budget, step bound) use and nothing flies.
  std::optional<BaselineSpec> baseline{};
  std::string law_name() const { return spec.law_name(); }
  std::string law_equations() const { return spec.law_equations(); }
  // True when the file gives "actuator" or "model": the plant is not the law's model.
  bool plant_differs() const { return setup.plant.actuator.limits_torque() || setup.plant.actuator.limits_rate() ||
                                      setup.plant.inertia.has_value() || static_cast<bool>(setup.plant.unmodelled); }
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

}  // namespace etalon
