// The errata's formulas themselves (ErrataEntry::printed, ::derived; ErrataRow::corrected_form):
// read back from their text and checked against the paper's formulas written out here, by hand,
// independently of the law files — (2.13)'s second line, the derived control of (5.7)-(5.12), the
// erratum of (2.16) — and a law altered by a dropped term shows the altered formula as printed.
#define BOOST_TEST_MODULE symbolic_errata_forms
#include <boost/test/unit_test.hpp>

#include "symbolic/errata.hpp"
#include "symbolic/errata_table.hpp"
#include "symbolic/latex_form.hpp"
#include "symbolic/reference_form_equivalence.hpp"

#include <ginac/ginac.h>
#include <ginac/parser.h>

#include <array>
#include <map>
#include <string>

using namespace etalon::symbolic;
using GiNaC::ex;
using GiNaC::symbol;

namespace {

// Symbols by name, shared by every formula a test reads.
struct Names {
  GiNaC::symtab table;
  ex operator()(const std::string& name) {
    if (!table.count(name)) table[name] = symbol(name);
    return table[name];
  }
};

// "[label] expr; [label] expr" -> label -> expression, over `names`.
std::map<std::string, ex> read_components(const std::string& text, Names& names) {
  std::map<std::string, ex> out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find(';', at), text.size());
    const std::string piece = text.substr(at, end - at);
    const std::size_t open = piece.find('['), close = piece.find(']');
    BOOST_REQUIRE(open != std::string::npos && close != std::string::npos);
    GiNaC::parser reader(names.table, false);
    out[piece.substr(open + 1, close - open - 1)] = reader(piece.substr(close + 1));
    names.table = reader.get_syms();
    at = end + 1;
  }
  return out;
}

const ErrataEntry& entry(const std::vector<ErrataEntry>& entries, const std::string& quantity,
                         const std::string& equation = "") {
  for (const ErrataEntry& e : entries)
    if (e.quantity == quantity && (equation.empty() || e.equation == equation)) return e;
  BOOST_FAIL("no entry " + quantity + " " + equation);
  return entries.front();
}

const ErrataRow& row(const std::vector<ErrataRow>& rows, const std::string& equation, const std::string& source,
                     const std::string& part = "") {
  for (const ErrataRow& r : rows)
    if (r.equation == equation && r.source == source && (part.empty() || r.part.rfind(part, 0) == 0)) return r;
  BOOST_FAIL("no errata row " + equation + " " + source);
  return rows.front();
}

bool same(const ex& a, const ex& b) { return GiNaC::normal(a - b).is_zero(); }

// (2.13), second line, component i (0..2): δε_X = −2 q0 ν0* ν*_v − [p0 + (ν0*)⁻¹ (ν*_v·δω_X)] δω_X
// − ω_X × δω_X, in the project's symbol names.
ex paper_2_13(int i, Names& n) {
  auto nu = [&](int k) { return n("nu_star_" + std::to_string(k)); };
  auto dw = [&](int k) { return n("delta_omega_" + std::to_string(k)); };
  auto w = [&](int k) { return n("omega" + std::to_string(k + 1)); };
  const ex along = (nu(1) * dw(0) + nu(2) * dw(1) + nu(3) * dw(2)) / nu(0);
  const int j = (i + 1) % 3, k = (i + 2) % 3;
  return -2 * n("q0") * nu(0) * nu(i + 1) - (n("p0") + along) * dw(i) - (w(j) * dw(k) - w(k) * dw(j));
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_printed_form_of_2_13_is_the_papers_second_line) {
  const std::vector<ErrataEntry> entries = compare_with_derivation(find_law("(2.13)"));
  Names n;
  for (int i = 0; i < 3; ++i) {
    const ErrataEntry& e = entry(entries, "stabilizing[" + std::to_string(i) + "]");
    BOOST_TEST(e.equation == "(2.13)");
    const auto printed = read_components(e.printed, n);
    BOOST_REQUIRE(printed.count("delta_eps_" + std::to_string(i)));
    BOOST_TEST(same(printed.at("delta_eps_" + std::to_string(i)), paper_2_13(i, n)));
  }
}

BOOST_AUTO_TEST_CASE(a_dropped_term_shows_in_the_printed_form_and_the_row_differs) {
  // (2.13) with the (ν0*)⁻¹ (ν*_v·δω_X) part of its rate gain dropped.
  const Mutation dropped{"rate_gain", "rate gain p0 alone",
                         [](const std::vector<ex>&, const Program&, const ControlledBody& b) {
                           return std::vector<ex>{b.p0};
                         }};
  const std::vector<ErrataEntry> entries = compare_with_derivation(find_law("(2.13)"), {dropped}, false);
  Names n;
  const ErrataEntry& e = entry(entries, "stabilizing[0]");
  BOOST_TEST(e.status == "differs");
  const ex printed = read_components(e.printed, n).at("delta_eps_0");
  BOOST_TEST(!same(printed, paper_2_13(0, n)));
  // What was dropped is exactly what the printed form lacks.
  const ex along = (n("nu_star_1") * n("delta_omega_0") + n("nu_star_2") * n("delta_omega_1") +
                    n("nu_star_3") * n("delta_omega_2")) / n("nu_star_0");
  BOOST_TEST(same(printed - along * n("delta_omega_0"), paper_2_13(0, n)));
}

BOOST_AUTO_TEST_CASE(the_derivations_form_of_5_7_5_12_is_its_control_u) {
  // In error coordinates n = ν*, d = Δω_X: Δu_X = −2 q0 s n_v − (p0 + ω0) d and
  // ω̇0 = 2 q0 (s n0 − 1) + ½(|d|² − ω0²) − p0 ω0, ṡ = −½ ω0 s ((5.9)-(5.10) less ω_X × Δω_X).
  const std::vector<ErrataEntry> entries = compare_with_derivation(find_law("(5.7)-(5.12)"));
  Names n;
  const ex s = n("s"), w0 = n("omega0"), p0 = n("p0"), q0 = n("q0");
  for (int i = 0; i < 3; ++i) {
    const auto derived = read_components(entry(entries, "stabilizing[" + std::to_string(i) + "]").derived, n);
    BOOST_REQUIRE(derived.count("Delta_u_" + std::to_string(i)));
    const ex nv = n("n" + std::to_string(i + 1)), d = n("d" + std::to_string(i + 1));
    BOOST_TEST(same(derived.at("Delta_u_" + std::to_string(i)), -2 * q0 * s * nv - (p0 + w0) * d));
  }
  const ex d2 = GiNaC::pow(n("d1"), 2) + GiNaC::pow(n("d2"), 2) + GiNaC::pow(n("d3"), 2);
  BOOST_TEST(same(read_components(entry(entries, "omega0_dot").derived, n).at("omega0_dot"),
                  2 * q0 * (s * n("n0") - 1) + (d2 - w0 * w0) / 2 - p0 * w0));
  BOOST_TEST(same(read_components(entry(entries, "s_dot").derived, n).at("s_dot"), -w0 * s / 2));
  // ε_X is (2.8) as printed: no derived form of its own.
  BOOST_TEST(entry(entries, "eps_x[0]").derived.empty());
}

BOOST_AUTO_TEST_CASE(the_erratum_of_2_16_is_its_missing_omega0_term) {
  // The row's printed and corrected forms, read back: they differ by −ω0 Δω_X in the vector part
  // and not at all in ω̇0 — the erratum, taken from the two formulas and not from the difference.
  const std::vector<ErrataRow> rows = errata_table();
  const ErrataRow& r = row(rows, "(2.16)", "law_2_22_2_23");
  BOOST_TEST(r.status == "differs");
  BOOST_REQUIRE(!r.corrected_form.empty());
  Names n;
  const auto printed = read_components(r.printed, n), corrected = read_components(r.corrected_form, n);
  BOOST_TEST(same(printed.at("omega0_dot"), corrected.at("omega0_dot")));
  for (int i = 0; i < 3; ++i) {
    const std::string label = "Delta_eps_" + std::to_string(i);
    BOOST_TEST(same(corrected.at(label) - printed.at(label), -n("omega0") * n("Delta_omega_" + std::to_string(i))));
  }
  // (2.13)'s first line as printed has −ω_X × Δω_X where the corrected one has −ω_X × δω_X.
  const ErrataRow& first = row(rows, "(2.13)", "law_2_13", "left of the = (omega_X x Delta");
  BOOST_TEST(first.status == "differs");
  const auto first_printed = read_components(first.printed, n), first_corrected = read_components(first.corrected_form, n);
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    auto w = [&](int m) { return n("omega" + std::to_string(m + 1)); };
    auto cross_i = [&](const std::string& stem) {
      return w(j) * n(stem + std::to_string(k)) - w(k) * n(stem + std::to_string(j));
    };
    const std::string label = "delta_eps_" + std::to_string(i);
    BOOST_TEST(same(first_printed.at(label) - first_corrected.at(label),
                    -cross_i("Delta_omega_") + cross_i("delta_omega_")));
  }
  // Sec. 1 rows carry the printed left-hand side; an agreeing law row has its derived form.
  BOOST_TEST(!row(rows, "(1.8)", "sec. 1").printed.empty());
  BOOST_TEST(!row(rows, "(1.8)", "sec. 1").corrected_form.empty());
  BOOST_TEST(!row(rows, "(2.13)", "law_2_13", "stabilizing").derived.empty());
}

BOOST_AUTO_TEST_CASE(named_components_lead_with_their_symbol) {
  const auto parts = latex_components("[delta_eps_0] q0; [s_dot] -1/2*s*omega0; [omega0_dot] q0", ErrorFrame::delta);
  BOOST_REQUIRE(parts.has_value());
  BOOST_TEST(parts->at(0).lead == "\\delta\\varepsilon_{X1} = ");
  BOOST_TEST(parts->at(1).lead == "\\dot{s} = ");
  BOOST_TEST(parts->at(2).lead == "\\dot{\\omega}_{0} = ");
  BOOST_TEST(latex_components("[1] q0")->at(0).lead == "[1]\\;");
  // A label is a name, never TeX: one that is not a name is no formula.
  BOOST_TEST(!latex_components("[\\input{x}] q0").has_value());
}

BOOST_AUTO_TEST_CASE(the_printed_form_of_1_3_is_the_papers_left_hand_side) {
  // (1.3) N'' + p∘N' + q∘(N − 1) = 0 in μ = N − 1, with the Hamilton product written out here:
  // (a∘b)0 = a0 b0 − a_v·b_v, (a∘b)_v = a0 b_v + b0 a_v + a_v × b_v.
  Names n;
  auto q4 = [&](const std::string& stem) {
    std::array<ex, 4> v;
    for (int i = 0; i < 4; ++i) v[i] = n(stem + std::to_string(i));
    return v;
  };
  auto product = [](const std::array<ex, 4>& a, const std::array<ex, 4>& b) {
    std::array<ex, 4> r;
    r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    for (int i = 1; i <= 3; ++i) {
      const int j = i % 3 + 1, k = (i + 1) % 3 + 1;
      r[i] = a[0] * b[i] + b[0] * a[i] + a[j] * b[k] - a[k] * b[j];
    }
    return r;
  };
  const auto mu = q4("mu"), mu_dot = q4("mu_dot"), mu_ddot = q4("mu_ddot"), p = q4("p"), q = q4("q");
  const auto pn = product(p, mu_dot), qn = product(q, mu);
  const std::vector<ErrataRow> rows = errata_table();
  const auto printed = read_components(row(rows, "(1.3)", "sec. 1").printed, n);
  for (int i = 0; i < 4; ++i) BOOST_TEST(same(printed.at(std::to_string(i)), mu_ddot[i] + pn[i] + qn[i]));
  BOOST_CHECK_THROW(reference_form_text("(1.5)"), std::invalid_argument);
}
