#pragma once
// What the actuators deliver of the torque a law commands: a limit on each body axis (box) or on
// |U_X| (norm, by the direction-preserving scaling U·min(1, U_max/|U|)), and optionally a limit on
// its rate of change per axis (the sampled loop: the held torque moves by at most max_rate·dt from
// one control step to the next). The plant gets the delivered torque; the law is not told.
#include <Eigen/Core>

#include <cmath>

namespace etalon {

struct ActuatorLimits {
  enum class Kind { none, box, norm };
  Kind kind = Kind::none;
  double max_torque = INFINITY;  // N m: each |U_i| (box) or |U_X| (norm)
  double max_rate = INFINITY;    // N m/s per axis; INFINITY: none

  bool limits_torque() const noexcept { return kind != Kind::none; }
  bool limits_rate() const noexcept { return std::isfinite(max_rate); }
  // The delivered torque for `command` (finite); `saturated` is set when it differs from it.
  Eigen::Vector3d limit(const Eigen::Vector3d& command, bool& saturated) const;
  // The same after the rate limit from `previous` (the torque held over the last dt).
  Eigen::Vector3d limit(const Eigen::Vector3d& command, const Eigen::Vector3d& previous, double dt,
                        bool& saturated) const;
};

// std::invalid_argument naming the value unless max_torque > 0 (finite for box and norm) and
// max_rate > 0.
void require_valid(const ActuatorLimits& limits);

}  // namespace etalon
