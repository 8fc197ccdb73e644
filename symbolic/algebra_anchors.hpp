#pragma once
// Fixed anchors of the algebra every proof rests on, checked with each law by prove_closed_loop.
// A law and the form it is proved against are built from the same helpers (quaternion.hpp) or the
// same operators (reference_form.hpp); a mistake made the same way everywhere — a mirrored cross
// product, a skew part that ignores its sign — keeps the algebra consistent and cancels in the
// proof. Against values known without those helpers it cannot:
//   Hamilton's i∘j = k, j∘k = i, k∘i = j, i∘i = −1; a∘b = m(a) b, the matrix of (1.13) as printed,
//   and = the forms' hamilton_product;
//   a × b = K(a) b, the right-handed skew matrix of the forms; matrix_gain_times = diag(d) ± K(v);
//   the rotation by 90° about z, λ = (1 + k)/√2, as the frame change v_ξ = λ∘v_X∘λ̄ of docs/math.md §1:
//   x -> y, y -> −x, z -> z (its matrix), and rotate_by_conjugate's λ̄∘y∘λ = x;
//   (5.1) 2λ̇ = λ∘ω_X along closed_loop_field: at λ = 1, spinning about z at unit rate, the body's
//   x axis moves toward inertial y, d(λ∘x∘λ̄)/dt = y;
//   (1.1)-(1.4) at fixed values of their variables and gains, against their values worked by hand.
#include <string>
#include <vector>

namespace etalon::symbolic {

struct AnchorReport {
  std::string name;   // e.g. "i o j = k, j o k = i, k o i = j, i o i = -1"
  bool holds = false;
};

std::vector<AnchorReport> algebra_anchors();

}  // namespace etalon::symbolic
