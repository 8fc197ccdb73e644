#pragma once
// A law's reference form (1.1)-(1.4) as the first-order linear system x' = A x, x = (μ, μ̇) — the
// homogeneous variable of the form and its rate — for its gains, and the asymptotic stability of
// μ = μ̇ = 0 from A's eigenvalues (Eigen only, so flight code can refuse unstable gains):
//   (1.1) y = ν_v, Θ_ξ:   ÿ = −(P0 + K(p_v)) ẏ − (Q0 + K(q_v)) y      (matrix gains)
//   (1.2) z = ν*_v, Θ_X:  z̈ = −(P0 − K(p_v)) ż − (Q0 − K(q_v)) z      (matrix gains)
//   (1.3) μ = N − 1:      μ̈ = −m(p) μ̇ − m(q) μ    (p∘μ̇, q∘μ)           (quaternion gains)
//   (1.4) μ = N* − 1:     μ̈ = −n(p) μ̇ − n(q) μ    (μ̇∘p, μ∘q)
// with P0 = diag(p0), K(v) y = v × y; scalar gains are P = p0 E, Q = q0 E in any form.
#include "runtime/flight/law.hpp"
#include "runtime/flight/law_gains.hpp"

#include <Eigen/Core>

namespace etalon {

// A (2d × 2d, d = law.error_dimension()): [[0, E], [−Q, −P]]. std::invalid_argument naming the law
// for gains of another structure than the law's; std::logic_error for a catalogue entry whose form
// does not fit its gain structure (matrix gains on a four-dimensional form).
Eigen::MatrixXd reference_form_system(const Law& law, const LawGains& gains);

// The largest real part of the eigenvalues of reference_form_system(law, gains).
double reference_form_max_real_part(const Law& law, const LawGains& gains);

// μ = μ̇ = 0 is asymptotically stable: every eigenvalue of A has a negative real part.
bool reference_form_stable(const Law& law, const LawGains& gains);

// For matrix gains, std::invalid_argument naming the law, the gains and the largest real part
// unless reference_form_stable(law, gains); nothing for scalar gains (p0, q0 > 0 is stable) or
// quaternion gains (see runtime/design/stability.hpp). Called where a controller or a closed loop
// is built: OnboardController, simulate_closed_loop, simulate_onboard, the Simbody loop.
void require_stable_matrix_gains(const Law& law, const LawGains& gains);

}  // namespace etalon
