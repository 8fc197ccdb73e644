#pragma once
// The characteristic polynomial of (1.11) μ̈ + m(p) μ̇ + m(q) μ = 0, proved to be the square of the
// quartic printed after (3.14): det(s²E + s m(p) + m(q)) = [s⁴ + 2p0 s³ + (2q0 + ‖p‖) s² + 2(p·q) s + ‖q‖]².
#include "symbolic/quaternion.hpp"

#include <ginac/ginac.h>

#include <cstddef>

namespace etalon::symbolic {

// Generic gains p = p0 + p1 i1 + …, q = q0 + …, and the Laplace variable s.
struct CharacteristicSymbols {
  GiNaC::symbol s{"s"};
  Quat p, q;
  CharacteristicSymbols();
};

// m(x) from the Hamilton product: column j is x∘e_j (e_0 = 1, e_k = i_k), so m(x) y = x∘y.
GiNaC::matrix left_product_matrix(const Quat& x);
// m(x) as printed in (1.13).
GiNaC::matrix printed_matrix_1_13(const Quat& x);

// det(s²E + s m(p) + m(q)), expanded.
GiNaC::ex characteristic_determinant(const Quat& p, const Quat& q, const GiNaC::symbol& s);

// The printed quartic s⁴ + 2p0 s³ + (2q0 + p∘p) s² + (p∘q + q∘p) s + q∘q with the products as the
// paper defines them right after: p∘p = Σ p_i², q∘q = Σ q_i², p∘q + q∘p = 2 Σ p_i q_i. (Read as
// Hamilton products those would be p∘p̄, q∘q̄ and p∘q̄ + q∘p̄; the bars are lost in the print.)
GiNaC::ex printed_quartic(const Quat& p, const Quat& q, const GiNaC::symbol& s);

struct CharacteristicProof {
  bool proved = false;           // det − quartic² expands to 0
  GiNaC::ex difference;          // expanded det − quartic²
  std::size_t difference_terms = 0;
};
// Compares det(s²E + s m(p) + m(q)) with quartic², both expanded polynomials in s, p, q.
CharacteristicProof prove_characteristic_square(const CharacteristicSymbols& sym, const GiNaC::ex& quartic);

}  // namespace etalon::symbolic
