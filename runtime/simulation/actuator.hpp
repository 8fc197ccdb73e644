#pragma once
// What the actuators deliver of the torque a law commands: a limit on each body axis (box) or on
// |U_X| (norm, by the direction-preserving scaling U·min(1, U_max/|U|)), and optionally a limit on
// its rate of change per axis (the sampled loop: the held torque moves by at most max_rate·dt from
// one control step to the next). The plant gets the delivered torque; the law is not told.
#include <Eigen/Core>

#include <array>
#include <cmath>

namespace etalon {

// Which part of a limit is active: the branch of the hybrid loop. On a fixed branch the delivered
// torque is a smooth function of the command (ActuatorLimits::on_branch); the continuous loop
// integrates one branch at a time and changes it at the located root of a switching function.
struct ActuatorBranch {
  std::array<int, 3> clip{0, 0, 0};  // box: +1 / -1 where U_i is held at ±max_torque, 0 where free
  bool scaled = false;               // norm: U scaled to |U| = max_torque
  bool saturated() const noexcept { return scaled || clip[0] != 0 || clip[1] != 0 || clip[2] != 0; }
  bool operator==(const ActuatorBranch& o) const noexcept { return clip == o.clip && scaled == o.scaled; }
  bool operator!=(const ActuatorBranch& o) const noexcept { return !(*this == o); }
};

struct ActuatorLimits {
  enum class Kind { none, box, norm };
  Kind kind = Kind::none;
  double max_torque = INFINITY;  // N m: each |U_i| (box) or |U_X| (norm)
  double max_rate = INFINITY;    // N m/s per axis; INFINITY: none

  bool limits_torque() const noexcept { return kind != Kind::none; }
  bool limits_rate() const noexcept { return std::isfinite(max_rate); }
  // The delivered torque for `command` (finite); `saturated` is set when it differs from it.
  Eigen::Vector3d limit(const Eigen::Vector3d& command, bool& saturated) const;
  // The branch `command` lies on: limit(command) == on_branch(command, branch_of(command)).
  ActuatorBranch branch_of(const Eigen::Vector3d& command) const;
  // The delivered torque on `branch`, continued smoothly beyond its switching surfaces (the
  // integrator's trial stages may cross them before the switch is located).
  Eigen::Vector3d on_branch(const Eigen::Vector3d& command, const ActuatorBranch& branch) const;
  // The switching functions: surface j (box: j = 0, 1, 2, |U_j| − max_torque; norm: j = 0,
  // |U| − max_torque) is crossed where its value changes sign; `surfaces()` of them (0: none).
  int surfaces() const noexcept { return kind == Kind::box ? 3 : kind == Kind::norm ? 1 : 0; }
  double switching(const Eigen::Vector3d& command, int surface) const;
  // The switching function signed to be ≥ 0 while `branch` holds on `surface` (hybrid_integration.hpp).
  double margin(const Eigen::Vector3d& command, const ActuatorBranch& branch, int surface) const;
  // `branch` beyond `surface`, crossed at `command`.
  void cross(ActuatorBranch& branch, const Eigen::Vector3d& command, int surface) const;
  // The same after the rate limit from `previous` (the torque held over the last dt).
  Eigen::Vector3d limit(const Eigen::Vector3d& command, const Eigen::Vector3d& previous, double dt,
                        bool& saturated) const;
};

// std::invalid_argument naming the value unless max_torque > 0 (finite for box and norm) and
// max_rate > 0.
void require_valid(const ActuatorLimits& limits);

}  // namespace etalon
