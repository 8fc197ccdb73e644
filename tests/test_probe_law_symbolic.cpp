// The probe law of a second shape (tests/probe_law/law_99_1.cpp: error variable ν*_v, scalar
// gains, no controller states, reference form (1.2)) goes through the same prover, derivation and
// errata paths as the printed laws — and its mutants are rejected by both of the prover's paths.
#define BOOST_TEST_MODULE probe_law_symbolic
#include <boost/test/unit_test.hpp>

#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/errata.hpp"

using namespace etalon::symbolic;
using GiNaC::ex;

namespace {
const Law& probe() { return find_law("(99.1)"); }

void expect_rejected(const Mutation& m) {
  BOOST_TEST_CONTEXT(m.description) {
    const ProofReport r = prove_closed_loop(probe(), {m}, 6);
    BOOST_TEST(!r.proved());
    BOOST_TEST(!r.residual_reduces_to_zero);
    BOOST_TEST(r.witness_nonzero == r.witness_points);
  }
}
}  // namespace

BOOST_AUTO_TEST_CASE(the_probe_is_in_the_catalogue_with_its_shape) {
  const Law& l = probe();
  BOOST_TEST(l.id() == "law_99_1");
  BOOST_TEST(l.reference_form().number() == "(1.2)");
  BOOST_TEST((l.shape().states() == ControllerStates::none));
  BOOST_TEST(law_catalogue().back() == &l);   // (99.1) follows every printed law
}

BOOST_AUTO_TEST_CASE(the_probe_is_proved_and_derived) {
  const ProofReport r = prove_closed_loop(probe(), {}, 16);
  BOOST_TEST(r.euler_gives_eps);
  BOOST_TEST(r.residual_reduces_to_zero);
  BOOST_TEST(r.witness_nonzero == 0);
  BOOST_TEST(r.proved());
  const auto entries = compare_with_derivation(probe());
  BOOST_TEST(entries.size() == 6u);   // no state rates: the stabilizing acceleration and ε_X
  for (const auto& e : entries) BOOST_TEST_CONTEXT(e.quantity) { BOOST_TEST(e.agrees); }
}

BOOST_AUTO_TEST_CASE(mutants_of_the_probe_are_rejected) {
  expect_rejected({"rhs", "sign of the position term flipped",
                   [](const std::vector<ex>& r, const Program&, const ControlledBody& b) {
                     std::vector<ex> out = r;
                     const Quat nu = conj(b.lambda_p) * b.lambda;
                     for (int i = 0; i < 3; ++i) out[i] += 4 * b.q0 * nu.v[i];
                     return out;
                   }});
  expect_rejected({"z_rhs", "the (z.b) z / nu0 term of the inverse dropped",
                   [](const std::vector<ex>&, const Program&, const ControlledBody&) {
                     return std::vector<ex>{ex(0)};
                   }});
  expect_rejected({"Delta_eps", "omega x Delta omega dropped",
                   [](const std::vector<ex>&, const Program& p, const ControlledBody&) {
                     const Vec3 u = p.vec("Delta_u");
                     return std::vector<ex>{u[0], u[1], u[2]};
                   }});
}
