#pragma once
// The two scalar-gain onboard algorithms of sec. 5, each driving a non-normalized error quaternion
// to its reference form: δ (error in ξ) N = Λ∘λ̄° by (1.3), Δ (error in X) N* = λ̄°∘Λ by (1.4).

namespace etalon {

enum class Algorithm { delta_5_1_5_6, Delta_5_7_5_12 };

// "(5.1)-(5.6)" or "(5.7)-(5.12)".
const char* equations(Algorithm algorithm);
// "(1.3)" or "(1.4)".
const char* reference_form(Algorithm algorithm);

}  // namespace etalon
