// det(s²E + s m(p) + m(q)) of (1.11) equals the square of the quartic printed after (3.14): proved by
// expansion with GiNaC, and the comparison rejects wrong quartics (literal readings, typos).
#define BOOST_TEST_MODULE symbolic_characteristic_polynomial
#include <boost/test/unit_test.hpp>

#include "symbolic/characteristic_polynomial.hpp"

#include <iostream>

using namespace etalon::symbolic;
using GiNaC::ex;

namespace {
bool same(const GiNaC::matrix& a, const GiNaC::matrix& b) {
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j)
      if (!GiNaC::expand(a(i, j) - b(i, j)).is_zero()) return false;
  return true;
}
}  // namespace

BOOST_AUTO_TEST_CASE(m_of_1_13_is_left_multiplication) {
  const CharacteristicSymbols sym;
  BOOST_TEST(same(left_product_matrix(sym.p), printed_matrix_1_13(sym.p)));
  // A wrong sign in one entry of (1.13) is noticed.
  GiNaC::matrix wrong = printed_matrix_1_13(sym.p);
  wrong(1, 2) = -wrong(1, 2);
  BOOST_TEST(!same(left_product_matrix(sym.p), wrong));
}

BOOST_AUTO_TEST_CASE(why_a_square_the_pencil_is_m_of_a_quaternion) {
  // s²E + s m(p) + m(q) = m(x), x = s² + s p + q, and m(x)ᵀ m(x) = ‖x‖ E, so det = ‖x‖².
  const CharacteristicSymbols sym;
  const Quat x = Quat::from_scalar(sym.s * sym.s) + sym.s * sym.p + sym.q;
  const GiNaC::matrix mx = left_product_matrix(x);
  const GiNaC::matrix mp = left_product_matrix(sym.p), mq = left_product_matrix(sym.q);
  GiNaC::matrix pencil(4, 4);
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j) pencil(i, j) = (i == j ? sym.s * sym.s : ex(0)) + sym.s * mp(i, j) + mq(i, j);
  BOOST_TEST(same(pencil, mx));
  GiNaC::matrix nE(4, 4);
  for (unsigned i = 0; i < 4; ++i) nE(i, i) = norm(x);
  BOOST_TEST(same(mx.transpose().mul(mx), nE));
  BOOST_TEST(GiNaC::expand(norm(x) - printed_quartic(sym.p, sym.q, sym.s)).is_zero());
}

BOOST_AUTO_TEST_CASE(determinant_is_the_square_of_the_printed_quartic) {
  const CharacteristicSymbols sym;
  const ex det = characteristic_determinant(sym.p, sym.q, sym.s);
  const CharacteristicProof proof = prove_characteristic_square(sym, printed_quartic(sym.p, sym.q, sym.s));
  std::cout << "det(s^2 E + s m(p) + m(q)): " << det.nops() << " terms, degree " << det.degree(sym.s)
            << " in s; det - [printed quartic]^2 = " << proof.difference << "\n";
  BOOST_TEST(det.degree(sym.s) == 8);
  BOOST_TEST(proof.proved);
}

BOOST_AUTO_TEST_CASE(wrong_quartics_are_rejected) {
  const CharacteristicSymbols sym;
  const GiNaC::symbol& s = sym.s;
  const Quat &p = sym.p, &q = sym.q;
  const ex s4 = GiNaC::pow(s, 4), s3 = GiNaC::pow(s, 3), s2 = s * s;
  const ex pq = p.w * q.w + dot(p.v, q.v);
  struct Mutant {
    const char* what;
    ex quartic;
  };
  const Quat pq_qp = p * q + q * p;
  const Mutant mutants[] = {
      // p∘p, q∘q, p∘q + q∘p read literally as Hamilton products (their scalar parts).
      {"literal Hamilton products", s4 + 2 * p.w * s3 + (2 * q.w + (p * p).w) * s2 + pq_qp.w * s + (q * q).w},
      {"p0 instead of 2 p0", s4 + p.w * s3 + (2 * q.w + norm(p)) * s2 + 2 * pq * s + norm(q)},
      {"p.q instead of 2 p.q", s4 + 2 * p.w * s3 + (2 * q.w + norm(p)) * s2 + pq * s + norm(q)},
      {"p0 q0 - p_v.q_v", s4 + 2 * p.w * s3 + (2 * q.w + norm(p)) * s2 + 2 * (p.w * q.w - dot(p.v, q.v)) * s + norm(q)},
      {"q0^2 instead of |q|", s4 + 2 * p.w * s3 + (2 * q.w + norm(p)) * s2 + 2 * pq * s + q.w * q.w},
      {"q0 instead of 2 q0", s4 + 2 * p.w * s3 + (q.w + norm(p)) * s2 + 2 * pq * s + norm(q)},
  };
  for (const Mutant& m : mutants) {
    const CharacteristicProof proof = prove_characteristic_square(sym, m.quartic);
    std::cout << "mutant '" << m.what << "': rejected = " << !proof.proved << " (" << proof.difference_terms
              << " terms left)\n";
    BOOST_TEST(!proof.proved, m.what);
    BOOST_TEST(proof.difference_terms > 0u, m.what);
  }
}
