#include "app/verbs/verify_command.hpp"

#include "app/cli/json_output.hpp"
#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/errata.hpp"
#include "symbolic/special_case.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace etalon::app {
namespace {
using nlohmann::json;

std::vector<const symbolic::Law*> selected_laws(const std::string& law) {
  if (law.empty()) return symbolic::law_catalogue();
  return {&symbolic::find_law(law)};
}

}  // namespace

CLI::App* add_verify_command(CLI::App& app, VerifyOptions& o) {
  CLI::App* verify = app.add_subcommand("verify", "derive and prove every law's closed loop");
  verify->add_option("--law", o.law, "one law, by id (law_5_7_5_12) or equations ((5.7)-(5.12))");
  verify->add_option("--witness-points", o.witness_points, "exact rational witness points per law")
      ->check(CLI::Range(1, 100000));
  o.json_option = verify->add_option("--json", o.json, "write the report as JSON");
  return verify;
}

int run_verify(const VerifyOptions& o, Verbosity verbosity) {
  JsonOutput json_out(o.json_option, o.json);
  const auto verify_start = std::chrono::steady_clock::now();
  std::size_t steps = 0;   // each law's proof, then each special case (2.10)
  for (const symbolic::Law* l : selected_laws(o.law)) steps += l->special_case_of().empty() ? 1 : 2;
  Progress progress("verify", steps, verbosity);
  json laws = json::array();
  bool ok = true;
  std::printf("%-14s %-14s %-6s %-11s %-7s %-8s %-11s %-9s %-10s %s\n", "law", "equations", "form", "gains",
              "L1", "anchors", "algebraic", "witness", "derivation", "seconds");
  for (const symbolic::Law* l : selected_laws(o.law)) {
    progress.begin(l->id() + std::string(" ") + l->equations());
    const auto start = std::chrono::steady_clock::now();
    const symbolic::ProofReport r = symbolic::prove_closed_loop(*l, {}, o.witness_points);
    bool agrees = true;
    // The law's own steps against the derivation; its other prints are errata findings.
    for (const auto& e : symbolic::compare_with_derivation(*l, {}, false)) agrees = agrees && e.agrees;
    const double seconds =   // proof and derivation together
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ok = ok && r.proved() && agrees;   // proved() includes (L1)
    progress.end(std::string(r.proved() ? "proved" : "NOT proved") + ", witness " +
                 std::to_string(r.witness_points - r.witness_nonzero) + "/" +
                 std::to_string(r.witness_points) + ", derivation " + (agrees ? "= printed" : "differs"));
    std::printf("%-14s %-14s %-6s %-11s %-7s %-8s %-11s %3d/%-5d %-10s %.2f\n", r.law_id.c_str(),
                r.equations.c_str(), r.reference_form.c_str(),
                symbolic::to_string(l->shape().gains).c_str(), r.euler_gives_eps ? "holds" : "FAILS",
                r.anchors_hold() ? "hold" : "FAIL",
                r.residual_reduces_to_zero ? "zero" : "NONZERO", r.witness_points - r.witness_nonzero,
                r.witness_points, agrees ? "= printed" : "differs", seconds);
    json lemmas = json::array();
    for (const auto& m : r.lemmas) lemmas.push_back({{"lemma", m.name}, {"variant", m.variant}, {"holds", m.holds}});
    const symbolic::LawShape shape = l->shape();
    laws.push_back({{"id", r.law_id},
                    {"equations", r.equations},
                    {"reference_form", r.reference_form},
                    {"error_variable", symbolic::to_string(shape.variable)},
                    {"gain_structure", symbolic::to_string(shape.gains)},
                    {"states", symbolic::to_string(shape.states())},
                    {"lemmas", lemmas},
                    {"proved", r.proved()},
                    {"witness_points", r.witness_points},
                    {"witness_nonzero", r.witness_nonzero},
                    {"euler_gives_eps", r.euler_gives_eps},
                    {"anchors_hold", r.anchors_hold()},
                    {"coordinates_round_trip", r.coordinates_round_trip},
                    {"nonzero_components", r.nonzero_components},
                    {"derivation_equals_printed", agrees},
                    {"seconds", seconds}});
  }
  // (2.10): a selected scalar law that names its quaternion-gain law is that law at p_v = q_v = 0.
  json special = json::array();
  for (const symbolic::Law* l : selected_laws(o.law)) {
    if (l->special_case_of().empty()) continue;
    progress.begin("special case (2.10) " + std::string(l->equations()));
    const symbolic::SpecialCaseReport r = symbolic::prove_special_case(*l);
    ok = ok && r.holds;
    progress.end(r.holds ? "proved" : "FAILS");
    std::printf("special case (2.10): %s is %s at p_v = q_v = 0: %s (%.2f s)\n", r.equations.c_str(),
                r.general_equations.c_str(), r.holds ? "proved" : "FAILS", r.seconds);
    special.push_back({{"law", r.law_id}, {"general_law", r.general_id}, {"holds", r.holds},
                       {"differing", r.differing}, {"seconds", r.seconds}});
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - verify_start).count();
  json_out.write({{"laws", laws}, {"special_cases", special}, {"total_s", total}});
  std::printf("%s (%zu laws, %.1f s)\n", ok ? "verify: every law proved" : "verify: FAILED",
              laws.size(), total);
  return ok ? 0 : 1;
}

}  // namespace etalon::app
