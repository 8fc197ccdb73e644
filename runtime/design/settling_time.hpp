#pragma once
// The settling time of a predicted error angle φ(t): the last time φ is above a threshold, found on
// a grid and refined by bisection. Used to set a law's predicted settling beside the one it flew:
// for the paper's laws φ(t) of their exact transient (exact_transient.hpp; exact), for a classical
// baseline that of its small-angle linearization (small_angle_prediction.hpp; approximate).
#include "etalon/generated/law_interface.hpp"

#include <Eigen/Core>

#include <functional>

namespace etalon {

using generated::ErrorVariable;

// The error angle φ (degrees, in [0, 180]) that a value μ of the law's reference-form variable
// means: ν_v, ν*_v: φ = 2 asin|ν_v|; Θ_ξ, Θ_X: φ = 2 atan|Θ|; N, N* (μ = N − 1): the angle of the
// non-normalized N = 1 + μ, 2 atan2(|N_v|, |N0|). Vector variables are μ's first three components.
double error_angle_deg(ErrorVariable variable, const Eigen::Vector4d& mu);

// The last t in [0, horizon] with phi_deg(t) > threshold, to within 1e-9 s (0 if none; the horizon
// if φ is still above at the horizon). `step` is the grid: a crossing between grid points that
// comes back under the threshold within one step is not seen, so it should be well under the
// fastest period of φ. std::invalid_argument for non-positive horizon or step.
double settling_time(const std::function<double(double)>& phi_deg, double threshold, double horizon, double step);

}  // namespace etalon
