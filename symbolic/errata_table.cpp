#include "symbolic/errata_table.hpp"

#include "symbolic/errata.hpp"
#include "symbolic/error_coordinates.hpp"
#include "symbolic/program_equations.hpp"
#include "symbolic/reference_form_equivalence.hpp"
#include "symbolic/special_case.hpp"

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace etalon::symbolic {
namespace {

std::pair<int, int> number_of(const std::string& equation) {
  const std::vector<int> n = equation_numbers(equation);
  return n.size() >= 2 ? std::make_pair(n[0], n[1]) : std::make_pair(99, 99);
}

// (L1) for `law`: its torque step in Euler's equations gives ω̇_X = ε_X. Returns the torque step's
// equation and whether it holds.
std::pair<std::string, bool> torque_gives_eps(const Law& law) {
  ControlledBody b(law.shape());
  Program prog;
  const LawOutputs out = law.build(b, prog);
  GiNaC::lst eps{out.eps_x[0], out.eps_x[1], out.eps_x[2]};
  Vec3 torque;
  for (int i = 0; i < 3; ++i) torque[i] = prog.flatten_except(out.torque[i], eps);
  const Vec3 w = b.angular_acceleration(torque);
  bool holds = true;
  for (int i = 0; i < 3; ++i) holds = holds && GiNaC::normal(w[i] - out.eps_x[i]).is_zero();
  return {prog.step("torque").equation, holds};
}

// (5.1)/(5.7): 2λ̇ = λ∘ω_X keeps ‖λ‖: d‖λ‖/dt = 0.
bool kinematics_keeps_norm() {
  const ControlledBody b({ErrorVariable::N_star, GainStructure::scalar});
  const VectorField field = closed_loop_field(b, Vec3{}, {0, 0});
  return GiNaC::expand(time_derivative(norm(b.lambda), field)).is_zero();
}

// (2.21) d‖N‖/dt = ω0 ‖N‖ for N = n/s with ṡ = −½ ω0 s (and (L2)); (2.28) s = ‖N‖^{-1/2}.
std::pair<bool, bool> norm_equations(ErrorVariable v) {
  const ControlledBody b({v, GainStructure::scalar});
  const ErrorCoordinates ec(b);
  const VectorField field = ec.field(Vec3{}, {-b.omega0 * b.s / 2, 0});
  const Quat N = ex(1) / b.s * ec.n();
  const bool eq_2_21 = vanishes_on(time_derivative(norm(N), field) - b.omega0 * norm(N), ec.constraints());
  const bool eq_2_28 = vanishes_on(norm(N) * b.s * b.s - 1, ec.constraints());
  return {eq_2_21, eq_2_28};
}

}  // namespace

std::string leading_equation(const std::string& label) {
  static const std::regex number(R"(\(\d+\.\d+\))");
  std::smatch m;
  return std::regex_search(label, m, number) ? m.str() : std::string();
}

std::vector<std::string> paper_formulas() {
  std::vector<std::string> out;
  for (const auto& [section, count] : std::vector<std::pair<int, int>>{{1, 16}, {2, 28}, {5, 16}})
    for (int i = 1; i <= count; ++i)
      out.push_back("(" + std::to_string(section) + "." + std::to_string(i) + ")");
  return out;
}

std::vector<ErrataRow> errata_table() {
  std::vector<ErrataRow> rows;
  std::map<std::string, std::vector<std::string>> laws_of_form;   // "(1.4)" -> law ids
  std::map<std::string, bool> form_agrees;

  for (const Law* law : law_catalogue()) {
    const std::vector<ErrataEntry> entries = compare_with_derivation(*law);
    const std::string form = law->reference_form().number();
    laws_of_form[form].push_back(law->id());
    if (!form_agrees.count(form)) form_agrees[form] = true;
    // The law's own steps, one row per equation they implement.
    std::map<std::string, ErrataRow> own;
    std::vector<std::string> order;
    for (const ErrataEntry& e : entries) {
      if (e.other_print) continue;
      if (!own.count(e.equation)) {
        order.push_back(e.equation);
        own[e.equation] = {e.equation, "", law->id(), "agrees", "", "", e.reading,
                           "derived from reference form " + form + " (law " + law->equations() + ")"};
      }
      ErrataRow& r = own[e.equation];
      r.part += (r.part.empty() ? "" : ", ") + e.quantity;
      r.printed += (r.printed.empty() || e.printed.empty() ? "" : "; ") + e.printed;
      r.derived += (r.derived.empty() || e.derived.empty() ? "" : "; ") + e.derived;
      if (!e.agrees) {
        r.status = "differs";
        r.difference += (r.difference.empty() ? "" : "; ") + e.quantity + ": " + e.difference;
        form_agrees[form] = false;
      }
    }
    for (const std::string& eq : order) rows.push_back(own[eq]);
    // Its other prints; a corrected formula that agrees is folded into the row it corrects.
    std::map<std::string, const ErrataEntry*> corrections;
    for (const ErrataEntry& e : entries)
      if (e.other_print && !e.corrects.empty() && e.agrees) corrections[e.corrects] = &e;
    for (const ErrataEntry& e : entries) {
      if (!e.other_print || (!e.corrects.empty() && e.agrees)) continue;
      const std::string eq = leading_equation(e.equation);
      std::string part = e.equation.substr(std::min(e.equation.size(), eq.size()));
      if (part.rfind(", ", 0) == 0) part = part.substr(2);
      ErrataRow r{eq, part, law->id(), e.status, e.difference, "", e.reading,
                  "against the derivation from " + form + " (law " + law->equations() + ")"};
      r.printed = e.printed;
      r.derived = e.derived;
      const auto c = corrections.find(e.equation);
      if (c != corrections.end()) r.corrected = c->second->equation, r.corrected_form = c->second->printed;
      rows.push_back(r);
    }
  }

  // (1.1)-(1.4): the forms themselves, as read; the derivation from each reproduces its laws.
  const std::map<std::string, std::string> form_readings = {
      {"(1.1)", "overdots restored: y'' + P0 y' + K(p_v) y' + Q0 y + K(q_v) y = 0"},
      {"(1.2)", "overdots restored: z'' + P0* z' - K(p_v*) z' + Q0* z - K(q_v*) z = 0"},
      {"(1.3)", "overdots restored: N'' + p o N' + q o (N - 1) = 0"},
      {"(1.4)", "overdots restored: N*'' + N*' o p* + (N* - 1) o q* = 0"}};
  for (const auto& [form, reading] : form_readings) {
    std::string ids;
    for (const auto& id : laws_of_form[form]) ids += (ids.empty() ? "" : ", ") + id;
    const bool ok = !laws_of_form[form].empty() && form_agrees[form];
    rows.push_back({form, form == "(1.2)" ? "z written y" : "", "sec. 1", ok ? "agrees" : "differs",
                    ok ? "" : "a law derived from it differs", "", reading,
                    "the control derived from it reproduces the printed laws " + ids, reference_form_text(form)});
  }
  // The equivalent forms of sec. 1.
  for (const FormCheck& c : section1_form_checks()) {
    const FormCheckResult r = check_form(c);
    rows.push_back({r.equation, "", "sec. 1", r.agrees ? "agrees" : "differs", r.difference,
                    r.correction_agrees ? r.correction : "", r.reading, "identity with " + r.claim,
                    r.printed, "", r.correction_agrees ? r.corrected_form : ""});
  }
  // The lemmas behind (2.5)-(2.9) and the regular laws' (2.21), (2.28).
  const ControlledBody delta({ErrorVariable::N, GainStructure::scalar});
  const ControlledBody Delta({ErrorVariable::N_star, GainStructure::scalar});
  auto lemmas_hold = [](const ControlledBody& b) {
    bool ok = true;
    for (const auto& l : prove_error_lemmas(b)) ok = ok && l.holds;
    return ok;
  };
  const bool l_delta = lemmas_hold(delta), l_Delta = lemmas_hold(Delta);
  auto verdict = [](bool ok) { return std::string(ok ? "agrees" : "differs"); };
  rows.push_back({"(2.5)", "", "lemma", verdict(l_delta), "", "", "",
                  "(L3): d(delta omega_xi)/dt = delta u_xi under (2.5), (2.7)"});
  rows.push_back({"(2.6)", "", "lemma", verdict(l_Delta), "", "", "",
                  "(L3): d(Delta omega_X)/dt = Delta u_X under (2.6), (2.8)"});
  for (const auto& [eq, ok] : std::vector<std::pair<std::string, bool>>{{"(5.2)", l_delta}, {"(5.8)", l_Delta}})
    rows.push_back({eq, "", "lemma", verdict(ok), "", "", "",
                    "the error variables of (L2), (L3): 2 nu' = delta omega_xi o nu, 2 nu*' = nu* o Delta omega_X"});
  std::set<std::string> torque_done;
  for (const Law* law : law_catalogue()) {
    const auto [eq, holds] = torque_gives_eps(*law);
    if (!torque_done.insert(eq).second) continue;
    rows.push_back({eq, "", "lemma", verdict(holds), "", "", "",
                    "(L1): the torque in Euler's equations with a full symbolic J gives omega_X' = eps_X"});
  }
  const bool kin = kinematics_keeps_norm();
  for (const char* eq : {"(5.1)", "(5.7)"})
    rows.push_back({eq, "", "lemma", verdict(kin), "", "", "2 lambda = ... read as 2 lambda' = lambda o omega_X",
                    "the kinematics keeps ||lambda|| = 1 (d||lambda||/dt = 0)"});
  const auto [n21, n28] = norm_equations(ErrorVariable::N);
  const auto [s21, s28] = norm_equations(ErrorVariable::N_star);
  rows.push_back({"(2.21)", "", "lemma", verdict(n21 && s21), "", "", "",
                  "d||N||/dt = omega0 ||N||, d||N*||/dt = omega0 ||N*|| for N = nu/s, N* = nu*/s with s' = -omega0 s/2"});
  rows.push_back({"(2.28)", "", "lemma", verdict(n28 && s28), "", "", "",
                  "s = ||N*||^(-1/2) for N* = nu*/s and the unit nu*"});
  // (2.10): the scalar laws are the quaternion-gain laws at p_v = q_v = 0.
  std::string which, failing;
  bool special_ok = true;
  for (const SpecialCaseReport& r : prove_special_cases()) {
    which += (which.empty() ? "" : ", ") + r.equations + " = " + r.general_equations;
    if (!r.holds) special_ok = false, failing += (failing.empty() ? "" : "; ") + r.equations;
  }
  rows.push_back({"(2.10)", "", "lemma", verdict(special_ok && !which.empty()), failing, "", "",
                  "special cases p_v = q_v = 0: " + which});

  // Sec. 4: the program motions' printed formulas ((4.2)-(4.5), the orbital frame).
  for (const ProgramEquationCheck& c : check_program_equations())
    rows.push_back({c.equation, c.part, "sec. 4", c.status, c.agrees() ? "" : c.difference, "", c.reading,
                    c.checked});

  std::stable_sort(rows.begin(), rows.end(), [](const ErrataRow& a, const ErrataRow& b) {
    return number_of(a.equation) < number_of(b.equation);
  });
  return rows;
}

}  // namespace etalon::symbolic
