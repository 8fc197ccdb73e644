#pragma once
// Gains from limits: for a scenario (start, program, inertia, law) the fastest settling whose
// exact transient keeps the peak rate error, the peak |ε_X| and the peak |U_X| within given bounds
// (transient_peaks.hpp computes the peaks from the exact solution, no simulation).
//
// The family searched: ζ fixed (default 1, critical) or ζ on a range [ζ_min, ζ_max]. For a fixed ζ
// the canonical settling time is (ω_n T_s)(ζ)/ω_n, so the fastest design is the largest feasible
// ω_n. Feasibility need not be monotone in ω_n (a time-varying program can make a faster loop
// meet the limits where a slower one does not: its transient peaks then fall on quieter parts of
// the program), so the search is:
//   1. a feasible point: ω_n = 1, then a first guess from the peaks' scaling there (rate ∝ ω_n,
//      ε and U ∝ ω_n²), then halving until feasible (stopping when the worst ratio peak/bound no
//      longer improves: the limits are then unattainable);
//   2. doubling until infeasible, then a fine geometric scan (ratio scan_ratio) from half that
//      point upward until scan_span times the largest feasible grid point found is infeasible;
//   3. TOMS 748 (boost::math::tools::toms748_solve) on g(ln ω_n) = max_i peak_i/bound_i − 1
//      between the largest feasible grid point and the next one, until the bracket is
//      log_tolerance wide; the result is its feasible end (every peak ≤ its bound).
// Feasible windows narrower than one scan_ratio step, or beyond scan_span, can be missed. On a ζ
// range, the fastest designs at `zeta_points` equally spaced ζ are compared and the best one's
// neighbourhood refined by Brent's method (boost::math::tools::brent_find_minima, at most 12
// iterations) on the settling time.
#include "etalon/runtime/design/gain_design.hpp"
#include "etalon/runtime/design/transient_peaks.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace etalon {

// Bounds on the transient's peaks; infinity = no bound. Each must be > 0 (NaN and ≤ 0 are bad
// input), and a search needs at least one finite bound.
struct Limits {
  double max_rate = std::numeric_limits<double>::infinity();    // |δω_X| or |Δω_X|, rad/s
  double max_accel = std::numeric_limits<double>::infinity();   // |ε_X|, rad/s²
  double max_torque = std::numeric_limits<double>::infinity();  // |U_X|, N·m
};
void require_limits(const Limits& limits, bool need_one);

// The predicted figures of a design: canonical settling time and overshoot (gain_design.hpp) and
// the peaks along the scenario's exact transient.
struct PredictedFigures {
  double settling_s;
  double overshoot;  // fraction
  double peak_rate;
  double peak_accel;
  double peak_torque;
};

struct GainDesign {
  ScalarGains gains;
  Damping damping;
  double band;
  PredictedFigures predicted;
  TransientPeaks peaks;
};

GainDesign predict(const ScalarGains& gains, const DesignScenario& scenario, double band,
                   const PeakOptions& options = {});

// max over the finite bounds of peak/bound (≤ 1: within the limits), and the name of the bound
// that attains it ("peak_rate", "peak_accel", "peak_torque").
double limit_ratio(const PredictedFigures& figures, const Limits& limits);
const char* binding_limit(const PredictedFigures& figures, const Limits& limits);
// "settling 4.21 s, overshoot 4.6 %, peak rate 0.1 rad/s, peak accel …, peak torque … N m"
std::string describe(const GainDesign& design);

// A specification no stable design meets; closest() is the nearest attainable design (the smallest
// limit ratio found, or the fastest design within the limits when a settling time was too short).
class UnattainableSpecification : public std::runtime_error {
 public:
  UnattainableSpecification(const std::string& what, const GainDesign& closest)
      : std::runtime_error(what), closest_(closest) {}
  const GainDesign& closest() const noexcept { return closest_; }

 private:
  GainDesign closest_;
};

struct LimitSearch {
  double zeta_min = 1;  // ζ_min = ζ_max: fixed ζ
  double zeta_max = 1;
  int zeta_points = 9;  // grid on a ζ range
  double omega_min = 1e-3;  // rad/s: the search range of ω_n
  double omega_max = 1e3;
  double log_tolerance = 1e-7;  // final bracket width in ln ω_n (relative width in ω_n)
  double scan_ratio = 1.0905077326652577;  // 2^(1/8)
  double scan_span = 8;
  PeakOptions peaks;
};

// The fastest design of the family within the limits. Bad limits or family → std::invalid_argument
// (ζ ≤ 0: UnstableRequest); no ω_n in [omega_min, omega_max] within the limits →
// UnattainableSpecification. If the limits still hold at omega_max, that design is returned.
GainDesign fastest_within_limits(const DesignScenario& scenario, const Limits& limits, double band,
                                 const LimitSearch& search = {});

// A design fixed by other specifications (ζ and ω_n, or settling and overshoot) checked against
// limits: returns if every peak is within its bound, else throws UnattainableSpecification whose
// closest() is the fastest design within the limits at the same ζ.
void require_within_limits(const GainDesign& design, const DesignScenario& scenario,
                           const Limits& limits, const LimitSearch& search = {});

}  // namespace etalon
