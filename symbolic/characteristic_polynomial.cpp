#include "symbolic/characteristic_polynomial.hpp"

namespace etalon::symbolic {

namespace {
Quat unit(int j) {
  Quat e;
  e[j] = 1;
  return e;
}
}  // namespace

CharacteristicSymbols::CharacteristicSymbols()
    : p{GiNaC::symbol("p0"), {{GiNaC::symbol("p1"), GiNaC::symbol("p2"), GiNaC::symbol("p3")}}},
      q{GiNaC::symbol("q0"), {{GiNaC::symbol("q1"), GiNaC::symbol("q2"), GiNaC::symbol("q3")}}} {}

GiNaC::matrix left_product_matrix(const Quat& x) {
  GiNaC::matrix m(4, 4);
  for (int j = 0; j < 4; ++j) {
    const Quat col = x * unit(j);
    for (int i = 0; i < 4; ++i) m(i, j) = GiNaC::expand(col[i]);
  }
  return m;
}

GiNaC::matrix printed_matrix_1_13(const Quat& x) {
  const ex &x0 = x[0], &x1 = x[1], &x2 = x[2], &x3 = x[3];
  return GiNaC::matrix{{x0, -x1, -x2, -x3}, {x1, x0, -x3, x2}, {x2, x3, x0, -x1}, {x3, -x2, x1, x0}};
}

GiNaC::ex characteristic_determinant(const Quat& p, const Quat& q, const GiNaC::symbol& s) {
  const GiNaC::matrix mp = left_product_matrix(p), mq = left_product_matrix(q);
  GiNaC::matrix M(4, 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) M(i, j) = (i == j ? s * s : ex(0)) + s * mp(i, j) + mq(i, j);
  return GiNaC::expand(M.determinant());
}

GiNaC::ex printed_quartic(const Quat& p, const Quat& q, const GiNaC::symbol& s) {
  const ex pp = norm(p), qq = norm(q);                       // p∘p, q∘q as defined after the quartic
  const ex pq_qp = 2 * (p.w * q.w + dot(p.v, q.v));          // p∘q + q∘p as defined there
  return GiNaC::pow(s, 4) + 2 * p.w * GiNaC::pow(s, 3) + (2 * q.w + pp) * s * s + pq_qp * s + qq;
}

CharacteristicProof prove_characteristic_square(const CharacteristicSymbols& sym, const GiNaC::ex& quartic) {
  CharacteristicProof out;
  out.difference = GiNaC::expand(characteristic_determinant(sym.p, sym.q, sym.s) - GiNaC::pow(quartic, 2));
  out.proved = out.difference.is_zero();
  out.difference_terms = out.proved ? 0 : (GiNaC::is_a<GiNaC::add>(out.difference) ? out.difference.nops() : 1);
  return out;
}

}  // namespace etalon::symbolic
