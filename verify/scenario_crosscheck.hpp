#pragma once
// A scenario's run closed on Simbody (crosscheck.hpp, simbody_closed_loop.hpp): the same run the
// runtime loop flies (etalon/runtime/scenario/fly.hpp), the Simbody plant in place of the runtime's.
#include "etalon/runtime/scenario/fly.hpp"
#include "verify/crosscheck.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace etalon {

// The continuous law on Simbody (verify/crosscheck.hpp), the case's rows every output_interval.
CrosscheckResult crosscheck_on_simbody(const RunSpec& c);

// A baseline closed on Simbody (verify/simbody_closed_loop.hpp, its `control`), set beside the same
// baseline in the runtime loop (a second implementation of the same closed loop: they must agree)
// and beside its small-angle prediction (which it need not: a figure, not a check).
struct BaselineCrosscheck {
  struct Row {
    double t, phi_simbody_deg, phi_runtime_deg, phi_lin_deg;
    Eigen::Vector4d q;   // λ from Simbody
    Eigen::Vector3d w, u;
  };
  std::vector<Row> rows;             // every output_interval
  double max_runtime_deviation_deg = 0;  // max |φ_Simbody − φ_runtime| at the rows (the check)
  std::size_t rows_compared = 0;         // rows on the runtime loop's piece ends (baseline_loop.hpp)
  double max_phi_deviation_deg = 0;      // max |φ_Simbody − φ_lin| at the rows (the figure)
  double tolerance_deg = 0;
  long steps = 0;
  double wall_s = 0;
  bool passed() const { return max_runtime_deviation_deg <= tolerance_deg; }
};
// The agreement asked of Simbody and the runtime loop on a baseline's φ, degrees: under 10x the
// measured 1.8e-8 to 2.4e-8° of the four kinds from 170° and 2.8e-11° of the 179.5° chatter case.
inline constexpr double baseline_crosscheck_tolerance_deg = 2e-7;
BaselineCrosscheck crosscheck_baseline_on_simbody(const RunSpec& c);

}  // namespace etalon
