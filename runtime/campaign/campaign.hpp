#pragma once
// A Monte Carlo campaign: the laws it compares, the nominal body, start and program it disperses
// around, the controller, the convergence criteria, the dispersions and the master seed. Every law
// flies the same draws (run k of law A and of law B start from the same state, body and program),
// so laws are compared run by run. A run is a pure function of (campaign, run index).
#include "etalon/runtime/campaign/dispersions.hpp"
#include "etalon/runtime/flight/baseline_law.hpp"
#include "etalon/runtime/flight/external_torque.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "etalon/runtime/simulation/simulation.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace etalon {

struct CampaignLaw {
  Law law;
  LawGains gains;  // nominal; GainDispersion disperses them per run
  // A classical baseline flies instead (baseline_loop.hpp); `law` and `gains` are then
  // (5.7)-(5.12) with p0 = 2ζω_n, q0 = ω_n², its linear specification, used by no run.
  std::optional<BaselineSpec> baseline{};
  // The name in every output: the catalogue id, or "baseline:…".
  std::string name() const { return baseline ? baseline->name() : std::string(law.id()); }
  std::string equations() const { return baseline ? std::string("baseline") : std::string(law.equations()); }
};

// The program a run flies and the external torque M_X on the body (told to the law, as in the
// scenario files), with the program parameters as the model read them back from what it built.
struct Environment {
  std::shared_ptr<const ProgramMotion> program;
  ExternalTorque torque;  // never empty
  std::vector<std::pair<std::string, double>> parameters;
};
// Builds the environment from the run's drawn program parameters (RunDraw::program: name, value)
// and the run's body (a gravity-gradient torque depends on it). std::invalid_argument naming the
// parameter for values it refuses (the run is then refused).
using EnvironmentModel = std::function<Environment(
    const std::vector<std::pair<std::string, double>>& parameters, const InertiaTensor& inertia)>;

// Converged: no exception, and at the end φ ≤ final_error_deg and |Δω_X| ≤ final_rate_error.
// Settling time: the first time after which φ stays ≤ settle_deg.
struct ConvergenceCriteria {
  double final_error_deg = 0.1;
  double final_rate_error = 1e-3;  // rad/s
  double settle_deg = 1.0;
};

struct Campaign {
  std::vector<CampaignLaw> laws;
  NominalRun nominal;               // attitude error, rate error, body
  EnvironmentModel environment;     // program and torque (from the drawn program parameters)
  double duration = 300;            // s
  double rate_hz = 0;               // 0: continuous law; else the OnboardController at rate_hz
  SampledTorque torque_form = SampledTorque::at_sample;  // the held torque's form (simulation.hpp)
  GyroErrors gyro;                  // the sampled controller's gyro (gyro_sensor.hpp), its noise
                                    // from the run's stream "gyro.noise"
  // The law's model where it differs from the plant (LoopSetup::plant): the inertia tensor the law
  // is given (empty: the run's own, dispersed or not), a torque it is not told of, the actuators.
  std::optional<InertiaTensor> model_inertia;
  ExternalTorque unmodelled;
  ActuatorLimits actuator;
  // Attitude fixes of the sampled controller (AttitudeFixes, simulation.hpp): every `fix_every`
  // control steps (0: none), noise per axis (rad) from the run's stream "attitude_sensor.noise".
  std::size_t fix_every = 0;
  double fix_noise_rad = 0, fix_gain = 1, fix_bias_gain = 0;
  IntegrationTolerances tolerances{1e-10, 1e-10};  // continuous loop (fly_closed_loop)
  ConvergenceCriteria criteria;
  Dispersions dispersions;
  std::uint64_t seed = 1;
};

// The runnable run: the law with its drawn gains, the drawn body (the plant's; the law's too unless
// the campaign gives the law its own model_inertia), the
// environment, the start λ(0) = λ°(0)∘ν*(0), ω_X(0) = ν̄*∘ω_Z°(0)∘ν* + Δω_X(0).
struct RunCase {
  LoopSetup setup;
  Environment environment;
  BodyState initial;
  std::optional<BaselineSpec> baseline{};  // the campaign law's baseline, if it is one
};

// The gains law `law` flies in the run: the nominal ones, with the drawn p0, q0 (scalar laws) and
// component factors. std::invalid_argument for gains the law refuses (unstable: require_stable_gains).
LawGains run_gains(const CampaignLaw& law, const RunDraw& draw);

// std::invalid_argument naming the value for anything the run's law, body or program refuses.
RunCase build_run(const Campaign& campaign, std::size_t law, const RunDraw& draw);

// Checks a campaign before any run: at least one law, gains of each law's structure (a baseline:
// its ζ, ω_n, hysteresis; no gain dispersion, no mid-interval torque, attitude at every step), the duration,
// rate, tolerances, criteria and intervals finite and ordered; std::invalid_argument naming the value.
void require_valid_campaign(const Campaign& campaign);

}  // namespace etalon
