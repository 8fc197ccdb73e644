// The quaternion-gain laws (2.17) and (2.22)+(2.23): deliberately wrong versions are rejected by both
// of the prover's paths; the scalar laws are their special cases (2.10); the errata compare every
// print; the equivalent forms of sec. 1 are identities (and wrong transcriptions are not); the
// errata table covers every numbered formula of secs. 1, 2 and 5.
#define BOOST_TEST_MODULE symbolic_quaternion_gain_laws
#include <boost/test/unit_test.hpp>

#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/errata.hpp"
#include "symbolic/errata_table.hpp"
#include "symbolic/reference_form_equivalence.hpp"
#include "symbolic/special_case.hpp"

#include <algorithm>
#include <map>
#include <set>

using namespace etalon::symbolic;
using GiNaC::ex;

namespace {

std::vector<ex> components(const Vec3& v) { return {v[0], v[1], v[2]}; }
std::vector<ex> components(const Quat& q) { return {q[0], q[1], q[2], q[3]}; }
Quat quat_step(const Program& p, const std::string& name) {
  const Step& s = p.step(name);
  return Quat{s.lhs.at(0), {{s.lhs.at(1), s.lhs.at(2), s.lhs.at(3)}}};
}
Vec3 vec(const std::vector<ex>& r) { return Vec3{{r.at(0), r.at(1), r.at(2)}}; }

// The mutants the quaternion-gain prover paths must reject, for a law whose steps are named
// rate_term (the 4-D rate term), position_term, omega0_dot, <eps> and <rate>.
std::vector<Mutation> quaternion_gain_mutants(const std::string& eps, const std::string& rate, bool delta_form) {
  std::vector<Mutation> m;
  // Operand order: p∘ΔΩ for ΔΩ∘p (Δ), δΩ∘p_X for p_X∘δΩ (δ).
  m.push_back({"rate_term", "operand order of the rate term swapped",
               [rate, delta_form](const std::vector<ex>&, const Program& p, const ControlledBody& b) {
                 const Quat Omega{b.omega0, p.vec(rate)};
                 if (!delta_form) return components(b.p * Omega);
                 const Quat p_x{b.p.w, p.vec("p_v_in_body")};
                 return components(Omega * p_x);
               }});
  m.push_back({"position_term", "q-bar for q",
               [delta_form](const std::vector<ex>&, const Program& p, const ControlledBody& b) {
                 const Quat a = quat_step(p, "inverse_error");
                 if (!delta_form) return components(a * conj(b.q));
                 const Quat q_x{b.q.w, p.vec("q_v_in_body")};
                 return components(conj(q_x) * a);
               }});
  m.push_back({eps, "-omega0 x rate error missing",
               [rate](const std::vector<ex>& r, const Program& p, const ControlledBody& b) {
                 return components(vec(r) + b.omega0 * p.vec(rate));
               }});
  m.push_back({"omega0_dot", "vector part of q dropped from omega0_dot",
               [delta_form](const std::vector<ex>& r, const Program& p, const ControlledBody& b) {
                 const Quat a = quat_step(p, "inverse_error");
                 const Vec3 q_v = delta_form ? p.vec("q_v_in_body") : b.q.v;
                 return std::vector<ex>{r.at(0) - 2 * dot(a.v, q_v)};
               }});
  m.push_back({eps, "sign of p_v x rate error flipped",
               [rate, delta_form](const std::vector<ex>& r, const Program& p, const ControlledBody& b) {
                 const Vec3 p_v = delta_form ? p.vec("p_v_in_body") : b.p.v;
                 return components(vec(r) - ex(2) * cross(p_v, p.vec(rate)));
               }});
  return m;
}

void expect_rejected(const std::string& law, const Mutation& m) {
  BOOST_TEST_CONTEXT(law << ": " << m.description) {
    const ProofReport r = prove_closed_loop(find_law(law), {m}, 6);
    BOOST_TEST(!r.proved());
    BOOST_TEST(!r.residual_reduces_to_zero);            // the algebraic path rejects it ...
    BOOST_TEST(r.witness_nonzero == r.witness_points);  // ... and so does every witness point
  }
}

const ErrataEntry& entry(const std::vector<ErrataEntry>& es, const std::string& equation,
                         const std::string& quantity = "") {
  for (const auto& e : es)
    if (e.equation == equation && (quantity.empty() || e.quantity == quantity)) return e;
  throw std::runtime_error("no errata entry " + equation);
}

}  // namespace

BOOST_AUTO_TEST_CASE(quaternion_gain_laws_are_proved_for_full_inertia_any_disturbance_and_program) {
  for (const std::string law : {"(2.17)", "(2.22)+(2.23)"}) {
    const ProofReport r = prove_closed_loop(find_law(law), {}, 8);
    BOOST_TEST(r.proved(), law);
    BOOST_TEST(r.witness_points == 8);
  }
  BOOST_TEST(find_law("(2.17)").reference_form().number() == "(1.3)");
  BOOST_TEST(find_law("(2.22)+(2.23)").reference_form().number() == "(1.4)");
}

BOOST_AUTO_TEST_CASE(mutants_of_the_quaternion_gain_laws_are_rejected_by_both_paths) {
  for (const Mutation& m : quaternion_gain_mutants("Delta_eps", "Delta_omega", false))
    expect_rejected("law_2_22_2_23", m);
  for (const Mutation& m : quaternion_gain_mutants("delta_eps", "delta_omega", true))
    expect_rejected("law_2_17", m);
}

BOOST_AUTO_TEST_CASE(scalar_laws_are_the_quaternion_gain_laws_at_zero_vector_parts) {
  // Over any catalogue: every regular scalar-gain law (the states s, omega0) names its quaternion-gain
  // law, of the same error variable, and is proved its special case; the reports are exactly those.
  const std::vector<SpecialCaseReport> all = prove_special_cases();
  std::set<std::string> regular_scalar, reported;
  for (const Law* l : law_catalogue()) {
    if (l->shape().gains != GainStructure::scalar || l->shape().states() != ControllerStates::s_omega0) continue;
    regular_scalar.insert(l->id());
    BOOST_TEST_CONTEXT(l->id()) {
      BOOST_TEST_REQUIRE(!l->special_case_of().empty());
      const Law& general = find_law(l->special_case_of());
      BOOST_TEST(to_string(general.shape().gains) == "quaternion");
      BOOST_TEST(to_string(general.shape().variable) == to_string(l->shape().variable));
    }
  }
  for (const SpecialCaseReport& r : all) {
    reported.insert(r.law_id);
    BOOST_TEST(r.holds, r.equations << " = " << r.general_equations);
  }
  BOOST_TEST(!regular_scalar.empty());
  BOOST_TEST((reported == regular_scalar));
  BOOST_TEST(reported.size() == all.size());
  BOOST_TEST(prove_special_case(find_law("(5.7)-(5.12)")).general_id == "law_2_22_2_23");
  BOOST_TEST(prove_special_case(find_law("(5.1)-(5.6)")).general_id == "law_2_17");
  // A wrong general law (2 q for q in its position term) is caught ...
  const Mutation doubled{"position_term", "position term doubled",
                         [](const std::vector<ex>& r, const Program&, const ControlledBody&) {
                           std::vector<ex> out;
                           for (const ex& e : r) out.push_back(2 * e);
                           return out;
                         }};
  for (const std::string law : {"(5.1)-(5.6)", "(5.7)-(5.12)"}) {
    const SpecialCaseReport r = prove_special_case(find_law(law), {doubled});
    BOOST_TEST(!r.holds, law);
    BOOST_TEST(std::count(r.differing.begin(), r.differing.end(), "omega0_dot") == 1);
  }
  // ... while one that differs only in the vector parts is, rightly, the same scalar law: the
  // special case says nothing about p_v, q_v (the closed-loop proofs do).
  const auto mutants = quaternion_gain_mutants("Delta_eps", "Delta_omega", false);
  BOOST_TEST(prove_special_case(find_law("(5.7)-(5.12)"), {mutants[1]}).holds);   // q-bar for q
  BOOST_CHECK_THROW(prove_special_case(find_law("(2.11)")), std::logic_error);
}

BOOST_AUTO_TEST_CASE(every_print_of_the_quaternion_laws_is_compared) {
  const auto delta = compare_with_derivation(find_law("(2.17)"));
  const auto Delta = compare_with_derivation(find_law("(2.22)+(2.23)"));
  for (const auto& e : delta) BOOST_TEST((e.other_print || e.agrees), e.equation << " " << e.quantity);
  for (const auto& e : Delta) BOOST_TEST((e.other_print || e.agrees), e.equation << " " << e.quantity);
  // (2.15), (2.16) as printed lack the −ω0 δω term that d(δΩ)/dt gives; with it they agree.
  BOOST_TEST(entry(delta, "(2.15)").status == "differs");
  BOOST_TEST(entry(delta, "(2.15), with -omega0 delta omega_xi").agrees);
  BOOST_TEST(entry(Delta, "(2.16)").status == "differs");
  // The difference is ω0 Δω_X exactly (d = Δω_X in error coordinates): the missing term.
  {
    const std::string d = entry(Delta, "(2.16)").difference;
    BOOST_TEST(d.rfind("[0] 0; ", 0) == 0u, d);
    for (const char* term : {"d1*omega0", "d2*omega0", "d3*omega0"}) {
      const std::string k(term), swapped = "omega0*" + k.substr(0, 2);
      BOOST_TEST((d.find(k) != std::string::npos || d.find(swapped) != std::string::npos), d);
    }
    BOOST_TEST(std::count(d.begin(), d.end(), '*') == 3);
  }
  BOOST_TEST(entry(Delta, "(2.16), with -omega0 Delta omega_X").agrees);
  BOOST_TEST(entry(delta, "(2.17)").agrees);
  BOOST_TEST(entry(Delta, "(2.18)").agrees);
  BOOST_TEST(entry(Delta, "(2.22), as printed", "omega0_dot").agrees);
  BOOST_TEST(entry(Delta, "(2.23), as printed", "stabilizing").agrees);
  const auto s56 = compare_with_derivation(find_law("(5.1)-(5.6)"));
  const auto s712 = compare_with_derivation(find_law("(5.7)-(5.12)"));
  for (const char* eq : {"(2.19)", "(2.24)", "(2.25)"}) BOOST_TEST(entry(s56, eq).agrees, eq);
  for (const char* eq : {"(2.20)", "(2.26)", "(2.27)"}) BOOST_TEST(entry(s712, eq).agrees, eq);
}

// A law whose prints are another law's with one of them altered: the errata must notice.
class MutatedPrint final : public Law {
 public:
  MutatedPrint(const Law& base, std::string equation, std::function<Quat(Quat, const ControlledBody&, const LawOutputs&)> alter)
      : base_(base), equation_(std::move(equation)), alter_(std::move(alter)) {}
  std::string equations() const override { return base_.equations(); }
  std::string title() const override { return base_.title(); }
  LawShape shape() const override { return base_.shape(); }
  LawOutputs build(const ControlledBody& b, Program& p) const override { return base_.build(b, p); }
  std::vector<Print> prints() const override {
    std::vector<Print> out = base_.prints();
    for (Print& p : out)
      if (p.equation == equation_) {
        auto original = p.build_4d;
        auto alter = alter_;
        p.build_4d = [original, alter](const ControlledBody& b, Program& prog, const LawOutputs& o) {
          return alter(original(b, prog, o), b, o);
        };
      }
    return out;
  }

 private:
  const Law& base_;
  std::string equation_;
  std::function<Quat(Quat, const ControlledBody&, const LawOutputs&)> alter_;
};

BOOST_AUTO_TEST_CASE(a_mutated_print_changes_its_row_to_differs) {
  const Law& law = find_law("(2.22)+(2.23)");
  // One sign: ω_X × Δω_X with the wrong sign in (2.18).
  const MutatedPrint sign(law, "(2.18)", [](Quat q, const ControlledBody& b, const LawOutputs& o) {
    return q - ex(2) * Quat::from_vector(cross(b.omega_x, o.rate_error));
  });
  BOOST_TEST(entry(compare_with_derivation(sign), "(2.18)").status == "differs");
  // One factor: 1 in place of 1/2 in front of |Δω|² − ω0² in (2.22).
  const MutatedPrint factor(law, "(2.23), as printed", [](Quat q, const ControlledBody& b, const LawOutputs& o) {
    q.w = q.w + (dot(o.rate_error, o.rate_error) - b.omega0 * b.omega0) / 2;
    return q;
  });
  const auto es = compare_with_derivation(factor);
  BOOST_TEST(entry(es, "(2.22), as printed", "omega0_dot").status == "differs");
  BOOST_TEST(entry(es, "(2.23), as printed", "stabilizing").status == "agrees");
}

BOOST_AUTO_TEST_CASE(section_1_forms_are_equivalent_as_read_and_1_8_only_after_a_correction) {
  std::set<std::string> seen;
  for (const FormCheck& c : section1_form_checks()) {
    const FormCheckResult r = check_form(c);
    seen.insert(r.equation);
    if (r.equation == "(1.8)") {
      BOOST_TEST(!r.agrees);              // p*∘μ̇* is not μ̇*∘p*: the operand order of (1.4)
      BOOST_TEST(r.correction_agrees);
      BOOST_TEST(!r.difference.empty());
    } else {
      BOOST_TEST(r.agrees, r.equation << ": " << r.difference);
    }
  }
  for (const char* eq : {"(1.5)", "(1.6)", "(1.7)", "(1.8)", "(1.9)", "(1.10)", "(1.11)", "(1.12)",
                         "(1.13)", "(1.14)", "(1.15)", "(1.16)"})
    BOOST_TEST(seen.count(eq) == 1u, eq);
}

BOOST_AUTO_TEST_CASE(wrong_transcriptions_of_section_1_are_rejected) {
  const std::vector<FormCheck> checks = section1_form_checks();
  auto find = [&](const std::string& eq) {
    for (const auto& c : checks)
      if (c.equation == eq) return c;
    throw std::runtime_error("no check " + eq);
  };
  // (1.10) taken literally (μ0 p_v, the overdot not restored).
  FormCheck literal = find("(1.10)");
  literal.printed = [](const FormSymbols& f) {
    return components(f.mu_ddot.v + f.p.w * f.mu_dot.v + f.mu.w * f.p.v + cross(f.p.v, f.mu_dot.v) +
                      f.q.w * f.mu.v + f.mu.w * f.q.v + cross(f.q.v, f.mu.v));
  };
  BOOST_TEST(!check_form(literal).agrees);
  // (1.9) with the sign of p_v·μ̇_v flipped.
  FormCheck sign = find("(1.9)");
  sign.printed = [](const FormSymbols& f) {
    return std::vector<ex>{f.mu_ddot.w + f.p.w * f.mu_dot.w + dot(f.p.v, f.mu_dot.v) + f.q.w * f.mu.w -
                           dot(f.q.v, f.mu.v)};
  };
  BOOST_TEST(!check_form(sign).agrees);
  // (1.12) with m(·) in place of n(·): the left product is the wrong side for (1.4).
  FormCheck side = find("(1.12)");
  side.printed = [](const FormSymbols& f) {
    return components(f.mu_ddot + times(m_matrix(f.p), f.mu_dot) + times(m_matrix(f.q), f.mu));
  };
  BOOST_TEST(!check_form(side).agrees);
  // (1.5) claimed for unequal diagonal gains: it needs P0 = p0 E.
  FormCheck unequal = find("(1.5)");
  unequal.anchor = [](const FormSymbols& f) {
    return components(f.y_ddot + matrix_gain_times(f.P0, f.p_v, +1, f.y_dot) +
                      matrix_gain_times(f.Q0, f.q_v, +1, f.y));
  };
  BOOST_TEST(!check_form(unequal).agrees);
}

BOOST_AUTO_TEST_CASE(errata_table_covers_every_numbered_formula_of_sections_1_2_5) {
  const std::vector<ErrataRow> rows = errata_table();
  std::map<std::string, std::vector<const ErrataRow*>> by_eq;
  for (const ErrataRow& r : rows) {
    BOOST_TEST((r.status == "agrees" || r.status == "differs" || r.status == "not self-contained"));
    by_eq[r.equation].push_back(&r);
    if (r.source == "lemma") BOOST_TEST(r.status == "agrees", r.equation << " " << r.checked);
    if (r.status == "differs") BOOST_TEST(!r.difference.empty(), r.equation);
  }
  for (const std::string& eq : paper_formulas()) BOOST_TEST(by_eq.count(eq) == 1u, eq << " has no row");
  BOOST_TEST(paper_formulas().size() == 16u + 28u + 16u);
  auto status_of = [&](const std::string& eq, const std::string& source) {
    for (const ErrataRow* r : by_eq[eq])
      if (r->source == source) return r->status;
    return std::string("none");
  };
  BOOST_TEST(status_of("(1.8)", "sec. 1") == "differs");
  BOOST_TEST(status_of("(2.1)", "law_2_1_2_5") == "not self-contained");
  BOOST_TEST(status_of("(2.15)", "law_2_17") == "differs");
  BOOST_TEST(status_of("(2.16)", "law_2_22_2_23") == "differs");
  BOOST_TEST(status_of("(2.10)", "lemma") == "agrees");
  BOOST_TEST(leading_equation("(2.11), right of the =") == "(2.11)");
}
