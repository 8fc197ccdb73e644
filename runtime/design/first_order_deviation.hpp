#pragma once
// The first-order deviation of an imperfect closed loop from its law's reference form, from the
// theory alone (no loop is flown): the tangent-linear of the reference form along the exact
// transient, for a regular law (error variable N or N*; ExactTrajectory reconstructs its state).
//
// Theory. Along any trajectory of body and controller, the law's variable μ (Law::error: μ and μ̇
// as functions of λ, ω_X, the program and s, ω0) has μ̈ = (what the law's ε_X gives) + G (ω̇_X − ε_X)
// with G = ∂μ̇/∂ω_X: ω̇_X enters μ̈ only through μ̇'s dependence on ω_X (ṡ, ω̇0 are functions of the
// state). The law makes the first part the reference form (reference_form.hpp, x' = A x), so
//   μ̈ = −P μ̇ − Q μ + G (ω̇_X − ε_X)
// exactly, on any trajectory. A perturbation of size ε that makes ω̇_X − ε_X = ε a(t) + O(ε²) on the
// exact transient x(t) therefore leaves μ − μ_exact = ε e(t) + O(ε²) with
//   ë = −P ė − Q e + G(x(t)) a(t),   e(0), ė(0) from the perturbed start,
// integrated here by Boost.Odeint (controlled Dormand–Prince 5(4) with dense output) and sampled on
// a grid. The factors, per unit of their small parameter ε (J the law's inertia, U_X, ε_X the law's
// on the exact transient, M the external torque it compensates):
//  - held_torque, ε = dt: the sampled controller's torque formed at t_k and held over
//    [t_k, t_k + dt) (OnboardController::update) differs from the continuous U(τ) by
//    −(τ − t_k) U̇ + O(dt²); its mean over the interval, −(dt/2) U̇, is the first order (the
//    zero-mean sawtooth left is O(dt²) in μ, and λ, s, ω0 are propagated to second order):
//    a = −½ J⁻¹ U̇ (U̇ by a central difference in t of the law on the exact transient).
//  - inertia_error(ΔJ), ε: the plant's inertia J + ε ΔJ, the law keeping J:
//    (J + εΔJ) ω̇ = J ε_X − ε ω × ΔJ ω  ⇒  a = −J⁻¹ (ΔJ ε_X + ω × ΔJ ω)  (ΔJ = J: a = −J⁻¹(U + M)).
//  - gyro_bias(b), ε = |b| scale: the controller reads ω_m = ω + ε b (constant). In the controller's
//    picture (its λ_c propagated with ω_m, its torque and states formed from λ_c, ω_m) the law's
//    variable μ_c = μ(λ_c, ω_m, s, ω0) obeys the reference form forced by the gyroscopic term it got
//    wrong, a = J⁻¹ (b × J ω + ω × J b), from e(0) = ∂μ/∂ω b, ė(0) = ∂μ̇/∂ω b (the first reading).
//    The loop's μ is at the body's λ and ω: μ − μ_c = −∂μ/∂λ[θ] − ∂μ/∂ω b to first order, θ the
//    controller's attitude error in body axes, λ_c = λ∘exp(θ/2), θ̇ = b − ω × θ, θ(0) = 0 (the
//    drift that makes a bias walk the body off its program).
//  - torque_discrepancy(f), ε = 1: the plant gets U + f(U) for the law's U (an actuator limit:
//    f(U) = limit(U) − U), a = J⁻¹ f(U): first order in the torque removed, not in a parameter —
//    exact zero while f vanishes on the transient (a limit above its peak |U_X|), valid for a
//    small removal (a limit just below the peak), not for a long saturation.
// Not covered: a per-sample gyro noise (a discrete forcing of the sampled loop; its response is
// linear in σ, but the continuous forcing above does not describe it), scale factors, random walks.
#include "etalon/runtime/design/transient_peaks.hpp"
#include "etalon/runtime/flight/law_gains.hpp"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace etalon {

struct FirstOrderFactor {
  enum class Kind { held_torque, inertia_error, gyro_bias, torque_discrepancy };
  Kind kind = Kind::held_torque;
  Eigen::Matrix3d inertia_error = Eigen::Matrix3d::Zero();  // ΔJ per unit ε
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();           // b per unit ε
  std::function<Eigen::Vector3d(const Eigen::Vector3d&)> torque_discrepancy;  // f(U), N m

  static FirstOrderFactor held_torque() { return {}; }
  static FirstOrderFactor inertia(const Eigen::Matrix3d& dJ) { return {Kind::inertia_error, dJ, {}, {}}; }
  static FirstOrderFactor gyro_bias(const Eigen::Vector3d& b) {
    return {Kind::gyro_bias, Eigen::Matrix3d::Zero(), b, {}};
  }
  static FirstOrderFactor torque(std::function<Eigen::Vector3d(const Eigen::Vector3d&)> f) {
    return {Kind::torque_discrepancy, Eigen::Matrix3d::Zero(), Eigen::Vector3d::Zero(), std::move(f)};
  }
};

// e(t) on the grid t_k = k·step, k = 0 … ⌊t_end/step⌋ (relative 1e-9 slack, the sampled loop's
// control steps when step = dt), per unit ε. std::invalid_argument for a law that is not regular,
// gains not of its structure, t_end or step not positive, a tolerance not positive, a
// torque_discrepancy factor without its function, or more than 1e7 grid points.
class FirstOrderDeviation {
 public:
  FirstOrderDeviation(const DesignScenario& scenario, const LawGains& gains, const FirstOrderFactor& factor,
                      double t_end, double step, double tolerance = 1e-10);

  const std::vector<double>& times() const noexcept { return t_; }
  const std::vector<Eigen::Vector4d>& deviation() const noexcept { return e_; }
  // D = max_k |e(t_k)| and its t_k: ε D is the first-order max |μ − μ_exact| of this factor alone.
  double sensitivity() const noexcept { return max_; }
  double sensitivity_time() const noexcept { return max_t_; }
  // Right-hand-side evaluations of the integration (its cost).
  std::size_t evaluations() const noexcept { return evaluations_; }

 private:
  std::vector<double> t_;
  std::vector<Eigen::Vector4d> e_;
  double max_ = 0, max_t_ = 0;
  std::size_t evaluations_ = 0;
};

// max_k |a_k e_a(t_k) + b_k …|: the first-order max |μ − μ_exact| of several factors at once
// (their deviations add to first order), each term a coefficient and a deviation on one grid.
// std::invalid_argument for grids of different lengths or no term.
struct DeviationTerm {
  double coefficient;
  const std::vector<Eigen::Vector4d>* deviation;
};
double first_order_max(const std::vector<DeviationTerm>& terms);

}  // namespace etalon
