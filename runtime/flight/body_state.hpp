#pragma once
// The state of the body: attitude λ and body rate ω_X. Where a loop starts, what a design scenario
// starts from.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

struct BodyState {
  Eigen::Quaterniond lambda;  // unit
  Eigen::Vector3d omega_x;
};

}  // namespace etalon
