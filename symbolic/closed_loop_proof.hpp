#pragma once
// Proof that a law closes the loop into its reference form: the torque goes into Euler's equations,
// the form's variable (ν_v, Θ, N or N*) is differentiated twice along the closed-loop field, and the form's residual must vanish
// (1) algebraically — each component brought to one fraction, its numerator reduced modulo
//     ‖λ‖ = 1 (remainder in λ0) and then ‖λ°‖ = 1 (remainder in λ°0), is identically zero — and
// (2) numerically, as an independent witness — the unreduced residual evaluated exactly at random
//     rational points (λ, λ° on the unit spheres, everything else free) is exactly zero;
// and both rest on checks that a mistake shared by the law and its form cannot pass: the algebra's
// fixed anchors (algebra_anchors.hpp) and the round trip of the error coordinates' substitution.
#include "symbolic/algebra_anchors.hpp"
#include "symbolic/error_coordinates.hpp"
#include "symbolic/law.hpp"

#include <string>
#include <vector>

namespace etalon::symbolic {

struct ProofReport {
  std::string law_id, equations, reference_form;
  bool euler_gives_eps = false;      // L1: ω̇_X = ε_X exactly, for the symbolic J and M
  std::vector<AnchorReport> anchors; // the algebra and (1.1)-(1.4) at fixed values
  // The substitution into error coordinates and back is the identity on the spheres
  // (ErrorCoordinates::round_trip_failures); part of the algebraic path.
  bool coordinates_round_trip = false;
  std::vector<LemmaReport> lemmas;   // (L2), (L3) of the law's variant
  // The algebraic path: (L1), the lemmas, the round trip, the law's ν* and rate-error steps, ε_X =
  // program share + stabilizing part, and the form's residual in error coordinates, each zero on
  // the spheres.
  bool residual_reduces_to_zero = false;
  int witness_points = 0;
  int witness_nonzero = 0;           // points where the residual is not exactly zero
  // What fails, e.g. "N_star_2" when the reduction leaves a remainder, "anchor: ..." for an anchor.
  std::vector<std::string> nonzero_components;
  double seconds = 0;
  bool anchors_hold() const {
    for (const auto& a : anchors)
      if (!a.holds) return false;
    return !anchors.empty();
  }
  // (L1), the anchors, the algebraic reduction (with the round trip) and every witness point.
  bool proved() const {
    return euler_gives_eps && anchors_hold() && residual_reduces_to_zero && witness_nonzero == 0;
  }
};

ProofReport prove_closed_loop(const Law& law, const std::vector<Mutation>& mutations = {},
                              int witness_points = 16, unsigned seed = 20020101);

// e brought to one fraction with numerator and denominator reduced modulo the unit-norm constraints.
ex simplify_on_spheres(const ex& e, const ControlledBody& body);
ex simplify_on_spheres(const ex& e, const std::vector<std::pair<GiNaC::symbol, ex>>& constraints);

}  // namespace etalon::symbolic
