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
#include "etalon/runtime/scenario/run_spec.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace etalon {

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

// A campaign is one RunSpec per law (the scenario's run: its start, body, program, controller,
// plant and duration, each law with its own gains) plus what it disperses, how a run is judged and
// the master seed. Run k of every law draws the same start, body and program.
struct Campaign {
  std::vector<RunSpec> laws;        // the nominal run of each law (load_campaign: one scenario)
  // Program and torque from the drawn program parameters; empty: each law's own program and
  // torque (then nothing of the program is dispersed).
  EnvironmentModel environment;
  ConvergenceCriteria criteria;
  Dispersions dispersions;
  std::uint64_t seed = 1;
};

// The nominal start and body the dispersions are drawn around: ν*(0) = λ̄°(0)∘λ(0),
// Δω_X(0) = ω_X(0) − ν̄*∘ω_Z°(0)∘ν*, the plant's inertia.
NominalRun nominal_run(const RunSpec& spec);

// The gains law `law` flies in the run: the nominal ones, with the drawn p0, q0 (scalar laws) and
// component factors. std::invalid_argument for gains the law refuses (unstable: require_stable_gains).
LawGains run_gains(const RunSpec& law, const RunDraw& draw);

// Run `draw` of law `law`: its nominal RunSpec with the drawn gains, the drawn body (the plant's;
// the law's too unless the spec gives the law its own model of J), the environment, the start
// λ(0) = λ°(0)∘ν*(0), ω_X(0) = ν̄*∘ω_Z°(0)∘ν* + Δω_X(0), settling counted to criteria.settle_deg.
// std::invalid_argument naming the value for anything the run's law, body or program refuses.
RunSpec build_run(const Campaign& campaign, std::size_t law, const RunDraw& draw);

// Checks a campaign before any run: at least one law, every law's nominal run flyable
// (require_flyable) with gains of the law's structure (a baseline: no gain dispersion, no
// mid-interval torque, attitude at every step), the laws on one controller and duration, the
// criteria and intervals finite and ordered; std::invalid_argument naming the value.
void require_valid_campaign(const Campaign& campaign);

}  // namespace etalon
