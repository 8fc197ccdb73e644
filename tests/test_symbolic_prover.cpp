// The prover accepts the printed laws and rejects deliberately wrong ones — by both of its paths,
// the algebraic reduction and the exact rational witness. The derivation from the reference form
// reproduces the printed laws.
#define BOOST_TEST_MODULE symbolic_prover
#include <boost/test/unit_test.hpp>

#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/errata.hpp"

using namespace etalon::symbolic;
using GiNaC::ex;

namespace {

std::vector<ex> negate(const std::vector<ex>& rhs) {
  std::vector<ex> out;
  for (const auto& e : rhs) out.push_back(-e);
  return out;
}
std::vector<ex> components(const Vec3& v) { return {v[0], v[1], v[2]}; }

Mutation flipped_position_sign() {
  return {"position_gain", "sign of -2 q0 s flipped",
          [](const std::vector<ex>& r, const Program&, const ControlledBody&) { return negate(r); }};
}
Mutation q_for_2q() {
  return {"position_gain", "q0 in place of 2 q0",
          [](const std::vector<ex>& r, const Program&, const ControlledBody&) {
            return std::vector<ex>{r[0] / 2};
          }};
}
Mutation omega0_sign_in_s_dot() {
  return {"s_dot", "sign of omega0 swapped in s_dot",
          [](const std::vector<ex>& r, const Program&, const ControlledBody&) { return negate(r); }};
}
Mutation omega0_sign_in_rate_gain() {
  return {"rate_gain", "p0 - omega0 in place of p0 + omega0",
          [](const std::vector<ex>&, const Program&, const ControlledBody& b) {
            return std::vector<ex>{b.p0 - b.omega0};
          }};
}
// The gyroscopic term ±ω_X × (rate error) dropped from the stabilizing acceleration.
Mutation gyroscopic_dropped(const std::string& step, const std::string& rate, int sign) {
  return {step, "omega x rate-error dropped",
          [rate, sign](const std::vector<ex>& r, const Program& p, const ControlledBody& b) {
            const Vec3 g = cross(b.omega_x, p.vec(rate));
            return components(Vec3{{r[0], r[1], r[2]}} - ex(sign) * g);
          }};
}

void expect_rejected(const std::string& law, const Mutation& m) {
  BOOST_TEST_CONTEXT(law << ": " << m.description) {
    const ProofReport r = prove_closed_loop(find_law(law), {m}, 8);
    BOOST_TEST(!r.proved());
    BOOST_TEST(!r.residual_reduces_to_zero);      // the algebraic path rejects it ...
    BOOST_TEST(r.witness_nonzero == r.witness_points);  // ... and so does every witness point
    BOOST_TEST(!r.nonzero_components.empty());
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(printed_laws_are_proved) {
  for (const Law* l : law_catalogue()) {
    BOOST_TEST_CONTEXT(l->id()) {
      const ProofReport r = prove_closed_loop(*l, {}, 8);
      BOOST_TEST(r.euler_gives_eps);
      BOOST_TEST(r.residual_reduces_to_zero);
      BOOST_TEST(r.witness_nonzero == 0);
      BOOST_TEST(r.witness_points == 8);
      BOOST_TEST(r.proved());
    }
  }
  BOOST_TEST(find_law("(5.1)-(5.6)").reference_form().number() == "(1.3)");
  BOOST_TEST(find_law("law_5_7_5_12").reference_form().number() == "(1.4)");
}

BOOST_AUTO_TEST_CASE(mutants_of_5_1_5_6_are_rejected) {
  const std::string law = "law_5_1_5_6";
  expect_rejected(law, flipped_position_sign());
  expect_rejected(law, q_for_2q());
  expect_rejected(law, omega0_sign_in_s_dot());
  expect_rejected(law, omega0_sign_in_rate_gain());
  expect_rejected(law, gyroscopic_dropped("delta_eps", "delta_omega", -1));
  // Δω (true relative rate) in place of the column difference δω.
  expect_rejected(law, {"delta_omega", "Delta omega in place of delta omega",
                        [](const std::vector<ex>&, const Program& p, const ControlledBody& b) {
                          const Quat nu = conj(b.lambda_p) * b.lambda;
                          return components(b.omega_x - rotate_by_conjugate(nu, b.omega_z));
                        }});
}

BOOST_AUTO_TEST_CASE(mutants_of_5_7_5_12_are_rejected) {
  const std::string law = "law_5_7_5_12";
  expect_rejected(law, flipped_position_sign());
  expect_rejected(law, q_for_2q());
  expect_rejected(law, omega0_sign_in_s_dot());
  expect_rejected(law, omega0_sign_in_rate_gain());
  expect_rejected(law, gyroscopic_dropped("Delta_eps", "Delta_omega", +1));
  expect_rejected(law, {"Delta_omega", "delta omega in place of Delta omega",
                        [](const std::vector<ex>&, const Program&, const ControlledBody& b) {
                          return components(b.omega_x - b.omega_z);
                        }});
  // The program acceleration used without rotating it into body axes.
  expect_rejected(law, {"eps_x", "eps_Z not rotated by nu*",
                        [](const std::vector<ex>&, const Program& p, const ControlledBody& b) {
                          return components(b.eps_z + p.vec("Delta_eps"));
                        }});
  // A torque that forgets the gyroscopic ω × Jω: Euler's equations no longer give ω̇ = ε.
  const Mutation no_gyro{"torque", "omega x J omega dropped from the torque",
                         [](const std::vector<ex>& r, const Program& p, const ControlledBody& b) {
                           return components(Vec3{{r[0], r[1], r[2]}} -
                                             cross(b.omega_x, p.vec("J_omega")));
                         }};
  expect_rejected(law, no_gyro);
  BOOST_TEST(!prove_closed_loop(find_law(law), {no_gyro}, 2).euler_gives_eps);
}

BOOST_AUTO_TEST_CASE(misspelt_mutation_is_an_error_not_a_rejection) {
  const Mutation typo{"no_such_step", "typo",
                      [](const std::vector<ex>& r, const Program&, const ControlledBody&) { return r; }};
  BOOST_CHECK_THROW(prove_closed_loop(find_law("law_5_7_5_12"), {typo}, 1), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(derivation_reproduces_the_printed_laws) {
  for (const Law* l : law_catalogue()) {
    const auto entries = compare_with_derivation(*l);
    BOOST_TEST(entries.size() == 8u);   // ṡ, ω̇0, the stabilizing acceleration and ε_X
    for (const auto& e : entries) {
      BOOST_TEST_CONTEXT(l->id() << " " << e.quantity) {
        BOOST_TEST(e.agrees);
        BOOST_TEST(!e.equation.empty());
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(derivation_comparison_flags_a_wrong_printed_law) {
  for (const std::string law : {"law_5_1_5_6", "law_5_7_5_12"}) {
    BOOST_TEST_CONTEXT(law) {
      int differing = 0;
      for (const auto& e : compare_with_derivation(find_law(law), {q_for_2q()})) {
        const bool position_part = e.quantity.rfind("stabilizing", 0) == 0 || e.quantity.rfind("eps_x", 0) == 0;
        BOOST_TEST(e.agrees == !position_part);   // ṡ and ω̇0 do not use the position gain
        if (!e.agrees) {
          ++differing;
          BOOST_TEST(!e.difference.empty());
        }
      }
      BOOST_TEST(differing == 6);
    }
  }
}
