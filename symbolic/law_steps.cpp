#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {

Vec3 define_control_torque(Program& prog, const ControlledBody& b, const Vec3& eps_x,
                           const std::string& equation) {
  const Vec3 J_omega = prog.define("J_omega", equation, symmetric_times(b.J, b.omega_x));
  return prog.define("torque", equation,
                     symmetric_times(b.J, eps_x) + cross(b.omega_x, J_omega) - b.M);
}

}  // namespace etalon::symbolic
