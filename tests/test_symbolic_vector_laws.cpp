// The laws in ν_v, ν*_v and the Gibbs vector Θ ((2.1)-(2.4) with matrix gains, (2.11)-(2.14) with
// scalar ones): their prover paths reject deliberately wrong laws by both witnesses, and each scalar
// law is its matrix law at the gains (2.10).
#define BOOST_TEST_MODULE symbolic_vector_laws
#include <boost/test/unit_test.hpp>

#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/law_steps.hpp"
#include "symbolic/unit_sphere.hpp"

using namespace etalon::symbolic;
using GiNaC::ex;

namespace {

std::vector<ex> components(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 vec(const std::vector<ex>& r) { return Vec3{{r[0], r[1], r[2]}}; }

void expect_rejected(const std::string& law, const Mutation& m) {
  BOOST_TEST_CONTEXT(law << ": " << m.description) {
    const ProofReport r = prove_closed_loop(find_law(law), {m}, 4);
    BOOST_TEST(!r.proved());
    BOOST_TEST(!r.residual_reduces_to_zero);
    BOOST_TEST(r.witness_nonzero == r.witness_points);
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_vector_laws_have_their_shapes) {
  // The eight printed laws without controller states (named, so that a new law leaves this alone).
  for (const char* eq : {"(2.1)+(2.5)", "(2.2)+(2.6)", "(2.3)+(2.5)", "(2.4)+(2.6)", "(2.11)", "(2.12)",
                         "(2.13)", "(2.14)"})
    BOOST_TEST((find_law(eq).shape().states() == ControllerStates::none), eq);
  BOOST_TEST((find_law("(2.13)").shape().variable == ErrorVariable::theta_xi));
  BOOST_TEST((find_law("(2.2)+(2.6)").shape().gains == GainStructure::matrix));
}

BOOST_AUTO_TEST_CASE(mutants_of_the_vector_laws_are_rejected) {
  // A wrong sign in a skew gain: (1.2) has P0* − K(p_v*); the mutant uses + K.
  expect_rejected("law_2_2_2_6", {"rhs", "sign of K(p_v) flipped",
                                  [](const std::vector<ex>& r, const Program& p, const ControlledBody& b) {
                                    return components(vec(r) - ex(2) * cross(b.p_v, p.vec("z_dot")));
                                  }});
  // The matrix product taken in the other order: [ν0 E − K(ν_v)][P0 + K(p_v)] δω_ξ / 2 in place of
  // [P0 + K(p_v)][ν0 E − K(ν_v)] δω_ξ / 2.
  expect_rejected("law_2_1_2_5",
                  {"rhs", "[P0 + K(p_v)][nu0 E - K(nu_v)] taken in the other order",
                   [](const std::vector<ex>& r, const Program& p, const ControlledBody& b) {
                     const Quat nu = {p.step("nu").lhs[0], {{p.step("nu").lhs[1], p.step("nu").lhs[2], p.step("nu").lhs[3]}}};
                     const Vec3 Ad = matrix_gain_times(b.P0, b.p_v, +1, p.vec("delta_omega_xi"));
                     const Vec3 swapped = ex(1) / 2 * (nu.w * Ad - cross(nu.v, Ad));
                     return components(vec(r) + matrix_gain_times(b.P0, b.p_v, +1, p.vec("y_dot")) - swapped);
                   }});
  // A missing ν0⁻¹ in (2.12).
  expect_rejected("law_2_12", {"position_gain", "nu0^-1 dropped",
                               [](const std::vector<ex>& r, const Program& p, const ControlledBody&) {
                                 return std::vector<ex>{r[0] * p.step("nu_star").lhs[0]};
                               }});
  // δω in place of Δω in the Δ Gibbs-vector law.
  expect_rejected("law_2_14", {"Delta_omega", "delta omega in place of Delta omega",
                               [](const std::vector<ex>&, const Program&, const ControlledBody& b) {
                                 return components(b.omega_x - b.omega_z);
                               }});
  // A wrong sign in the Θ law's matrix part: (1.1) has Q0 + K(q_v); the mutant uses − K.
  expect_rejected("law_2_3_2_5", {"rhs", "sign of K(q_v) flipped",
                                  [](const std::vector<ex>& r, const Program& p, const ControlledBody& b) {
                                    return components(vec(r) + ex(2) * cross(b.q_v, p.vec("theta")));
                                  }});
}

// (2.10): P0 = p0 E, Q0 = q0 E, p_v = q_v = 0 turns each matrix law into its scalar law. Both ε_X
// are compared exactly at random rational points of the spheres.
BOOST_AUTO_TEST_CASE(scalar_laws_are_the_matrix_laws_at_the_gains_2_10) {
  const std::pair<const char*, const char*> pairs[] = {{"(2.1)+(2.5)", "(2.11)"},
                                                      {"(2.2)+(2.6)", "(2.12)"},
                                                      {"(2.3)+(2.5)", "(2.13)"},
                                                      {"(2.4)+(2.6)", "(2.14)"}};
  for (const auto& [matrix, scalar] : pairs) {
    BOOST_TEST_CONTEXT(matrix << " vs " << scalar) {
      const Law& lm = find_law(matrix);
      const Law& ls = find_law(scalar);
      BOOST_TEST((lm.shape().variable == ls.shape().variable));
      ControlledBody bm(lm.shape()), bs(ls.shape());
      Program pm, ps;
      const LawOutputs om = lm.build(bm, pm), os = ls.build(bs, ps);
      // bm's symbols in bs's: the instant inputs in signature order, the gains by (2.10).
      GiNaC::exmap to_scalar;
      const auto& im = bm.inputs();
      const auto& is = bs.inputs();
      const std::size_t instant = instant_inputs().size();
      for (std::size_t i = 0; i < instant; ++i) to_scalar[im[i].symbol] = is[i].symbol;
      for (int i = 0; i < 3; ++i) {
        to_scalar[bm.P0[i]] = bs.p0, to_scalar[bm.Q0[i]] = bs.q0;
        to_scalar[bm.p_v[i]] = 0, to_scalar[bm.q_v[i]] = 0;
      }
      RationalSampler r(77);
      for (int k = 0; k < 3; ++k) {
        GiNaC::exmap point;
        const auto a = r.unit_quaternion(), c = r.unit_quaternion();
        for (int i = 0; i < 4; ++i) point[bs.lambda[i]] = a[i], point[bs.lambda_p[i]] = c[i];
        for (int i = 0; i < 3; ++i) {
          point[bs.omega_x[i]] = r.uniform(-2, 2), point[bs.omega_z[i]] = r.uniform(-2, 2);
          point[bs.eps_z[i]] = r.uniform(-2, 2), point[bs.M[i]] = r.uniform(-2, 2);
        }
        for (int i = 0; i < 6; ++i) point[bs.J[i]] = i < 3 ? r.uniform(10, 20) : r.uniform(-2, 2);
        point[bs.p0] = r.uniform(1, 3), point[bs.q0] = r.uniform(1, 3);
        for (int i = 0; i < 3; ++i) {
          const ex vm = pm.flatten(om.eps_x[i]).subs(to_scalar).subs(point);
          const ex vs = ps.flatten(os.eps_x[i]).subs(point);
          BOOST_TEST((vm - vs).is_zero());
          BOOST_TEST(!vs.is_zero());   // a real value, not 0 = 0
        }
      }
    }
  }
}
