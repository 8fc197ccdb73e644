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
//   etalon baselines  [--json FILE]                                   the classical baselines
//   etalon report     DIR [--law ID]... [--scenario F|DIR]... [--campaign F]... [--campaign-runs N] [--sweeps]
//                     [--duration S] [--errata-json FILE]                   HTML page with plots
//   etalon trace      [--json FILE] [--markdown FILE] [--check] [--root DIR]  equation -> code, kernel, tests
//   etalon bench      [--json FILE] [--min-time S] [--accuracy A]...  benchmarks (bench/)
//   every verb: [--quiet | --verbose]   progress on stderr when it is a terminal (app/cli/progress.hpp)
#include "app/cli/exit_status.hpp"
#include "app/cli/progress.hpp"
#include "app/verbs/bench_command.hpp"
#include "app/verbs/case_commands.hpp"
#include "app/verbs/crosscheck_command.hpp"
#include "app/verbs/design_command.hpp"
#include "app/verbs/errata_command.hpp"
#include "app/verbs/generate_command.hpp"
#include "app/verbs/montecarlo_command.hpp"
#include "app/verbs/program_equations_command.hpp"
#include "app/verbs/report_command.hpp"
#include "app/verbs/roots_command.hpp"
#include "app/verbs/baselines_command.hpp"
#include "app/verbs/trace_command.hpp"
#include "app/verbs/verify_command.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>

namespace {
using namespace etalon;
using app::kInternalError;
using app::Verbosity;
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"etalon: proved, generated and cross-validated reference-form attitude control"};
  app.require_subcommand(1);
  // Progress on a terminal (stderr), for every verb: before or after the verb (fallthrough).
  bool quiet = false, verbose = false;
  auto* quiet_flag = app.add_flag("--quiet", quiet, "no progress or log lines on stderr (errors still)");
  app.add_flag("--verbose", verbose, "a log line per step on stderr, terminal or not")->excludes(quiet_flag);
  app.fallthrough();

  const std::string root = ETALON_SOURCE_DIR;   // generate, report --sweeps, trace: this source tree
  etalon::app::VerifyOptions verify_options;   // etalon verify: the proofs
  CLI::App* verify = etalon::app::add_verify_command(app, verify_options);
  etalon::app::ErrataOptions errata_options;   // etalon errata: printed formulas vs derivation
  CLI::App* errata = etalon::app::add_errata_command(app, errata_options);
  etalon::app::ProgramEquationsOptions program_equations_options;   // sec. 4 against (4.1)
  CLI::App* program_equations = etalon::app::add_program_equations_command(app, program_equations_options);
  etalon::app::GenerateOptions generate_options;   // etalon generate: generated/
  generate_options.root = root;
  CLI::App* generate = etalon::app::add_generate_command(app, generate_options);
  etalon::app::CrosscheckOptions crosscheck_options;   // etalon crosscheck: Simbody vs exact transients
  CLI::App* crosscheck = etalon::app::add_crosscheck_command(app, crosscheck_options);
  etalon::app::add_simulate_command(app);  // etalon simulate SCENARIO: runtime closed loop

  etalon::app::add_montecarlo_command(app);  // etalon montecarlo CAMPAIGN: dispersed runs
  etalon::app::add_design_command(app);  // etalon design: gains from specifications
  etalon::app::add_roots_command(app);   // etalon roots: quaternion gains p, q of (1.3)
  etalon::app::add_baselines_command(app);  // etalon baselines: the registered classical baselines
  etalon::app::ReportCommandOptions report_options;  // etalon report DIR: the HTML page (gnuplot)
  report_options.report.source_root = root;          // the matrix, --sweeps: this source tree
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
    if (*verify) return etalon::app::run_verify(verify_options, verbosity);
    if (*errata) return etalon::app::run_errata(errata_options);
    if (*program_equations) return etalon::app::run_program_equations(program_equations_options);
    if (*generate) return etalon::app::run_generate(generate_options);
    if (*crosscheck) return etalon::app::run_crosscheck(crosscheck_options, verbosity);
    if (*report) return etalon::app::run_report(report_options, verbosity);
    if (*trace) return etalon::app::run_trace(trace_options);
#ifdef ETALON_HAVE_BENCH
    if (*bench) return etalon::app::run_bench(bench_options, verbosity);
#endif
  } catch (const std::invalid_argument& e) {   // the caller's mistake, naming the value
    std::fprintf(stderr, "etalon: %s\n", e.what());
    return app::kBadInput;
  } catch (const std::exception& e) {          // anything else is etalon's own failure
    std::fprintf(stderr, "etalon: internal error: %s\n", etalon::terminal_text(e.what(), 400).c_str());
    return kInternalError;
  }
  return 0;
}
