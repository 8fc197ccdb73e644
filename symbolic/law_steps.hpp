#pragma once
// Steps every law shares, written once: the control torque (2.9) that turns a required absolute
// acceleration ε_X into U_X = J ε_X + ω_X × J ω_X − M_X.
#include "symbolic/straight_line_program.hpp"

#include <string>

namespace etalon::symbolic {

// Defines steps "J_omega" and "torque" of `prog`; `equation` is the law's own number for (2.9),
// e.g. "(5.12)".
Vec3 define_control_torque(Program& prog, const ControlledBody& b, const Vec3& eps_x,
                           const std::string& equation);

}  // namespace etalon::symbolic
