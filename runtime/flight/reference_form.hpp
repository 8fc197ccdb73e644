#pragma once
// A law's reference form (1.1)-(1.4) as the first-order linear system x' = A x, x = (μ, μ̇) — the
// homogeneous variable of the form and its rate — for its gains, and the asymptotic stability of
// μ = μ̇ = 0 from A's eigenvalues (Eigen only, so flight code can refuse unstable gains):
//   (1.1) y = ν_v, Θ_ξ:   ÿ = −(P0 + K(p_v)) ẏ − (Q0 + K(q_v)) y      (matrix gains)
//   (1.2) z = ν*_v, Θ_X:  z̈ = −(P0 − K(p_v)) ż − (Q0 − K(q_v)) z      (matrix gains)
//   (1.3) μ = N − 1:      μ̈ = −m(p) μ̇ − m(q) μ    (p∘μ̇, q∘μ)           (quaternion gains)
//   (1.4) μ = N* − 1:     μ̈ = −n(p) μ̇ − n(q) μ    (μ̇∘p, μ∘q)
// with P0 = diag(p0), K(v) y = v × y; scalar gains are P = p0 E, Q = q0 E in any form.
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/law_gains.hpp"

#include <Eigen/Core>

#include <complex>

namespace etalon {

// A (2d × 2d, d = law.error_dimension()): [[0, E], [−Q, −P]]. std::invalid_argument naming the law
// for gains of another structure than the law's; std::logic_error for a catalogue entry whose form
// does not fit its gain structure (matrix gains on a four-dimensional form).
Eigen::MatrixXd reference_form_system(const Law& law, const LawGains& gains);

// The largest real part of the eigenvalues of reference_form_system(law, gains).
double reference_form_max_real_part(const Law& law, const LawGains& gains);

// μ = μ̇ = 0 is asymptotically stable: every eigenvalue of A has a negative real part.
bool reference_form_stable(const Law& law, const LawGains& gains);

// Quaternion gains p, q (scalar first), any law: (1.3) and (1.4) have the same eigenvalues. With
// w(s) = s² + s p + q (a quaternion, complex for complex s): s²E + s m(p) + m(q) = m(w(s)) and
// s²E + s n(p) + n(q) = n(w(s)), and det m(w) = det n(w) = (Σ w_i²)² (m(w)ᵀm(w) = n(w)ᵀn(w) = |w|²E
// for real w, a polynomial identity), so both 8×8 forms have the characteristic polynomial
// [s⁴ + k3 s³ + k2 s² + k1 s + k0]², k3 = 2p0, k2 = 2q0 + |p|², k1 = 2 p·q, k0 = |q|² (sec. 3.2).
// Stable iff the quartic is Hurwitz: k3 > 0, D2 = k3 k2 − k1 > 0, D3 = k1 D2 − k3² k0 > 0, k0 > 0,
// each decided on the gains scaled to unit size (p/σ, q/σ², σ = max(max|p_i|, √max|q_i|): the
// eigenvalues scale by 1/σ) with D2, D3 required to exceed quaternion_gains_margin times the sum of
// their terms' magnitudes: a marginal pair (an eigenvalue on the imaginary axis, D3 = 0) is
// refused, also when rounding gives it either sign.
constexpr double quaternion_gains_margin = 1e-12;

// The eigenvalue of the (1.3) form's A (= the (1.4) form's) with the largest real part: the root of
// the quartic with the largest real part, from the scaled gains. p, q finite with p0 > 0 (else std::invalid_argument naming them).
std::complex<double> quaternion_gains_rightmost_eigenvalue(const Eigen::Vector4d& p,
                                                           const Eigen::Vector4d& q);
// The Hurwitz test above (false for p0 <= 0 or q = 0).
bool quaternion_gains_stable(const Eigen::Vector4d& p, const Eigen::Vector4d& q);
// std::invalid_argument naming p, q and the rightmost eigenvalue unless quaternion_gains_stable.
// LawGains::quaternion calls it, so every quaternion LawGains is stable for either law.
void require_stable_quaternion_gains(const Eigen::Vector4d& p, const Eigen::Vector4d& q);

// std::invalid_argument naming the law, the gains and the largest real part unless they make the
// law's reference form asymptotically stable: matrix gains by reference_form_stable (the sign of
// K depends on the law's form), quaternion gains by require_stable_quaternion_gains (law-free);
// nothing for scalar gains (p0, q0 > 0 is stable). Called once where a controller or a closed loop
// is built (OnboardController, simulate_closed_loop, simulate_onboard, the Simbody loop), never
// per step.
void require_stable_gains(const Law& law, const LawGains& gains);

}  // namespace etalon
