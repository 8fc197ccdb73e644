#pragma once
// Reference program motions (sec. 4): the program obeys a linear reference equation with a new
// control, found from a two-point boundary-value problem so that any initial attitude and rate
// reach any final attitude and rate at t0 + T.
//   (4.4)  Θ̈ + p° Θ̇ + q° Θ = u°,  Θ = Θ_Z° = λ°_v/λ°_0 the Gibbs vector of Z in ξ (Z axes);
//          ε_Z° = −2q°(1 + Θ²)⁻¹Θ − (p° + Θ·ω_Z°)ω_Z° + 2(1 + Θ²)⁻¹(u° − Θ × u°);
//   (4.5)  N̈ + Ṅ∘p° + (N − 1)∘q° = U°,  2Ṅ = N∘Ω_Z°, Ω_Z° = ω0° + ω_Z°, λ° = N/|N|;
//          E_Z° = ε0° + ε_Z° = −2(1 − N⁻¹)∘q° − Ω_Z°∘p° − ½Ω_Z°∘Ω_Z° + 2N⁻¹∘U°.
// (Formal check: symbolic/program_equations.hpp.)
//
// The boundary-value problem, in closed form. Its unknown is the trajectory x(t) = Θ(t) or N(t)
// with x, ẋ, ẍ given at both ends: x, ẋ from λ°, ω_Z° there (ω0° = 0), ẍ that of the boundary rate
// held constant (ε_Z° = 0 at both ends). Writing the reference equation as ẍ = v with
// v = u° − p°ẋ − q°x (resp. v = U° − ẋ∘p° − (x − 1)∘q°), the trajectory is the quintic Hermite
// curve (hermite_interpolation.hpp), the one of least ∫|v̇|² dt (minimum jerk); u° (U°) is then
// formed from it by the reference equation itself, for the given p°, q°. It is a minimum-energy
// control of (4.4)/(4.5) in the variable v̇, not of ∫|u°|² (that one needs the Gramian of the
// damped form; not done). The accelerations ε_Z° are the printed ones above, evaluated on that
// trajectory.
//
// Outside [t0, t0 + T] the program turns at its boundary rate: λ°(t) = λ°_b∘exp(ω_b (t − t_b)/2)
// (plane Euler rotation, ε_Z° = 0; rest when ω_b = 0). ε_Z° is continuous at t0 and t0 + T.
#include "etalon/runtime/flight/hermite_interpolation.hpp"
#include "etalon/runtime/flight/program_motion.hpp"

namespace etalon {

// An attitude and a rate of the program frame: λ° unit, ω_Z° in Z axes.
struct ProgramState {
  Eigen::Quaterniond lambda;
  Eigen::Vector3d omega_z;
};

// (4.4): the Gibbs vector is finite only away from φ = 180° of Z from ξ, so both boundary
// attitudes need |λ°_0| ≥ min_scalar_part (λ° and −λ° are one attitude; the sign with λ°_0 > 0 is
// taken); std::invalid_argument naming the end otherwise. p°, q° finite (any sign: the
// boundary-value problem does not need the form to be stable), T > 0, states unit and finite.
class GibbsReferenceProgram final : public ProgramMotion {
 public:
  static constexpr double min_scalar_part = 1e-3;
  GibbsReferenceProgram(const ProgramState& from, const ProgramState& to, double duration,
                        double p, double q, double t0 = 0.0);
  ProgramSample at(double t) const override;
  // u°(t) of (4.4) on [t0, t0 + T] (zero outside).
  Eigen::Vector3d control(double t) const;
  double start_time() const noexcept { return t0_; }
  double end_time() const noexcept { return t0_ + T_; }

 private:
  ProgramState from_, to_;
  double T_, p_, q_, t0_;
  HermiteValue<Eigen::Vector3d> path(double t) const;
  Eigen::Vector3d theta_a_, theta_dot_a_, theta_ddot_a_, theta_b_, theta_dot_b_, theta_ddot_b_;
};

// (4.5): the path N(t) must keep away from N = 0 (λ° = N/|N| and N⁻¹ need |N| > 0): the
// constructor refuses a path with min |N| < min_tensor on a 1000-point grid of [t0, t0 + T]
// (std::invalid_argument naming the minimum and where; choose a longer T). The final attitude is
// taken in the hemisphere of the initial one (the shorter way). p°, q° finite quaternions
// (scalar first), T > 0, states unit and finite.
class QuaternionReferenceProgram final : public ProgramMotion {
 public:
  static constexpr double min_tensor = 0.1;
  QuaternionReferenceProgram(const ProgramState& from, const ProgramState& to, double duration,
                             const Eigen::Vector4d& p, const Eigen::Vector4d& q, double t0 = 0.0);
  ProgramSample at(double t) const override;
  // U°(t) of (4.5) on [t0, t0 + T] (zero outside), scalar first.
  Eigen::Vector4d control(double t) const;
  double start_time() const noexcept { return t0_; }
  double end_time() const noexcept { return t0_ + T_; }

 private:
  ProgramState from_, to_;
  double T_;
  Eigen::Vector4d p_, q_;
  double t0_;
  HermiteValue<Eigen::Vector4d> path(double t) const;
  Eigen::Vector4d n_a_, n_dot_a_, n_ddot_a_, n_b_, n_dot_b_, n_ddot_b_;
};

}  // namespace etalon
