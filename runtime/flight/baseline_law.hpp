#pragma once
// A registered classical baseline (baseline.hpp; one file each in runtime/flight/baselines/, its
// equations and citation there) with its specification and its state: the hysteretic memory h and
// the sign the last torque used. What the baseline loops (runtime/simulation/baseline_loop.hpp) fly.
#include "etalon/runtime/flight/baseline.hpp"
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/program_motion.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

namespace etalon {

// A baseline and its specification: the baseline's id (baselines(), the name after "baseline:"), ζ
// and ω_n of its small-angle linearization, and the hysteresis width δ (a baseline with
// has_hysteresis() only).
struct BaselineSpec {
  std::string id = "quaternion_pd";
  double zeta = 1;
  double omega_n = 0.5;
  double hysteresis = 0.2;
  // "baseline:quaternion_pd", …: how every output names it.
  std::string name() const { return "baseline:" + id; }
  // The registered baseline; std::invalid_argument naming an unknown id.
  const Baseline& baseline() const { return etalon::baseline(id); }
};

class BaselineLaw {
 public:
  // zeta, omega_n finite and > 0; hysteresis in [0, 1) (used by a baseline with has_hysteresis());
  // std::invalid_argument naming the value (or the unknown id). The gains follow from ζ, ω_n as the
  // baseline's file says (Baseline::gains).
  BaselineLaw(const Baseline& baseline, double zeta, double omega_n, const InertiaTensor& inertia,
              double hysteresis = 0.2);
  BaselineLaw(const std::string& id, double zeta, double omega_n, const InertiaTensor& inertia,
              double hysteresis = 0.2)
      : BaselineLaw(etalon::baseline(id), zeta, omega_n, inertia, hysteresis) {}
  BaselineLaw(const BaselineSpec& spec, const InertiaTensor& inertia)
      : BaselineLaw(spec.baseline(), spec.zeta, spec.omega_n, inertia, spec.hysteresis) {}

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

  // The sign as a hybrid loop's branch (hybrid_integration.hpp). Every baseline switches where the
  // error quaternion's scalar part ν0 of ν* = λ̄°∘λ (on the body's integrated sign) crosses a level:
  // the memoryless laws at ν0 = 0 (quaternion_pd's s = sign(ν0), the MRP laws' shadow set |σ| > 1 ⇔
  // ν0 < 0), the hysteretic one at h ν0 = −δ (Baseline::sign_margin): ≥ 0 while the branch s holds.
  double sign_margin(const Eigen::Quaterniond& lambda, const ProgramSample& program, int sign) const;
  // The torque with the sign fixed to `sign` (±1): s of the quaternion laws, +1/−1 for σ / its shadow
  // set. Smooth in the state on the branch, continued beyond its surface.
  Eigen::Vector3d torque_on_branch(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                                   const ProgramSample& program, const Eigen::Vector3d& M, int sign) const;
  // The branch a hybrid loop crossed to: h (hysteretic law) and the recorded sign set to `sign`.
  void set_sign(int sign) noexcept { h_ = sign, last_sign_ = sign; }

  const Baseline& baseline() const noexcept { return *baseline_; }
  // The sign the last torque used: s (quaternion laws) or +1/−1 for σ / its shadow set (MRP laws).
  int last_sign() const noexcept { return last_sign_; }
  // The hysteretic law's state h (+1 at construction and after reset()).
  int hysteresis_state() const noexcept { return h_; }
  void reset() noexcept { h_ = 1, last_sign_ = 1; }
  // k, c (quaternion laws), K, P (mrp_pd_j_scaled, per unit J) or K (N m), P (N m s) (basilisk_mrp_pd).
  double position_gain() const noexcept { return gains_.position; }
  double rate_gain() const noexcept { return gains_.rate; }

 private:
  const Baseline* baseline_;
  InertiaTensor inertia_;
  BaselineGains gains_;
  double hysteresis_;
  int h_ = 1;
  int last_sign_ = 1;

  // The torque at the state with the hysteretic state h (switched first when `switch_h`); the sign
  // used and the new h come back through `sign` and `h`.
  Eigen::Vector3d evaluate(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                           const ProgramSample& program, const Eigen::Vector3d& M, bool switch_h, int& h,
                           int& sign, int forced = 0) const;
};

}  // namespace etalon
