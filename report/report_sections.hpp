#pragma once
// The sections of `etalon report`'s page (report_command.hpp), one file each, in the page's order:
//   section_proofs.cpp         the proof table
//   section_laws.cpp           one section per law: its proof, its prints, its cross-check figures
//   section_errata.cpp         the errata rows (computed or from --errata-json) and their table
//   section_traceability.cpp   the traceability matrix of the source tree
//   section_crosscheck.cpp     the built-in cases on Simbody, their table and figures
//   section_examples.cpp       the --scenario files: the paper's laws' examples and the baselines'
//   section_campaigns.cpp      the --campaign files: summaries, side by side, four figures each
//   section_sweeps.cpp         --sweeps: the loop as flight has it, its runs and predictions
//   section_sweeps_page.cpp    ... and its HTML
// A section's runs write their data files into the report's directory and append their figures to
// the one gnuplot script; its HTML is appended to the page (a section with a verdict returns
// whether everything in it passed). trajectory_plot.cpp: the figure of a run that the cross-check
// and the examples share.
#include "etalon/runtime/campaign/campaign_file.hpp"
#include "etalon/runtime/scenario/case_scenario.hpp"
#include "verify/engine_agreement.hpp"
#include "verify/scenario_crosscheck.hpp"
#include "report/baseline_examples.hpp"
#include "report/campaign_comparison.hpp"
#include "report/gnuplot.hpp"
#include "report/math_render.hpp"
#include "report/page_text.hpp"
#include "report/progress.hpp"
#include "etalon/runtime/campaign/campaign_runner.hpp"
#include "etalon/runtime/campaign/campaign_summary.hpp"
#include "etalon/runtime/design/first_order_deviation.hpp"
#include "etalon/runtime/design/transient_peaks.hpp"
#include "etalon/runtime/flight/controller_divergence.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/errata.hpp"
#include "symbolic/errata_table.hpp"
#include "symbolic/law.hpp"
#include "verify/crosscheck.hpp"

#include "etalon/runtime/scenario/echoed_text.hpp"
#include "etalon/runtime/scenario/input_files.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Geometry>
#include <ostream>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <tuple>

namespace etalon::report {

// Generated text in the gnuplot script (report/gnuplot.hpp refuses anything else).
inline std::string gp(const std::string& s) { return gnuplot_literal(s); }

// --- trajectory_plot.cpp ---
// One simulated trajectory as the plots read it: body state, torque, μ and the exact μ(t).
struct TraceRow {
  double t;
  Eigen::Quaterniond lambda;
  Eigen::Vector3d omega_x, torque;
  Eigen::Vector4d mu, exact_mu;
};
using Trace = std::vector<TraceRow>;

Trace trace_of(const CrosscheckResult& r);
Trace trace_of(const FlownRun& r);
// The plotted columns: t, φ (deg), |rate error|, U_X, |μ_sim − μ_exact|; `id` is generated.
void write_trace(const Trace& trace, const ProgramMotion& program, const Law& law, const std::string& id,
                 const std::filesystem::path& path);
// One 2×2 figure of `runs` (data file relative to the report, legend; both generated): φ on a
// log scale, the rate error, the torque (components of the first run, |U_X| of the others) and
// |μ_sim − μ_exact| on a log scale.
std::string plot_script(const std::vector<std::pair<std::string, std::string>>& runs, const std::string& svg,
                        const std::string& title, const std::string& rate_name);

// --- section_proofs.cpp, section_laws.cpp ---
struct ProofRow {
  std::string id, equations, form;
  double seconds;
  int agreeing, witness_points;
  bool proved;
};

std::vector<ProofRow> proofs(const std::vector<std::string>& laws, int witness_points, const ProgressFactory& progress_to);
bool proofs_html(std::ostream& h, const std::vector<ProofRow>& proof_rows, const std::vector<symbolic::ErrataRow>& errata_rows);
void laws_html(std::ostream& h, const std::vector<ProofRow>& proof_rows, const std::vector<symbolic::ErrataRow>& errata_rows,
               const std::vector<CrosscheckResult>& results);

// --- section_errata.cpp, section_traceability.cpp ---
// The errata rows: computed, or read from `etalon errata --json` (its "table").
std::vector<symbolic::ErrataRow> errata(const std::string& json_path);
void errata_html(std::ostream& h, const std::vector<symbolic::ErrataRow>& errata_rows);
// The matrix of `source_root` (none when it is not a source tree).
std::vector<EquationTrace> traceability_rows(const std::string& source_root, const std::vector<symbolic::ErrataRow>& errata_rows);
void traceability_section_html(std::ostream& h, const std::vector<EquationTrace>& trace_rows);

// --- section_crosscheck.cpp ---
// A built-in case on both engines (each against the exact transient, and against each other).
struct CrosscheckCaseRun {
  CrosscheckResult simbody, mujoco;
  EngineAgreement agreement;
  bool passed() const { return simbody.passed() && mujoco.passed() && agreement.passed(); }
};
std::vector<CrosscheckCaseRun> run_crosscheck_cases(const CrosscheckScenario& scenario, const std::filesystem::path& dir,
                                                    std::string& script, const ProgressFactory& progress_to);
bool crosscheck_html(std::ostream& h, const CrosscheckScenario& scenario, const std::vector<CrosscheckCaseRun>& results);

// --- section_examples.cpp ---
// An example scenario: its case, the runtime loop (unless it diverged) and Simbody.
struct ExampleRun {
  std::string path;   // the file as named (the caller's string: HTML only, escaped)
  std::string id;     // "scenario_<k>_<stem's safe bytes>": ids, file names, the plot script
  ScenarioCase c;
  std::optional<FlownRun> runtime;   // empty: the sampled controller diverged
  std::string divergence;                 // the ControllerDivergence message
  CrosscheckResult simbody, mujoco;
  EngineAgreement agreement;   // Simbody against MuJoCo
  bool passed() const {
    return runtime && runtime->passed(c.mu_tolerance) && simbody.passed() && mujoco.passed() && agreement.passed();
  }
};

// The files of --scenario (a directory: its *.json but its campaign files), loaded and checked, as
// examples of the paper's laws or of the baselines; each file and its tracking stream in `inputs`.
void load_examples(const std::vector<std::string>& scenarios, double duration, std::vector<ExampleRun>& examples,
                   std::vector<BaselineExample>& baseline_examples, std::vector<std::string>& inputs);
void fly_baseline_examples(std::vector<BaselineExample>& baseline_examples, const ProgressFactory& progress_to);
void run_examples(std::vector<ExampleRun>& examples, const std::filesystem::path& dir, std::string& script,
                  const ProgressFactory& progress_to);
bool examples_html(std::ostream& h, const std::vector<ExampleRun>& examples);
bool baseline_examples_section(std::ostream& h, std::vector<BaselineExample>& baseline_examples,
                               const std::vector<ExampleRun>& examples);

// --- section_campaigns.cpp ---
// A Monte Carlo campaign: the file, its runs, one summary per law (campaign.laws' order).
struct CampaignRun {
  std::string path;   // the file as named (the caller's string: HTML only, escaped)
  std::string id;     // "campaign_<k>_<stem's safe bytes>": ids, file names, the plot script
  CampaignFile file;
  CampaignResults results;
  std::vector<LawSummary> summaries;
  std::vector<NominalFlight> nominal{};  // every law from the nominal start (campaign_comparison.hpp)
  bool passed() const {
    for (const LawSummary& s : summaries)
      if (s.converged != s.flown) return false;
    return true;
  }
};

// The files of --campaign, loaded and checked (`runs` > 0: runs per law instead of each file's).
std::vector<CampaignRun> load_campaigns(const std::vector<std::string>& files, std::uint64_t runs,
                                        std::vector<std::string>& inputs);
void run_campaigns(std::vector<CampaignRun>& campaigns, const std::filesystem::path& dir, std::string& script,
                   const ProgressFactory& progress_to);
void campaigns_html(std::ostream& h, const std::vector<CampaignRun>& campaigns);

// --- section_sweeps.cpp, section_sweeps_page.cpp ---
// --- --sweeps: the loop as flight has it ---------------------------------------------------------

// One run of a sweep: the factor's value (its label generated, "%g"), the run or why there is none,
// and the first-order theory beside it (NaN where there is none).
struct SweepPoint {
  std::string label;
  double epsilon = 0;          // the factor's small parameter: dt (s), σ, |b| (rad/s), δ; U_max (N m)
  std::optional<FlownRun> run;
  std::string failure;         // the divergence or the exception; empty when `run` is set
  double predicted = NAN;      // the first-order max |μ − μ_exact| of the run (all its imperfections)
  double own_measured = NAN;   // max over the control steps of |μ − μ_{ε=0}|: the factor's own part
  double own_predicted = NAN;  // ε D
};

struct Sweep {
  std::string id;       // "sweep_<factor>": the data file, the figure
  std::string factor;   // generated, the table's and the axis' text (gnuplot-safe)
  std::string factor_html;
  std::vector<SweepPoint> points;
  std::string epsilon_html;    // the small parameter's name
  bool own = false;            // the factor's own part against its ε = 0 run (the 100 Hz sweeps)
  double D = NAN, D_time = NAN;  // the sensitivity d max|μ − μ_exact|/dε at ε → 0, where |e| peaks
  std::string theory_html;     // how D was found
};

struct SweepsRun {
  SweepsRun(std::string base_file, std::string saturated_file, std::string designed_file, ScenarioCase base_case,
            ScenarioCase saturated_case, ScenarioCase designed_case)
      : base_path(std::move(base_file)), saturated_path(std::move(saturated_file)), designed_path(std::move(designed_file)),
        base(std::move(base_case)), saturated(std::move(saturated_case)), designed(std::move(designed_case)) {}
  std::string base_path, saturated_path, designed_path;   // under the source root (HTML only, escaped)
  ScenarioCase base, saturated, designed;
  std::vector<Sweep> sweeps;
  SweepPoint saturated_run, designed_run;
  double cpu_s = 0;
  double theory_cpu_s = 0;     // the first-order predictions (the noise's two runs included)
  double limit_cpu_s = 0;      // the torque-limit sweep's runs
  std::string theory_failure;  // why there is no prediction (empty: there is)
  double peak_torque = NAN, peak_torque_time = NAN;  // the saturated slew's exact transient, unlimited
  double held_D = NAN;         // the held torque's D (ε = dt), for the text
  double noise_h = NAN;        // the noise's central-difference step
};

// The source tree's examples the section flies, loaded and checked now (a missing one: exit 2).
std::optional<SweepsRun> load_sweeps(const std::string& source_root, std::vector<std::string>& inputs);
// The section's runs, data files and gnuplot script (appended to `script`).
void run_sweeps(SweepsRun& s, const std::filesystem::path& dir, std::string& script, const ProgressFactory& progress_to);
// The section's HTML.
std::string sweeps_html(const SweepsRun& s);

}  // namespace etalon::report
