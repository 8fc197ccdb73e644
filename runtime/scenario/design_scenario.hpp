#pragma once
// The scenario `etalon design` evaluates peaks on: its built-in default, its JSON file form and
// its conversion to the runtime's DesignScenario.
//
// JSON scenario file (every key optional, defaults below; any other key is an error):
//   {"law": "law_5_7_5_12" | "(5.1)-(5.6)" | …,  a regular scalar-gain law of the catalogue, by id or
//                                             equation numbers
//    "angle_deg": 120,                        initial error angle φ, degrees
//    "axis": [1, -2, 0.5],                    error axis (program axes), normalized, non-zero
//    "rate_error": [0.01, -0.02, 0.015],      initial rate error, rad/s, body axes, in the
//                                             law's sense (δω_X(0) or Δω_X(0))
//    "inertia": [12, 9, 7, 0.8, -0.5, 0.3],   J11 J22 J33 J12 J13 J23, kg m²
//    "disturbance": [0, 0, 0],                constant external torque M_X, N m (compensated)
//    "program": "rest" | "coning",
//    "coning": [0.3, 0.2, 1.3, 0.05, 0.4, 0.9],   θ1 rate, amplitude, frequency; θ2 the same
//    "program_attitude": [1, 0, 0, 0]}        λ°(0), unit, scalar first
// The same file can describe a whole case for `etalon simulate` / `etalon crosscheck` (more keys,
// object forms of "program" and "disturbance", an absolute "initial" state): docs/scenario.md,
// read by case_scenario.hpp. `design` uses the law, start, inertia, program and disturbance of it.
// The start: λ(0) = λ°(0)∘ν*(0), ν*(0) = exp(axis φ/2); ω_X(0) = ω_Z°(0) + rate_error (δ) or
// ν̄*∘ω_Z°(0)∘ν* + rate_error (Δ); the controller starts at s = 1, ω0 = 0.
#include "etalon/runtime/scenario/scenario_fields.hpp"
#include "etalon/runtime/design/transient_peaks.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "etalon/runtime/flight/baseline_law.hpp"
#include "etalon/runtime/flight/body_state.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/orbital_frame_program.hpp"
#include "etalon/runtime/simulation/actuator.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "etalon/runtime/simulation/simulation.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>

namespace etalon {

struct ScenarioSpec {
  // The built-in default scenario's law; any law of the catalogue by id or equation numbers.
  Law law = Law::find("(5.7)-(5.12)");
  double angle_deg = 120;
  Eigen::Vector3d axis{1, -2, 0.5};
  Eigen::Vector3d rate_error{0.01, -0.02, 0.015};
  std::array<double, 6> inertia{12, 9, 7, 0.8, -0.5, 0.3};
  Eigen::Vector3d disturbance = Eigen::Vector3d::Zero();
  bool coning = false;
  std::array<double, 6> coning_parameters{0.3, 0.2, 1.3, 0.05, 0.4, 0.9};
  Eigen::Quaterniond program_attitude = Eigen::Quaterniond::Identity();

  // The keys of a whole case (docs/scenario.md, case_scenario.hpp); unset in a design-only file.
  std::set<std::string> keys;                           // top-level keys the file has
  std::shared_ptr<const ProgramMotion> program_motion;  // "program" as an object; else rest/coning
  std::string program_description;                     // one line for describe()
  std::shared_ptr<const OrbitalFrameProgram> orbit;     // of an orbital program
  bool gravity_gradient = false;                        // "disturbance": "gravity_gradient"
  std::optional<BodyState> initial;                     // "initial": {"attitude", "rate"}
  std::optional<LawGains> gains;                        // "gains" (the law's structure, or from `damping`)
  // "gains": {"zeta", "omega_n"[, "hysteresis"]}: the specification of the small-angle linearization,
  // which a baseline takes as it is and a paper law as p0 = 2ζω_n, q0 = ω_n² (P0, Q0 = those times E;
  // p = (2ζω_n, 0), q = (ω_n², 0)) (resolve_gains, case_scenario.cpp).
  struct Damping {
    double zeta = 1, omega_n = 1;
    std::optional<double> hysteresis;
  };
  std::optional<Damping> damping;
  // "law": "baseline:" + an id of baselines() (quaternion_pd, hysteretic_quaternion_pd,
  // mrp_pd_j_scaled, basilisk_mrp_pd, …): a classical baseline (runtime/flight/baseline.hpp)
  // instead of a law of the catalogue; `law` then only sets the start's rate-error sense (Δω_X,
  // body axes, as (5.7)-(5.12)).
  std::optional<BaselineSpec> baseline;
  // The law's name in every output: the catalogue id, or "baseline:…".
  std::string law_name() const { return baseline ? baseline->name() : std::string(law.id()); }
  std::string law_equations() const { return baseline ? std::string("baseline") : std::string(law.equations()); }
  double rate_hz = 0;                                   // "controller": 0 = continuous
  SampledTorque torque_form = SampledTorque::at_sample;  // "controller.torque": "sample" | "mid_interval"
  double duration = 0;                                  // "duration", s
  double output_interval = 1;                           // "output_interval", s
  double mu_tolerance = 1e-7;                           // "mu_tolerance"
  std::string description;                              // "description"
  std::string stream_csv;                               // a tracking program's CSV (an input)
  double program_frequency = 0;                         // rad/s: a coning program's largest |w|
  // Where the plant differs from the law's model (case_scenario.cpp; simulate and the campaigns).
  ActuatorLimits actuator;                              // "actuator"
  GyroErrors gyro;                                      // "gyro" (sampled controller)
  std::uint64_t gyro_seed = 1;                          // "gyro.seed"
  std::optional<std::array<double, 6>> model_inertia;   // "model.inertia": the law's J
  Eigen::Vector3d unmodelled = Eigen::Vector3d::Zero(); // "model.unmodelled_disturbance"
  double fix_rate_hz = 0;                               // "attitude_sensor.rate_hz": 0 = none
  double fix_noise_rad = 0, fix_gain = 1, fix_bias_gain = 0;
  std::uint64_t fix_seed = 2;
};

// "rest" → false, "coning" → true.
bool parse_program(const std::string& name);

// Reads the file over `spec` (keys absent from the file keep spec's values). Throws
// std::invalid_argument naming the file and the bad key or value: unreadable file (a directory, a
// device, beyond 16 MiB: input_files.hpp), invalid JSON or nested deeper than 64 levels, not an
// object, unknown key, wrong type or length, non-finite number, a value outside the envelope of
// scenario_envelope.hpp; and whatever simulate refuses of the same file (a whole case: every
// refusal of load_case; design keys only: require_consistent_scenario).
void read_scenario_file(const std::string& path, ScenarioSpec& spec);
// The same for the file's JSON already read (a campaign file's case for one of its laws); `path`
// names the file in messages and anchors relative paths.
void read_scenario_json(const std::string& path, const nlohmann::json& j, ScenarioSpec& spec);

// Refuses (err.bad_value on key) a coning angle θ = a t + b sin(w t) outside the envelope
// (scenario_envelope.hpp): |a|, |w|, |a| + |b w| within max_rate, |b| within max_coning_amplitude.
void check_coning_angle(const FileError& err, const std::string& key, const nlohmann::json& value, double a,
                        double b, double w);

// The unit vector along a non-zero axis, scaled by its largest |component| first so that no
// finite axis overflows (|[1e200, 1e200, 0]|² would); UnitX for the zero axis.
Eigen::Vector3d unit_axis(const Eigen::Vector3d& axis);

// The runtime scenario; std::invalid_argument for a zero axis with φ ≠ 0, a non-unit program
// attitude, non-finite values or an inertia tensor that is not symmetric positive definite.
DesignScenario build_scenario(const ScenarioSpec& spec);
// Peak sampling for the program: max_step = 1 / (the coning angles' largest rate or frequency).
PeakOptions peak_options(const ScenarioSpec& spec);
// One line for the report.
std::string describe(const ScenarioSpec& spec);

}  // namespace etalon
