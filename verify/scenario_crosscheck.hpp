#pragma once
// A scenario's run closed on an engine (crosscheck.hpp, engine.hpp): the same run the runtime loop
// flies (etalon/runtime/scenario/fly.hpp), Simbody's or MuJoCo's plant in place of the runtime's.
#include "etalon/runtime/scenario/fly.hpp"
#include "verify/crosscheck.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace etalon {

// The continuous law on `engine` (verify/crosscheck.hpp), the case's rows every output_interval.
CrosscheckResult crosscheck_on_engine(const RunSpec& c, Engine engine = Engine::simbody);

// A baseline closed on an engine (verify/closed_loop.hpp, its `control`), set beside the same
// baseline in the runtime loop (a second implementation of the same closed loop: they must agree)
// and beside its small-angle prediction (which it need not: a figure, not a check).
struct BaselineCrosscheck {
  struct Row {
    double t, phi_engine_deg, phi_runtime_deg, phi_lin_deg;
    Eigen::Vector4d q;   // λ from the engine
    Eigen::Vector3d w, u;
  };
  std::vector<Row> rows;             // every output_interval
  std::string engine;                    // "simbody", "mujoco"
  double max_runtime_deviation_deg = 0;  // max |φ_engine − φ_runtime| at the rows (the check)
  std::size_t rows_compared = 0;         // rows on the runtime loop's piece ends (baseline_loop.hpp)
  double max_phi_deviation_deg = 0;      // max |φ_engine − φ_lin| at the rows (the figure)
  double tolerance_deg = 0;
  long steps = 0;
  double wall_s = 0;
  bool passed() const { return max_runtime_deviation_deg <= tolerance_deg; }
};
// The agreement asked of Simbody and the runtime loop on a baseline's φ, degrees: under 10x the
// measured 1.8e-8 to 2.4e-8° of the four kinds from 170° and 2.8e-11° of the 179.5° chatter case.
inline constexpr double baseline_crosscheck_tolerance_deg = 2e-7;
BaselineCrosscheck crosscheck_baseline_on_engine(const RunSpec& c, Engine engine = Engine::simbody);

// MuJoCo's step for the run (crosscheck.hpp's mujoco_step_for of its fastest rate; a baseline's from
// its linear specification), and the refusal, before any work, of a run of more than
// kMaxMujocoSteps steps (std::invalid_argument naming the duration).
double mujoco_timestep(const RunSpec& c);
void require_mujoco_budget(const RunSpec& c);

}  // namespace etalon
