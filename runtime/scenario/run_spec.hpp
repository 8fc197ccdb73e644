#pragma once
// One run as a value: everything `fly` (fly.hpp) needs and nothing else. A scenario file gives one
// (load_scenario, scenario.hpp); a campaign gives one per law and run (its nominal RunSpec with the
// run's draws applied, campaign.hpp); a C++ or Python caller can fill one in. The law (or a
// classical baseline), its gains and model of the body, where the plant differs from that model
// (actuators, the true inertia, a torque the law is not told of), the program λ°(t) and the
// external torque M_X, the start, the controller (continuous, or the OnboardController at rate_hz
// with its gyro and attitude sensor), the duration and the outputs.
#include "etalon/runtime/flight/baseline_law.hpp"
#include "etalon/runtime/flight/body_state.hpp"
#include "etalon/runtime/flight/external_torque.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "etalon/runtime/simulation/simulation.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace etalon {

struct RunSpec {
  explicit RunSpec(LoopSetup loop) : setup(std::move(loop)) {}

  std::string path;            // the scenario file it was read from (empty: built in code)
  LoopSetup setup;             // law, gains, the law's inertia; setup.plant: where the plant differs
  std::shared_ptr<const ProgramMotion> program;
  ExternalTorque torque;       // M_X applied to the body and told to the law (never empty once read)
  BodyState initial;
  double duration = 0;         // s
  double output_interval = 1;  // s between the rows kept (a sampled run: a whole number of steps)
  double rate_hz = 0;          // 0: continuous law; else the OnboardController at rate_hz
  double mu_tolerance = 1e-7;  // the exactness claim max |μ − μ_exact| is checked against
  double settle_deg = 1.0;     // the settling time is the last downward crossing of φ through it
  IntegrationTolerances tolerances{};  // the continuous loop's (and the sampled loop's plant)
  std::string regime;          // crosscheck label: the scalar regime, "matrix", "quaternion", "baseline"
  GyroErrors gyro;             // the sampled controller's gyro (none: the exact rate)
  std::uint64_t gyro_seed = 1;
  // Attitude fixes of the sampled controller: every fix_every control steps (0: none), their noise
  // per axis (rad), the fix gain, the bias-estimate gain (0: no estimate), the sensor's seed.
  std::size_t fix_every = 0;
  double fix_noise_rad = 0, fix_gain = 1, fix_bias_gain = 0;
  std::uint64_t fix_seed = 2;
  // A classical baseline flies instead of setup.law (baseline_loop.hpp); setup then holds
  // (5.7)-(5.12) with p0 = 2ζω_n, q0 = ω_n², the same linear specification, which the checks before
  // the run (work budget, step bound) use and nothing flies.
  std::optional<BaselineSpec> baseline{};

  // The name in every output: the catalogue id, or "baseline:…".
  std::string law_name() const { return baseline ? baseline->name() : std::string(setup.law.id()); }
  std::string law_equations() const { return baseline ? std::string("baseline") : std::string(setup.law.equations()); }
  // True when the plant is not the law's model (actuator limits, the true inertia, an unmodelled torque).
  bool plant_differs() const {
    return setup.plant.actuator.limits_torque() || setup.plant.actuator.limits_rate() ||
           setup.plant.inertia.has_value() || static_cast<bool>(setup.plant.unmodelled);
  }
};

}  // namespace etalon
