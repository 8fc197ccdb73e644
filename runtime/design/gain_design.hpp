#pragma once
// Scalar gains p0, q0 of (5.1)-(5.6)/(5.7)-(5.12) from the transient a mission asks for (sec. 3,
// "gains from the required quality of the transient"). Every component of μ obeys
// μ̈ + p0 μ̇ + q0 μ = 0, i.e. a second-order system with
//   p0 = 2 ζ ω_n,  q0 = ω_n²   (damping ratio ζ, natural frequency ω_n).
//
// Settling time and overshoot are properties of the gains, defined on the canonical response: the
// transient from an attitude error with no rate error, μ(0) = μ0 ≠ 0, μ̇(0) = 0. Then
// μ(t) = a(t) μ0 with a scalar a(0) = 1 (exact_transient.hpp), and
//   settling time T_s(band) = inf { T ≥ 0 : |μ(t)| ≤ band·|μ(0)| for every t ≥ T }
//                           = the last time |a(t)| = band (band 0.02 or 0.05: the 2 % / 5 % criteria),
//   overshoot               = max_{t ≥ 0} −a(t) = max_t −⟨μ(t), μ(0)⟩ / |μ(0)|²,
// the classic step-response figures (the step response is 1 − a(t)). Both come from the exact
// transient (ScalarTransient), not from envelope approximations such as T_s ≈ 4/(ζ ω_n): the
// overshoot exp(−πζ/√(1−ζ²)) is the exact value of −a at its first extremum t = π/ω_d, and T_s is
// the root of |a(t)| = band bracketed between consecutive exact extrema t_k = kπ/ω_d (TOMS 748).
#include "etalon/runtime/flight/scalar_gains.hpp"

#include <stdexcept>
#include <string>

namespace etalon {

// The request could only be met by a marginal or unstable loop (ζ ≤ 0, ω_n ≤ 0, overshoot ≥ 100 %,
// an infinite settling time): named separately from plain bad input so callers can tell them apart.
class UnstableRequest : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct Damping {
  double zeta;     // ζ = p0 / (2 √q0)
  double omega_n;  // ω_n = √q0, rad/s
};

// p0 = 2 ζ ω_n, q0 = ω_n². ζ, ω_n finite (std::invalid_argument naming the value otherwise);
// ζ ≤ 0 or ω_n ≤ 0 → UnstableRequest (ζ = 0 or ω_n = 0 is marginal, negative values unstable).
ScalarGains gains_from_damping(double zeta, double omega_n);
// The inverse: ζ and ω_n of given gains.
Damping damping_of(const ScalarGains& gains) noexcept;

// Canonical overshoot (fraction, 0.1 = 10 %): exp(−πζ/√(1−ζ²)) when underdamped, 0 otherwise.
double overshoot(const ScalarGains& gains);
// ζ whose canonical overshoot equals `overshoot` (fraction): −ln OS / √(π² + ln² OS); 0 → ζ = 1
// (critical damping, the fastest loop without overshoot). Not finite or < 0 → std::invalid_argument;
// ≥ 1 → UnstableRequest (only ζ ≤ 0 overshoots by 100 % or more).
double damping_for_overshoot(double overshoot);

// The settling band as a fraction of |μ(0)|: finite and 0 < band < 1, else std::invalid_argument.
double require_band(double band);

// Canonical settling time T_s(band) of the gains, seconds (definition above).
double settling_time(const ScalarGains& gains, double band);
// ω_n T_s: the settling time at ω_n = 1, a function of ζ and band only.
double normalized_settling_time(double zeta, double band);

// Gains with canonical settling time `settling` (s) and damping ζ: ω_n = (ω_n T_s)(ζ, band) / T_s.
// settling not finite or ≤ 0 → std::invalid_argument (infinite → UnstableRequest: marginal).
ScalarGains gains_for_settling(double settling, double band, double zeta);
// The same with ζ from the overshoot (fraction): the requested overshoot is met exactly.
ScalarGains gains_for_settling_and_overshoot(double settling, double band, double overshoot);

}  // namespace etalon
