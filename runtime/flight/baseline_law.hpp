#pragma once
// Classical attitude laws, outside the paper's catalogue, as baselines to compare its laws with
// (never proved, never in `etalon verify`). Each tracks the program λ°(t) with the body-frame error
// quaternion ν* = λ̄°∘λ and rate error Δω_X = ω_X − ν̄*∘ω_Z°∘ν* (the Δ variables of (5.7)–(5.12)),
// compensates the gyroscopic torque and M_X, and feeds the program's motion forward:
//   U_X = J (ω̇_r − u) + ω_X × J ω_X − M_X,   ω̇_r = ν̄*∘ε_Z°∘ν* − Δω_X × (ν̄*∘ω_Z°∘ν*),
// with the feedback u:
//   quaternion_pd (Wie, Weiss, Arapostathis 1989): u = k s q_v + c Δω_X, s = sign(q0), memoryless
//     (q0 ≥ 0 takes +1), so from q0 slightly below 0 it turns the short way and jumps at q0 = 0;
//   hysteretic_quaternion_pd (Mayhew, Sanfelice, Teel 2011): the same with s a state h ∈ {−1, +1},
//     switched to sign(q0) only when h q0 < −δ, δ the hysteresis width (noise near q0 = 0 does not
//     chatter it);
//   mrp_pd (Schaub, Junkins; Basilisk's mrpPD without its integral term): u = K σ + P Δω_X, σ the
//     modified Rodrigues parameters q_v/(1 + q0), switched to the shadow set −σ/|σ|² when |σ| > 1.
// Gains from ζ, ω_n of the small-angle linearization (q_v ≈ θ/2, σ ≈ θ/4: θ̈ + 2ζω_n θ̇ + ω_n² θ = 0):
// k = 2ω_n², c = 2ζω_n; K = 4ω_n², P = 2ζω_n. The prediction holds while the angle stays small;
// at large angles sin(φ/2) (tan(φ/4)) replaces φ/2 (φ/4) and the response slows.
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/program_motion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>

namespace etalon {

enum class BaselineKind { quaternion_pd, hysteretic_quaternion_pd, mrp_pd };
const char* to_string(BaselineKind kind);  // "quaternion_pd", …: the name after "baseline:"
// The kind named `name` ("quaternion_pd", "hysteretic_quaternion_pd", "mrp_pd"); empty otherwise.
std::optional<BaselineKind> baseline_kind(const std::string& name);
// The three names, for messages.
inline constexpr const char* baseline_names = "quaternion_pd, hysteretic_quaternion_pd, mrp_pd";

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
  // std::invalid_argument naming the value.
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

  BaselineKind kind() const noexcept { return kind_; }
  // The sign the last torque used: s (quaternion laws) or +1/−1 for σ / its shadow set (MRP).
  int last_sign() const noexcept { return last_sign_; }
  // The hysteretic law's state h (+1 at construction and after reset()).
  int hysteresis_state() const noexcept { return h_; }
  void reset() noexcept { h_ = 1, last_sign_ = 1; }
  // k, c (quaternion laws) or K, P (MRP).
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
                           int& sign) const;
};

}  // namespace etalon
