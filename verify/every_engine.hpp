#pragma once
// One case on every engine and on the runtime loop: the runtime loop's continuous law against the
// exact transient (fly.hpp), each engine against it (crosscheck.hpp), and the engines against each
// other (engine_agreement.hpp). A baseline has no exact transient: each engine against the runtime
// loop (scenario_crosscheck.hpp), and the engines against each other.
#include "etalon/runtime/scenario/run_spec.hpp"
#include "verify/crosscheck.hpp"
#include "verify/engine_agreement.hpp"
#include "verify/scenario_crosscheck.hpp"

#include <cstddef>
#include <string>

namespace etalon {

// The runtime loop's run of a built-in case: the case's law, gains, start, program and disturbance,
// the continuous law on its own model, the scenario's duration, rows and tolerance.
RunSpec run_spec_of(const CrosscheckScenario& scenario, const CrosscheckCase& c);

// The runtime loop's part: the continuous law on the law's own model.
struct RuntimeLoopFigure {
  double max_mu_error = 0, max_mu_error_time = 0;  // over the run's continuous solution (run_figures.hpp)
  std::string divergence;                          // empty: the run completed
  long samples = 0;                                // accepted steps + 1
  bool passed(double tolerance) const { return divergence.empty() && max_mu_error <= tolerance; }
};

struct EveryEngineCrosscheck {
  RuntimeLoopFigure runtime;
  CrosscheckResult simbody, mujoco;
  EngineAgreement agreement;  // Simbody against MuJoCo
  double tolerance = 0;
  bool passed() const {
    return runtime.passed(tolerance) && simbody.passed() && mujoco.passed() && agreement.passed();
  }
};

// A built-in case (crosscheck.hpp's scenario) on the runtime loop and both engines.
EveryEngineCrosscheck crosscheck_every_engine(const CrosscheckScenario& scenario, const CrosscheckCase& c);
// A scenario's run: the continuous law on its own model (the controller's rate, the actuator, the
// gyro and the model error are simulate's), on the runtime loop and both engines.
EveryEngineCrosscheck crosscheck_every_engine(const RunSpec& spec);

struct BaselineEveryEngine {
  BaselineCrosscheck simbody, mujoco;            // each against the runtime loop
  double max_engine_deviation_deg = 0;           // max |φ_Simbody − φ_MuJoCo| at the rows
  std::size_t rows = 0;
  double tolerance_deg = 0;
  bool passed() const {
    return simbody.passed() && mujoco.passed() && max_engine_deviation_deg <= tolerance_deg;
  }
};
BaselineEveryEngine crosscheck_baseline_every_engine(const RunSpec& spec);

}  // namespace etalon
