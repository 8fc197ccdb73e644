// The prover accepts the printed laws and rejects deliberately wrong ones — by both of its paths,
// the algebraic reduction and the exact rational witness. The derivation from the reference form
// reproduces the printed laws. Mistakes that a law would share with what it is proved against (the
// algebra, the form, the error coordinates) are rejected too.
#define BOOST_TEST_MODULE symbolic_prover
#include <boost/test/unit_test.hpp>

#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/errata.hpp"
#include "symbolic/helper_faults.hpp"
#include "symbolic/reference_form_equivalence.hpp"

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
      BOOST_TEST(r.anchors_hold());
      BOOST_TEST(r.coordinates_round_trip);
      BOOST_TEST(r.nonzero_components.empty());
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

// Mistakes made the same way in a law and in what it is proved against, put in force everywhere
// (ScopedHelperFaults): in the closed loop they cancel; the anchors and the round trip do not.
namespace {

bool names(const ProofReport& r, const std::string& prefix) {
  return std::any_of(r.nonzero_components.begin(), r.nonzero_components.end(),
                     [&](const std::string& c) { return c.rfind(prefix, 0) == 0; });
}
bool only_names(const ProofReport& r, const std::string& prefix) {
  return !r.nonzero_components.empty() &&
         std::all_of(r.nonzero_components.begin(), r.nonzero_components.end(),
                     [&](const std::string& c) { return c.rfind(prefix, 0) == 0; });
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_anchors_hold_for_the_algebra_as_it_is) {
  BOOST_TEST(helper_faults() == nullptr);
  const std::vector<AnchorReport> anchors = algebra_anchors();
  for (const AnchorReport& a : anchors) BOOST_TEST(a.holds, a.name);
  for (const char* name : {"i o j = k", "a o b = m(a) b", "u x v = K(u) v", "matrix_gain_times(d, u, +1, v)",
                           "matrix_gain_times(d, u, -1, v)", "rotation by 90 deg about z",
                           "rotate_by_conjugate", "(5.1)", "(1.1)", "(1.2)", "(1.3)", "(1.4)"})
    BOOST_TEST(std::any_of(anchors.begin(), anchors.end(),
                           [&](const AnchorReport& a) { return a.name.rfind(name, 0) == 0; }),
               name);
}

// A cross product of the wrong handedness everywhere (b × a for a × b): the mirrored algebra is
// consistent, and the scalar law (2.11), whose form has no skew part, closes its loop by both paths
// in it; i∘j = −k, the rotation about z turned the other way and K(u) v reject it.
BOOST_AUTO_TEST_CASE(a_mirrored_cross_product_is_rejected_by_the_anchors) {
  const ScopedHelperFaults mirrored({[](const Vec3& a, const Vec3& b) {
                                       return Vec3{{a[2] * b[1] - a[1] * b[2], a[0] * b[2] - a[2] * b[0],
                                                    a[1] * b[0] - a[0] * b[1]}};
                                     },
                                     nullptr, nullptr});
  for (const std::string law : {"law_2_11", "law_5_7_5_12", "law_2_2_2_6"}) {
    BOOST_TEST_CONTEXT(law) {
      const ProofReport r = prove_closed_loop(find_law(law), {}, 4);
      BOOST_TEST(!r.proved());
      BOOST_TEST(!r.anchors_hold());
      for (const char* a : {"anchor: i o j = k", "anchor: rotation by 90 deg about z",
                            "anchor: rotate_by_conjugate", "anchor: u x v = K(u) v", "anchor: (5.1)"})
        BOOST_TEST(names(r, a), a);
      if (law == "law_2_11") {   // without the anchors it would pass
        BOOST_TEST(r.residual_reduces_to_zero);
        BOOST_TEST(r.witness_nonzero == 0);
        BOOST_TEST(only_names(r, "anchor: "));
      }
    }
  }
}

// matrix_gain_times ignoring its sign (P0* + K(p_v*) in the Delta laws' (1.2)): the form the laws are
// proved against is written with its own operators, so the Delta matrix laws fail by both paths; the
// (1.1) laws, sign +1, still close their loop, and the anchor rejects them all. Sec. 1 reads (1.6)
// against that same form, so the paper is not blamed for the helper: its row still agrees.
BOOST_AUTO_TEST_CASE(a_matrix_gain_that_ignores_its_sign_is_rejected) {
  const ScopedHelperFaults unsigned_skew(
      {nullptr,
       [](const Vec3& d, const Vec3& v, int, const Vec3& x) {
         return Vec3{{d[0] * x[0] + v[1] * x[2] - v[2] * x[1], d[1] * x[1] + v[2] * x[0] - v[0] * x[2],
                      d[2] * x[2] + v[0] * x[1] - v[1] * x[0]}};
       },
       nullptr});
  for (const std::string law : {"law_2_2_2_6", "law_2_4_2_6"}) {
    BOOST_TEST_CONTEXT(law) {
      const ProofReport r = prove_closed_loop(find_law(law), {}, 4);
      BOOST_TEST(!r.proved());
      BOOST_TEST(!r.residual_reduces_to_zero);
      BOOST_TEST(r.witness_nonzero == r.witness_points);
      BOOST_TEST(names(r, "anchor: matrix_gain_times(d, u, -1, v)"));
    }
  }
  const ProofReport plus = prove_closed_loop(find_law("law_2_1_2_5"), {}, 4);
  BOOST_TEST(!plus.proved());
  BOOST_TEST(plus.residual_reduces_to_zero);
  BOOST_TEST(plus.witness_nonzero == 0);
  BOOST_TEST(only_names(plus, "anchor: matrix_gain_times(d, u, -1, v)"));
  // The law's own steps now differ from the derivation from (1.2): `verify` says so as well.
  const auto entries = compare_with_derivation(find_law("law_2_2_2_6"), {}, false);
  BOOST_TEST(std::any_of(entries.begin(), entries.end(), [](const ErrataEntry& e) { return !e.agrees; }));
  for (const FormCheck& c : section1_form_checks())
    if (c.equation == "(1.5)" || c.equation == "(1.6)") BOOST_TEST(check_form(c).agrees, c.equation);
}

// The error coordinates' substitution with omega_X = d + omega_Z (the program rate not turned into
// body axes for Delta, the rate error not for delta): the algebraic path converts the law and the
// control with the same map, so it cancels there; the round trip back to body coordinates does not.
BOOST_AUTO_TEST_CASE(error_coordinates_with_an_unrotated_rate_are_rejected_by_the_round_trip) {
  const ScopedHelperFaults unrotated({nullptr, nullptr, [](GiNaC::exmap& to_error, const ControlledBody& b) {
                                        for (int i = 0; i < 3; ++i) to_error[b.omega_x[i]] = b.d[i] + b.omega_z[i];
                                      }});
  for (const std::string law : {"law_5_7_5_12", "law_2_22_2_23", "law_2_12", "law_5_1_5_6"}) {
    BOOST_TEST_CONTEXT(law) {
      const ProofReport r = prove_closed_loop(find_law(law), {}, 4);
      BOOST_TEST(!r.proved());
      BOOST_TEST(!r.coordinates_round_trip);
      BOOST_TEST(!r.residual_reduces_to_zero);
      BOOST_TEST(names(r, "round trip error -> body -> error: d1"));
      BOOST_TEST(names(r, "round trip body -> error -> body: omega"));
      if (law != "law_5_1_5_6") BOOST_TEST(only_names(r, "round trip "));   // the rest cancels (Delta)
    }
  }
}
