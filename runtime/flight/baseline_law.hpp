#pragma once
// Classical attitude laws, outside the paper's catalogue, as baselines to compare its laws with
// (never proved, never in `etalon verify`). Each tracks the program λ°(t) with the body-frame error
// quaternion ν* = λ̄°∘λ and rate error Δω_X = ω_X − ω_r, ω_r = ν̄*∘ω_Z°∘ν* the program's rate in body
// axes (the Δ variables of (5.7)–(5.12)); ε_r = ν̄*∘ε_Z°∘ν* is the program's acceleration in body
// axes and ω̇_r = ε_r − ω_X × ω_r = ε_r − Δω_X × ω_r the body-frame derivative of ω_r.
//
// Three of them make the small-angle error dynamics Δω̇_X = −u exactly, whatever J and the program:
//   U_X = J (ω̇_r − u) + ω_X × J ω_X − M_X,
// with the feedback u:
//   quaternion_pd (Wie, Weiss, Arapostathis 1989): u = k s q_v + c Δω_X, s = sign(q0), memoryless
//     (q0 ≥ 0 takes +1), so from q0 slightly below 0 it turns the short way and jumps at q0 = 0;
//   hysteretic_quaternion_pd (Mayhew, Sanfelice, Teel 2011): the same with s a state h ∈ {−1, +1},
//     switched to sign(q0) only when h q0 < −δ, δ the hysteresis width (noise near q0 = 0 does not
//     chatter it);
//   mrp_pd_j_scaled: u = K σ + P Δω_X, an MRP PD with its gains scaled by J, the MRP twin of
//     quaternion_pd (not Basilisk's mrpPD, which is basilisk_mrp_pd below), σ the modified Rodrigues
//     parameters q_v/(1 + q0) = e tan(φ/4), switched to the shadow set −σ/|σ|² when |σ| > 1.
// Gains from ζ, ω_n of the small-angle linearization (q_v ≈ θ/2, σ ≈ θ/4: θ̈ + 2ζω_n θ̇ + ω_n² θ = 0):
// k = 2ω_n², c = 2ζω_n; K = 4ω_n², P = 2ζω_n.
//
// The fourth is Basilisk's mrpPD (AVSLab/basilisk, src/fswAlgorithms/attControl/mrpPD/mrpPD.c; Schaub
// and Junkins, Analytical Mechanics of Space Systems, sec. 8.4.1), in its own form: scalar K and P
// (torque per unit σ and per rad/s, not scaled by J), the gyroscopic term ω_r × J ω_X (not
// ω_X × J ω_X), the feed-forward J (ε_r − ω_X × ω_r) and its sign (the module forms
// L_r = K σ + P Δω_X − ω_r × J ω_X − J (ε_r − ω_X × ω_r) + M_X and commands −L_r):
//   basilisk_mrp_pd: U_X = −K σ − P Δω_X + ω_r × J ω_X + J (ε_r − ω_X × ω_r) − M_X,
// σ = σ_BR on its inner set |σ| ≤ 1 (Basilisk's attTrackingError forms σ_BR by subMRP, which maps
// |σ|² > 1 to −σ/|σ|²), Δω_X = ω_BR in body axes, ω_r = ω_RN, ε_r = dω_RN/dt (inertial derivative),
// both in body axes, M_X its known torque (B frame: the body X, R: the program Z, N: inertial ξ).
// Its closed loop is J Δω̇_X = −K σ − P Δω_X − Δω_X × J ω_X, so the small-angle linearization is
// J θ̈ + P θ̇ + (K/4) θ + θ̇ × J ω_Z° = 0: per principal axis i at rest ω_n,i² = K/(4 I_i),
// 2ζ_i ω_n,i = P/I_i, and on a moving program the gyroscopic coupling θ̇ × J ω_Z°. Its gains come
// from ζ, ω_n on the largest principal moment I3: K = 4 I3 ω_n², P = 2 I3 ζω_n, so the axis of I3
// has ζ, ω_n and every other axis ζ_i = ζ √(I3/I_i) and ω_n,i = ω_n √(I3/I_i), at least as fast and
// as damped.
//
// The linearizations hold while the angle stays small; at large angles sin(φ/2) (tan(φ/4)) replaces
// φ/2 (φ/4) and the response slows (speeds up).
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/program_motion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>

namespace etalon {

// The baselines. A new one is added here, in baseline_kinds, to_string and BaselineLaw::evaluate.
enum class BaselineKind { quaternion_pd, hysteretic_quaternion_pd, mrp_pd_j_scaled, basilisk_mrp_pd };
// Every kind, in the order above: what loops over "every baseline" iterate.
inline constexpr BaselineKind baseline_kinds[] = {BaselineKind::quaternion_pd, BaselineKind::hysteretic_quaternion_pd,
                                                  BaselineKind::mrp_pd_j_scaled, BaselineKind::basilisk_mrp_pd};
const char* to_string(BaselineKind kind);  // "quaternion_pd", …: the name after "baseline:"
// The kind named `name` (to_string of one of baseline_kinds); empty otherwise.
std::optional<BaselineKind> baseline_kind(const std::string& name);
// The names of baseline_kinds, ", "-separated, for messages.
std::string baseline_names();

// A baseline and its specification: the kind, ζ and ω_n of the small-angle linearization, and the
// hysteresis width δ (hysteretic_quaternion_pd only).
struct BaselineSpec {
  BaselineKind kind = BaselineKind::quaternion_pd;
  double zeta = 1;
  double omega_n = 0.5;
  double hysteresis = 0.2;
  // "baseline:quaternion_pd", …: how every output names it.
  std::string name() const { return std::string("baseline:") + to_string(kind); }
};

class BaselineLaw {
 public:
  // zeta, omega_n finite and > 0; hysteresis in [0, 1) (used by hysteretic_quaternion_pd);
  // std::invalid_argument naming the value. The gains follow from ζ, ω_n as the header says
  // (basilisk_mrp_pd's with the largest principal moment of `inertia`).
  BaselineLaw(BaselineKind kind, double zeta, double omega_n, const InertiaTensor& inertia,
              double hysteresis = 0.2);
  BaselineLaw(const BaselineSpec& spec, const InertiaTensor& inertia)
      : BaselineLaw(spec.kind, spec.zeta, spec.omega_n, inertia, spec.hysteresis) {}

  // U_X at the body state and the program sample (unit quaternions within the library's
  // tolerance, finite rates, M): std::invalid_argument naming the input otherwise. The hysteretic
  // law updates its sign state h; a refused call changes nothing.
  Eigen::Vector3d torque(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                         const ProgramSample& program, const Eigen::Vector3d& M);
  // The same torque with the hysteretic state h held as it is (no switch, nothing changes): what an
  // integrator's right-hand side evaluates within a step, the switch being decided between steps
  // by commit(). The memoryless laws choose their sign from the state as torque() does.
  Eigen::Vector3d torque_held(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                              const ProgramSample& program, const Eigen::Vector3d& M) const;
  // Applies the hysteretic switch (and records the sign) at an accepted state; the checks of torque().
  void commit(const Eigen::Quaterniond& lambda, const ProgramSample& program);

  // The sign as a hybrid loop's branch (hybrid_integration.hpp). Every kind switches where the error
  // quaternion's scalar part ν0 of ν* = λ̄°∘λ (on the body's integrated sign) crosses a level: the
  // memoryless laws at ν0 = 0 (quaternion_pd's s = sign(ν0), the MRP laws' shadow set |σ| > 1 ⇔
  // ν0 < 0), the hysteretic one at h ν0 = −δ. sign_margin is s ν0 + width (width δ for the
  // hysteretic law, 0 otherwise): ≥ 0 while the branch s holds.
  double sign_margin(const Eigen::Quaterniond& lambda, const ProgramSample& program, int sign) const;
  // The torque with the sign fixed to `sign` (±1): s of the quaternion laws, +1/−1 for σ / its shadow
  // set. Smooth in the state on the branch, continued beyond its surface.
  Eigen::Vector3d torque_on_branch(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                                   const ProgramSample& program, const Eigen::Vector3d& M, int sign) const;
  // The branch a hybrid loop crossed to: h (hysteretic law) and the recorded sign set to `sign`.
  void set_sign(int sign) noexcept { h_ = sign, last_sign_ = sign; }

  BaselineKind kind() const noexcept { return kind_; }
  // The sign the last torque used: s (quaternion laws) or +1/−1 for σ / its shadow set (MRP laws).
  int last_sign() const noexcept { return last_sign_; }
  // The hysteretic law's state h (+1 at construction and after reset()).
  int hysteresis_state() const noexcept { return h_; }
  void reset() noexcept { h_ = 1, last_sign_ = 1; }
  // k, c (quaternion laws), K, P (mrp_pd_j_scaled, per unit J) or K (N m), P (N m s) (basilisk_mrp_pd).
  double position_gain() const noexcept { return position_gain_; }
  double rate_gain() const noexcept { return rate_gain_; }

 private:
  BaselineKind kind_;
  InertiaTensor inertia_;
  double position_gain_, rate_gain_, hysteresis_;
  int h_ = 1;
  int last_sign_ = 1;

  // The torque at the state with the hysteretic state h (switched first when `switch_h`); the sign
  // used and the new h come back through `sign` and `h`.
  Eigen::Vector3d evaluate(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                           const ProgramSample& program, const Eigen::Vector3d& M, bool switch_h, int& h,
                           int& sign, int forced = 0) const;
};

}  // namespace etalon
