// The prover accepts the printed laws and rejects deliberately wrong ones — by both of its paths,
// the algebraic reduction and the exact rational witness. The derivation from the reference form
// reproduces the printed laws.
#define BOOST_TEST_MODULE symbolic_prover
#include <boost/test/unit_test.hpp>

#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/errata.hpp"

#include <algorithm>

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
                        [](const std::vector<ex>&, const Program&, const ControlledBody& b) {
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
  // A wrong inertia product (J13 and J23 swapped, as a wrong shared helper would make it): a failed
  // proof — (L1) fails and so does every witness — not an internal error; the derivation, which
  // does not use J, still goes through.
  const Mutation swapped_J{"torque", "J13 and J23 swapped in the torque",
                           [](const std::vector<ex>&, const Program& p, const ControlledBody& b) {
                             std::array<ex, 6> J = b.J;
                             std::swap(J[4], J[5]);
                             const Vec3 eps = p.vec("eps_x");
                             return components(symmetric_times(J, eps) +
                                               cross(b.omega_x, symmetric_times(J, b.omega_x)) - b.M);
                           }};
  const ProofReport r = prove_closed_loop(find_law(law), {swapped_J}, 4);
  BOOST_TEST(!r.proved());
  BOOST_TEST(!r.euler_gives_eps);
  BOOST_TEST(r.witness_nonzero == r.witness_points);
  BOOST_TEST(compare_with_derivation(find_law(law), {swapped_J}, false).size() == 8u);
}

// The algebraic path's other links, each on its own: a wrong ν* step and a wrong rate-error step
// are rejected even where the rest of the law is right, and so is a stabilizing acceleration that
// the law does not add into ε_X.
BOOST_AUTO_TEST_CASE(each_link_of_the_algebraic_path_can_fail) {
  const Mutation nu_conjugated{"nu_star", "nu* conjugated (lambda-bar o lambda_p)",
                               [](const std::vector<ex>& r, const Program&, const ControlledBody&) {
                                 return std::vector<ex>{r[0], -r[1], -r[2], -r[3]};
                               }};
  const ProofReport a = prove_closed_loop(find_law("law_5_7_5_12"), {nu_conjugated}, 4);
  BOOST_TEST(!a.residual_reduces_to_zero);
  BOOST_TEST(a.witness_nonzero == a.witness_points);
  BOOST_TEST((std::find(a.nonzero_components.begin(), a.nonzero_components.end(), "nu_star step 1") !=
              a.nonzero_components.end()));
  const Mutation eps_doubled{"eps_x", "stabilizing part counted twice in eps_x",
                             [](const std::vector<ex>& r, const Program& p, const ControlledBody&) {
                               const Vec3 d = p.vec("delta_eps");
                               return std::vector<ex>{r[0] + d[0], r[1] + d[1], r[2] + d[2]};
                             }};
  const ProofReport b = prove_closed_loop(find_law("law_5_1_5_6"), {eps_doubled}, 4);
  BOOST_TEST(!b.residual_reduces_to_zero);
  BOOST_TEST(b.witness_nonzero == b.witness_points);
  BOOST_TEST((std::find(b.nonzero_components.begin(), b.nonzero_components.end(),
                        "eps_x - program share - stabilizing 0") != b.nonzero_components.end()));
  // The lemmas hold for both variants (they are law-independent).
  for (const Law* l : law_catalogue()) {
    const ProofReport r = prove_closed_loop(*l, {}, 1);
    BOOST_TEST(r.lemmas.size() == 2u);
    for (const auto& m : r.lemmas) BOOST_TEST(m.holds);
  }
}

// Witness points are generic: no value is an integer, so a stray factor of s cannot hide behind
// s = 1 (a law multiplied through by s^k is rejected by the witness as well).
BOOST_AUTO_TEST_CASE(a_stray_factor_of_s_is_caught_by_every_witness_point) {
  const Mutation stray_s{"Delta_eps", "stabilizing acceleration multiplied by s",
                         [](const std::vector<ex>& r, const Program&, const ControlledBody& b) {
                           return std::vector<ex>{r[0] * b.s, r[1] * b.s, r[2] * b.s};
                         }};
  const ProofReport r = prove_closed_loop(find_law("law_5_7_5_12"), {stray_s}, 16);
  BOOST_TEST(!r.residual_reduces_to_zero);
  BOOST_TEST(r.witness_nonzero == 16);
}

BOOST_AUTO_TEST_CASE(misspelt_mutation_is_an_error_not_a_rejection) {
  const Mutation typo{"no_such_step", "typo",
                      [](const std::vector<ex>& r, const Program&, const ControlledBody&) { return r; }};
  BOOST_CHECK_THROW(prove_closed_loop(find_law("law_5_7_5_12"), {typo}, 1), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(derivation_reproduces_the_printed_laws) {
  for (const Law* l : law_catalogue()) {
    const auto entries = compare_with_derivation(*l);
    // The state rates (ṡ, ω̇0 for the regular laws), the stabilizing acceleration and ε_X.
    // Then one entry per other print of the law (Law::prints), which may be an erratum; two for a
    // four-dimensional print whose scalar part is an equation of its own.
    const std::size_t states = l->shape().states() == ControllerStates::s_omega0 ? 2 : 0;
    std::size_t print_entries = 0;
    for (const Print& p : l->prints()) print_entries += p.scalar_equation.empty() ? 1 : 2;
    BOOST_TEST(entries.size() == states + 6 + print_entries);
    for (const auto& e : entries) {
      BOOST_TEST_CONTEXT(l->id() << " " << e.quantity << " " << e.equation) {
        BOOST_TEST(!e.equation.empty());
        if (!e.other_print) BOOST_TEST(e.agrees);
        BOOST_TEST((e.status == "agrees") == e.agrees);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(derivation_comparison_flags_a_wrong_printed_law) {
  for (const std::string law : {"law_5_1_5_6", "law_5_7_5_12"}) {
    BOOST_TEST_CONTEXT(law) {
      int differing = 0;
      for (const auto& e : compare_with_derivation(find_law(law), {q_for_2q()})) {
        // The law's other prints (2.19), (2.24)... are read from ν*, the rate error and the gains,
        // not from the mutated step: they still agree with the derivation.
        if (e.other_print) {
          BOOST_TEST(e.agrees, e.equation);
          continue;
        }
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
