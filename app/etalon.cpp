// etalon: derive, prove and generate Chelnokov's reference-form attitude laws, and cross-check the
// generated code on Simbody.
//   etalon verify     [--law ID] [--witness-points N] [--json FILE]   proofs + derivation/errata
//   etalon errata     [--json FILE] [--latex FILE] [--markdown FILE] [--check]  printed formulas vs derivation
//   etalon program-equations [--json FILE]                            sec. 4 formulas vs (4.1)
//   etalon generate   [--check] [--root DIR]                          write / check generated/
//   etalon crosscheck [--law ID]... [--json FILE] [--csv DIR] [--duration S]  Simbody vs exact transient
//   etalon crosscheck SCENARIO [--json FILE] [--csv DIR] [--duration S]     a scenario file's case
//   etalon simulate   SCENARIO [--csv FILE] [--json FILE] [--duration S]    runtime closed loop
//   etalon montecarlo CAMPAIGN [--runs N] [--seed S] [--threads T] [--json F] [--csv F] [--replay K] [--dry-run]
//   etalon roots      --p P0,P1,P2,P3 --q Q0,Q1,Q2,Q3 [--json FILE]    quaternion roots, stability
//   etalon design     (--zeta Z --wn W | --settling T ... | --max-* ...)  gains from specifications
#include "app/verbs/case_commands.hpp"
//   etalon report     DIR [--law ID]... [--scenario F|DIR]... [--campaign F]... [--campaign-runs N] [--sweeps]
//                     [--duration S] [--errata-json FILE]                   HTML page with plots
//   etalon trace      [--json FILE] [--markdown FILE] [--check] [--root DIR]  equation -> code, kernel, tests
//   etalon bench      [--json FILE] [--min-time S] [--accuracy A]...  benchmarks (bench/)
//   every verb: [--quiet | --verbose]   progress on stderr when it is a terminal (app/cli/progress.hpp)
#include "app/verbs/bench_command.hpp"
#include "app/cli/cli_checks.hpp"
#include "app/verbs/design_command.hpp"
#include "app/verbs/errata_document.hpp"
#include "app/verbs/trace_command.hpp"
#include "app/cli/exit_status.hpp"
#include "app/verbs/montecarlo_command.hpp"
#include "app/cli/output_files.hpp"
#include "app/scenario/scenario_envelope.hpp"
#include "app/cli/terminal_text.hpp"
#include "app/cli/progress.hpp"
#include "app/report/report_command.hpp"
#include "app/verbs/roots_command.hpp"
#include "symbolic/characteristic_polynomial.hpp"
#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/codegen.hpp"
#include "symbolic/errata.hpp"
#include "symbolic/errata_table.hpp"
#include "symbolic/program_equations.hpp"
#include "symbolic/special_case.hpp"
#include "verify/crosscheck.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace {
using namespace etalon;
using app::kInternalError;
using app::Progress;
using app::Verbosity;
using nlohmann::json;

// A verb's --json output: checked before the verb's work (output_files.hpp), written after it.
struct JsonOutput {
  app::OutputFiles files;
  std::string temporary;
  JsonOutput(const CLI::Option* option, const std::string& path) {
    if (option->count()) temporary = files.add("--json", path);
  }
  void write(const json& j) {   // commits the set: the JSON and any other output declared in it
    if (!temporary.empty()) app::write_json_file(temporary, j);
    files.commit();
  }
};

std::vector<const symbolic::Law*> selected_laws(const std::string& law) {
  if (law.empty()) return symbolic::law_catalogue();
  return {&symbolic::find_law(law)};
}

int run_verify(const std::string& law, int witness_points, JsonOutput& json_out,
               Verbosity verbosity) {
  const auto verify_start = std::chrono::steady_clock::now();
  std::size_t steps = 0;   // each law's proof, then each special case (2.10)
  for (const symbolic::Law* l : selected_laws(law)) steps += l->special_case_of().empty() ? 1 : 2;
  Progress progress("verify", steps, verbosity);
  json laws = json::array();
  bool ok = true;
  std::printf("%-14s %-14s %-6s %-11s %-7s %-8s %-11s %-9s %-10s %s\n", "law", "equations", "form", "gains",
              "L1", "anchors", "algebraic", "witness", "derivation", "seconds");
  for (const symbolic::Law* l : selected_laws(law)) {
    progress.begin(l->id() + std::string(" ") + l->equations());
    const auto start = std::chrono::steady_clock::now();
    const symbolic::ProofReport r = symbolic::prove_closed_loop(*l, {}, witness_points);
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
  for (const symbolic::Law* l : selected_laws(law)) {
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

int run_errata(JsonOutput& json_out, const app::ErrataDocuments& docs) {
  if (docs.check && docs.latex.empty() && docs.markdown.empty())
    throw std::invalid_argument("errata --check: name the documents to check (--latex FILE, --markdown FILE)");
  const std::vector<app::ErrataDocument> documents = app::declare_errata_documents(docs, json_out.files);
  // The paper's errata for secs. 1, 2 and 5: one row per numbered formula and print.
  const std::vector<symbolic::ErrataRow> errata_rows = symbolic::errata_table();
  if (docs.check) return app::check_errata_documents(docs, errata_rows);
  json table = json::array();
  bool lemmas_hold = true;
  std::printf("%-8s %-19s %-14s %s\n", "formula", "status", "source", "part / difference / reading");
  for (const symbolic::ErrataRow& r : errata_rows) {
    if (r.source == "lemma" && r.status != "agrees") lemmas_hold = false;
    std::printf("%-8s %-19s %-14s %s\n", r.equation.c_str(), r.status.c_str(), r.source.c_str(),
                r.part.c_str());
    if (!r.difference.empty())
      std::printf("%-8s %-19s %-14s %s %s\n", "", "", "",
                  r.status == "differs" ? "printed - derived =" : "", r.difference.c_str());
    if (!r.corrected.empty()) std::printf("%-43s corrected: %s (agrees)\n", "", r.corrected.c_str());
    if (!r.reading.empty()) std::printf("%-43s reading: %s\n", "", r.reading.c_str());
    table.push_back({{"equation", r.equation}, {"part", r.part}, {"source", r.source},
                     {"status", r.status}, {"difference", r.difference}, {"corrected", r.corrected},
                     {"reading", r.reading}, {"checked", r.checked}, {"printed", r.printed},
                     {"derived", r.derived}, {"corrected_form", r.corrected_form}});
  }
  // Sec. 3 identities the transient formulas rest on, checked by expansion.
  json identities = json::array();
  const symbolic::CharacteristicSymbols sym;
  const GiNaC::matrix m_printed = symbolic::printed_matrix_1_13(sym.p);
  const GiNaC::matrix m_product = symbolic::left_product_matrix(sym.p);
  bool m_agrees = true;
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j) m_agrees = m_agrees && (m_printed(i, j) - m_product(i, j)).is_zero();
  const auto square = symbolic::prove_characteristic_square(sym, symbolic::printed_quartic(sym.p, sym.q, sym.s));
  const std::pair<std::string, bool> rows[] = {
      {"(1.13) m(x) as printed = the matrix of x∘y", m_agrees},
      {"sec. 3.2 det(s^2 E + s m(p) + m(q)) = [printed quartic]^2, p∘p read as p∘p̄ (bar lost)",
       square.proved}};
  for (const auto& [what, holds] : rows) {
    std::printf("%-8s %s\n", holds ? "holds" : "FAILS", what.c_str());
    identities.push_back({{"identity", what}, {"holds", holds}});
  }
  app::write_errata_documents(documents, errata_rows);
  json_out.write({{"table", table}, {"identities", identities}});
  for (const app::ErrataDocument& d : documents) std::printf("errata: wrote %s\n", d.path.c_str());
  // An erratum is a finding; a failing lemma or identity is a failure.
  return square.proved && m_agrees && lemmas_hold ? 0 : 1;
}

// Sec. 4: the program-motion formulas against (4.1); rows for the errata table.
int run_program_equations(JsonOutput& json_out) {
  json rows = json::array();
  bool ok = true;
  std::printf("%-22s %-18s %-8s %s\n", "equation", "part", "status", "checked");
  for (const auto& r : symbolic::check_program_equations()) {
    ok = ok && r.agrees();
    std::printf("%-22s %-18s %-8s %s%s\n", r.equation.c_str(), r.part.c_str(), r.status.c_str(), r.checked.c_str(),
                r.agrees() ? "" : ("; printed - derived = " + r.difference).c_str());
    rows.push_back({{"equation", r.equation}, {"part", r.part}, {"status", r.status},
                    {"difference", r.difference}, {"reading", r.reading}, {"checked", r.checked}});
  }
  json_out.write({{"program_equations", rows}});
  std::printf("program-equations: %s\n", ok ? "every printed formula agrees" : "a printed formula differs");
  return ok ? 0 : 1;
}

int run_generate(bool check, const std::string& root) {
  if (!std::filesystem::is_directory(root + "/generated"))
    throw std::invalid_argument("--root '" + app::terminal_text(root, app::kEchoPathChars) + "' has no generated/ directory");
  if (check) {
    const auto stale = symbolic::stale_files(root);
    for (const auto& f : stale)
      std::fprintf(stderr, "generate --check: %s is stale (run `etalon generate`)\n", f.c_str());
    if (stale.empty()) std::printf("generate --check: generated/ is up to date\n");
    return stale.empty() ? 0 : 1;
  }
  for (const auto& f : symbolic::write_all(root)) std::printf("wrote %s\n", f.c_str());
  for (const auto& f : symbolic::generate_all())
    if (f.operations > 0) std::printf("%s: %d operations\n", f.path.c_str(), f.operations);
  return 0;
}

// The built-in cases' work before they run (scenario_envelope.hpp): --duration beyond the budget
// is refused naming it.
void require_builtin_budget(const CrosscheckScenario& scenario) {
  const auto program = program_motion(scenario);
  const double program_rate = app::program_peak_rate(*program, scenario.duration) +
                              std::max(std::abs(scenario.theta1.frequency), std::abs(scenario.theta2.frequency));
  const double body = (program->at(0).omega_z + scenario.initial_rate_error).norm();
  for (const CrosscheckCase& c : scenario.cases) {
    const double fastest = app::reference_rate(c.law, c.gains) + body + program_rate;
    app::require_within_budget(
        app::estimate_work(scenario.duration, scenario.output_interval, 0, fastest), scenario.duration, fastest,
        "--duration", "--duration", "--duration", [&](const std::string& key, const std::string& what) {
          throw std::invalid_argument("crosscheck " + std::string(c.law.id()) + " " + c.regime + ": option " + key +
                                      " " + what);
        });
  }
}

int run_crosscheck(const std::vector<std::string>& laws, const std::string& json_path, bool has_json,
                   const std::string& csv_dir, bool has_csv, double duration, Verbosity verbosity) {
  CrosscheckScenario scenario = default_scenario();
  if (duration > 0) scenario.duration = duration;
  scenario.cases = cases_of(scenario, laws);   // --law: an unknown law is std::invalid_argument (exit 2)
  require_builtin_budget(scenario);
  app::OutputFiles out;
  const std::string json_file = has_json ? out.add("--json", json_path) : "";
  std::vector<std::string> csv_files;
  if (has_csv) {
    out.directory("--csv", csv_dir);
    for (const auto& c : scenario.cases)
      csv_files.push_back(out.add("--csv", csv_dir + "/" + c.law.id() + "_" + c.regime + ".csv"));
  }
  json cases = json::array();
  bool ok = true;
  std::printf("%-16s %-14s %-12s %-9s %-14s %-8s %s\n", "law", "equations", "regime", "error_deg",
              "max_mu_error", "steps", "wall_s");
  Progress progress("crosscheck", scenario.cases.size(), verbosity);
  for (const auto& c : scenario.cases) {
    progress.begin(std::string(c.law.id()) + " " + c.regime);
    const CrosscheckResult r = run_crosscheck_case(scenario, c);
    ok = ok && r.passed();
    char detail[160];
    std::snprintf(detail, sizeof detail, "max |mu - mu_exact| %.3e, %ld steps, %s", r.max_mu_error,
                  r.steps, r.passed() ? "within tolerance" : "EXCEEDS TOLERANCE");
    progress.end(detail);
    std::printf("%-16s %-14s %-12s %-9.1f %-14.3e %-8ld %.2f %s\n", r.law.c_str(), r.equations.c_str(),
                r.regime.c_str(), r.initial_error_deg, r.max_mu_error, r.steps, r.wall_s,
                r.passed() ? "" : "EXCEEDS TOLERANCE");
    json row = {{"law", r.law}, {"equations", r.equations}, {"reference_form", r.reference_form},
                {"regime", r.regime}, {"initial_error_deg", r.initial_error_deg},
                {"max_mu_error", r.max_mu_error},
                {"duration_s", r.simulated_s},   // simulated seconds
                {"wall_s", r.wall_s}, {"steps", r.steps}, {"tolerance", r.tolerance},
                {"gain_structure", r.gain_structure}, {"gains", r.gain_values},
                {"integrator", r.integrator}};
    if (r.gain_structure == "scalar") row["p0"] = r.gain_values.at(0), row["q0"] = r.gain_values.at(1);
    cases.push_back(row);
    if (has_csv) write_csv(r, csv_files[cases.size() - 1]);
  }
  if (has_json) app::write_json_file(json_file, {{"cases", cases}});
  out.commit();
  std::printf("crosscheck: %s (tolerance %.1e on max |mu_sim - mu_exact| over %.0f s)\n",
              ok ? "every case within tolerance" : "FAILED", scenario.mu_tolerance, scenario.duration);
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"etalon: proved, generated and cross-validated reference-form attitude control"};
  app.require_subcommand(1);
  // Progress on a terminal (stderr), for every verb: before or after the verb (fallthrough).
  bool quiet = false, verbose = false;
  auto* quiet_flag = app.add_flag("--quiet", quiet, "no progress or log lines on stderr (errors still)");
  app.add_flag("--verbose", verbose, "a log line per step on stderr, terminal or not")->excludes(quiet_flag);
  app.fallthrough();

  std::string law, json_path, csv_dir, root = ETALON_SOURCE_DIR;
  int witness_points = 16;
  bool check = false;
  double duration = 0;

  auto* verify = app.add_subcommand("verify", "derive and prove every law's closed loop");
  verify->add_option("--law", law, "one law, by id (law_5_7_5_12) or equations ((5.7)-(5.12))");
  verify->add_option("--witness-points", witness_points, "exact rational witness points per law")
      ->check(CLI::Range(1, 100000));
  auto* verify_json = verify->add_option("--json", json_path, "write the report as JSON");

  auto* errata = app.add_subcommand("errata", "compare the printed formulas with the derivation");
  auto* errata_json = errata->add_option("--json", json_path, "write the report as JSON");
  app::ErrataDocuments errata_docs;
  errata->add_option("--latex", errata_docs.latex, "write the table as a standalone LaTeX document");
  errata->add_option("--markdown", errata_docs.markdown, "write the table as Markdown (GitHub math)");
  errata->add_flag("--check", errata_docs.check, "only compare the named documents; exit 1 naming each stale one")
      ->excludes(errata_json);

  auto* program_equations =
      app.add_subcommand("program-equations", "check the program-motion formulas of sec. 4 against (4.1)");
  auto* program_equations_json = program_equations->add_option("--json", json_path, "write the rows as JSON");

  auto* generate = app.add_subcommand("generate", "write generated/ from the laws");
  generate->add_flag("--check", check, "only compare; exit 1 naming each stale file");
  generate->add_option("--root", root, "repository root holding generated/");

  auto* crosscheck = app.add_subcommand("crosscheck", "close the loop on Simbody, compare with exact transients");
  std::vector<std::string> crosscheck_laws;
  crosscheck->add_option("--law", crosscheck_laws,
                         "only this law's cases, by id or equations (repeatable; default every law)");
  auto* crosscheck_json = crosscheck->add_option("--json", json_path, "write the summary as JSON");
  auto* crosscheck_csv = crosscheck->add_option("--csv", csv_dir, "write one CSV per case into this directory");
  crosscheck->add_option("--duration", duration, "simulated seconds per case (default 300)")
      ->check(app::duration_check());
  std::string crosscheck_scenario;  // a scenario file's case instead of the built-in ones
  crosscheck->add_option("scenario", crosscheck_scenario, "scenario file (docs/scenario.md)");
  etalon::app::add_simulate_command(app);  // etalon simulate SCENARIO: runtime closed loop

  etalon::app::add_montecarlo_command(app);  // etalon montecarlo CAMPAIGN: dispersed runs
  etalon::app::add_design_command(app);  // etalon design: gains from specifications
  etalon::app::add_roots_command(app);   // etalon roots: quaternion gains p, q of (1.3)
  etalon::app::ReportOptions report_options;  // etalon report DIR: the HTML page (gnuplot)
  report_options.source_root = root;          // --sweeps: the examples of this source tree
  CLI::App* report = etalon::app::add_report_command(app, report_options);
  etalon::app::TraceOptions trace_options;   // etalon trace: the traceability matrix
  trace_options.root = root;
  CLI::App* trace = etalon::app::add_trace_command(app, trace_options);
#ifdef ETALON_HAVE_BENCH
  etalon::app::BenchOptions bench_options;  // etalon bench: figures and ratios (bench/)
  CLI::App* bench = etalon::app::add_bench_command(app, bench_options);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {   // a verb's own status (design, roots, simulate)
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {     // --help: 0; a usage error: CLI11's message, exit 2
    const int status = app.exit(e);
    return status == 0 ? 0 : app::kBadInput;
  }
  try {
    const Verbosity verbosity = app::verbosity_from(quiet, verbose);
    if (*verify) {
      JsonOutput out(verify_json, json_path);
      return run_verify(law, witness_points, out, verbosity);
    }
    if (*errata) {
      JsonOutput out(errata_json, json_path);
      return run_errata(out, errata_docs);
    }
    if (*program_equations) {
      JsonOutput out(program_equations_json, json_path);
      return run_program_equations(out);
    }
    if (*generate) return run_generate(check, root);
    if (*crosscheck && !crosscheck_scenario.empty()) {
      if (!crosscheck_laws.empty())
        throw std::invalid_argument("crosscheck: --law selects built-in cases; a scenario file names its own law");
      return etalon::app::crosscheck_case(crosscheck_scenario, json_path, crosscheck_json->count() > 0, csv_dir,
                                          crosscheck_csv->count() > 0, duration);
    }
    if (*report) return etalon::app::run_report(report_options, verbosity);
    if (*trace) return etalon::app::run_trace(trace_options);
#ifdef ETALON_HAVE_BENCH
    if (*bench) return etalon::app::run_bench(bench_options, verbosity);
#endif
    if (*crosscheck)
      return run_crosscheck(crosscheck_laws, json_path, crosscheck_json->count() > 0, csv_dir,
                            crosscheck_csv->count() > 0, duration, verbosity);
  } catch (const std::invalid_argument& e) {   // the caller's mistake, naming the value
    std::fprintf(stderr, "etalon: %s\n", e.what());
    return app::kBadInput;
  } catch (const std::exception& e) {          // anything else is etalon's own failure
    std::fprintf(stderr, "etalon: internal error: %s\n", app::terminal_text(e.what(), 400).c_str());
    return kInternalError;
  }
  return 0;
}
