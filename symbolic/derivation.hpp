#pragma once
// Derivation of a law from its reference form, starting from the rigid body:
//   ṡ    (regular laws) from the norm equation (2.21), d‖N‖/dt = ω0 ‖N‖, with N = ν/s;
//   the control — (ω̇0, ε_X) for the regular laws, ε_X alone otherwise: the torque (2.9)
//   U = J ε + ω × Jω − M with ε unknown goes into Euler's equations, the form's variable is
//   differentiated twice along that field, and the residual of the form — affine in the control —
//   is solved for it. Results are simplified on the unit spheres.
#include "symbolic/law.hpp"

#include <stdexcept>
#include <vector>

namespace etalon::symbolic {

struct DerivedControl {
  std::vector<ex> state_rates;   // ṡ, ω̇0 for the regular laws; empty otherwise
  Vec3 eps_x;                    // the total required acceleration ε_X
  double seconds = 0;
};

// A derivation that cannot go through: the residual is not affine in the control, or the control
// matrix is singular on the spheres. For a correct model this does not happen; a wrong shared
// helper (say, an inertia product) makes it happen, and that is a failed check, not a crash.
struct DerivationFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

DerivedControl derive_control(const ControlledBody& body, const ReferenceForm& form);

}  // namespace etalon::symbolic
