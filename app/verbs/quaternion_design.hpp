#pragma once
// `etalon design --z1 Z10,Z11,Z12,Z13 --z2 Z20,Z21,Z22,Z23 [--json FILE]`: quaternion gains p, q of
// (1.3)/(1.4) for the laws with quaternion gains ((2.17), (2.22)+(2.23)) from two chosen roots of
// (3.9) z² + p∘z + q = 0 (modal design, sec. 3.2: gains_from_roots), checked by recomputing the
// roots by (3.10)-(3.13), by the stability tests of sec. 3.2 and by the eigenvalues of the 8×8 form
// of (1.11). For (1.4) the same p, q: μ̈* + μ̇*∘p + μ*∘q = 0 has the conjugate characteristic
// equation, with the same eigenvalues. --json FILE writes
//   {"mode": "quaternion_roots", "p": [4], "q": [4], "roots": [[4], [4]], "stable": bool,
//    "tests": {"roots", "routh_hurwitz", "sufficient_3_15"}, "max_real_eigenvalue": x,
//    "roots_residual": x}
// Exit status 0 stable gains, 2 bad input (names the option and value, e.g. similar roots),
// 3 the roots give an unstable or marginal loop (z_i0 ≥ 0; the gains are still printed).
#include <Eigen/Core>

#include <string>

namespace etalon::app {

int run_quaternion_design(const Eigen::Vector4d& z1, const Eigen::Vector4d& z2, const std::string& json_path);

}  // namespace etalon::app
