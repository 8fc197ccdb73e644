#include "symbolic/law_steps.hpp"

namespace etalon::symbolic {

Vec3 define_control_torque(Program& prog, const ControlledBody& b, const Vec3& eps_x,
                           const std::string& equation) {
  const Vec3 J_omega = prog.define("J_omega", equation, symmetric_times(b.J, b.omega_x));
  return prog.define("torque", equation,
                     symmetric_times(b.J, eps_x) + cross(b.omega_x, J_omega) - b.M);
}

Vec3 matrix_gain_times(const Vec3& d, const Vec3& v, int sign, const Vec3& x) {
  return Vec3{{d[0] * x[0], d[1] * x[1], d[2] * x[2]}} + ex(sign) * cross(v, x);
}

}  // namespace etalon::symbolic
