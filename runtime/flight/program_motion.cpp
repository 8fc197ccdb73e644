#include "etalon/runtime/flight/program_motion.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

namespace etalon {

RestProgram::RestProgram(const Eigen::Quaterniond& lambda)
    : lambda_(require_unit(lambda, "program attitude lambda")) {}

ProgramSample RestProgram::at(double t) const {
  require_finite(t, "t");
  return {lambda_, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
}

}  // namespace etalon
