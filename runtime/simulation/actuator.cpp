#include "etalon/runtime/simulation/actuator.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace etalon {

Eigen::Vector3d ActuatorLimits::limit(const Eigen::Vector3d& command, bool& saturated) const {
  saturated = false;
  switch (kind) {
    case Kind::none:
      return command;
    case Kind::box: {
      Eigen::Vector3d u = command;
      for (int i = 0; i < 3; ++i) u[i] = std::clamp(u[i], -max_torque, max_torque);
      saturated = u != command;
      return u;
    }
    case Kind::norm: {
      const double n = command.norm();
      if (n <= max_torque) return command;
      saturated = true;
      return command * (max_torque / n);  // the direction kept
    }
  }
  return command;
}

ActuatorBranch ActuatorLimits::branch_of(const Eigen::Vector3d& command) const {
  ActuatorBranch b;
  if (kind == Kind::box) {
    for (int i = 0; i < 3; ++i)
      b.clip[static_cast<std::size_t>(i)] = command[i] > max_torque ? 1 : command[i] < -max_torque ? -1 : 0;
  } else if (kind == Kind::norm) {
    b.scaled = command.norm() > max_torque;
  }
  return b;
}

Eigen::Vector3d ActuatorLimits::on_branch(const Eigen::Vector3d& command, const ActuatorBranch& b) const {
  Eigen::Vector3d u = command;
  if (kind == Kind::box) {
    for (int i = 0; i < 3; ++i)
      if (const int c = b.clip[static_cast<std::size_t>(i)]; c != 0) u[i] = c * max_torque;
  } else if (kind == Kind::norm && b.scaled) {
    const double n = command.norm();
    u = n > 0 ? Eigen::Vector3d(command * (max_torque / n)) : Eigen::Vector3d::Zero();
  }
  return u;
}

double ActuatorLimits::switching(const Eigen::Vector3d& command, int surface) const {
  return (kind == Kind::box ? std::abs(command[surface]) : command.norm()) - max_torque;
}

double ActuatorLimits::margin(const Eigen::Vector3d& command, const ActuatorBranch& b, int surface) const {
  const bool on = kind == Kind::box ? b.clip[static_cast<std::size_t>(surface)] != 0 : b.scaled;
  const double g = switching(command, surface);
  return on ? g : -g;
}

void ActuatorLimits::cross(ActuatorBranch& b, const Eigen::Vector3d& command, int surface) const {
  if (kind == Kind::box) {
    int& c = b.clip[static_cast<std::size_t>(surface)];
    c = c != 0 ? 0 : (command[surface] > 0 ? 1 : -1);
  } else if (kind == Kind::norm) {
    b.scaled = !b.scaled;
  }
}

Eigen::Vector3d ActuatorLimits::limit(const Eigen::Vector3d& command, const Eigen::Vector3d& previous,
                                      double dt, bool& saturated) const {
  Eigen::Vector3d u = limit(command, saturated);
  if (!limits_rate()) return u;
  const double step = max_rate * dt;
  for (int i = 0; i < 3; ++i) {
    const double v = std::clamp(u[i], previous[i] - step, previous[i] + step);
    saturated = saturated || v != u[i];
    u[i] = v;
  }
  return u;
}

void require_valid(const ActuatorLimits& a) {
  if (a.kind != ActuatorLimits::Kind::none && !(a.max_torque > 0 && std::isfinite(a.max_torque)))
    throw std::invalid_argument("actuator max_torque must be finite and > 0 N m, got " + format_number(a.max_torque));
  if (!(a.max_rate > 0))
    throw std::invalid_argument("actuator max_rate must be > 0 N m/s, got " + format_number(a.max_rate));
}

}  // namespace etalon
