#pragma once
// Derivation of a law from its reference form, in error coordinates (docs/math.md §9) on the lemmas
// (L1)-(L3) that prove_closed_loop checks:
//   ṡ    (regular laws) from the norm equation (2.21), d‖N‖/dt = ω0 ‖N‖, with N = n/s;
//   the control — (ω̇0, u) for the regular laws, u alone otherwise: the form's variable is
//   differentiated twice along 2ṅ = d∘n (or n∘d), ḋ = u, and the residual of the form — affine in
//   the control — is solved for it; then δε_X (2.5) or Δε_X (2.6) from u, and ε_X by (2.7)/(2.8).
// Results are simplified on the unit spheres.
#include "symbolic/law.hpp"

#include <stdexcept>
#include <vector>

namespace etalon::symbolic {

// Every expression in error coordinates (error_coordinates.hpp); `in_body` gives it in the body's.
struct DerivedControl {
  std::vector<ex> state_rates;   // ṡ, ω̇0 for the regular laws; empty otherwise
  Vec3 control;                  // u of (L3): δu_ξ or Δu_X
  Vec3 stabilizing;              // δε_X (2.5) or Δε_X (2.6)
  Vec3 eps_x;                    // the total required acceleration ε_X (2.7)/(2.8)
  GiNaC::exmap to_body;          // n, d in body coordinates
  ex in_body(const ex& e) const { return e.subs(to_body); }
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
