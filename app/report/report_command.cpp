#include "app/report/report_command.hpp"

#include "app/cli/exit_status.hpp"
#include "app/scenario/campaign_file.hpp"
#include "app/scenario/case_run.hpp"
#include "app/report/baseline_examples.hpp"
#include "app/report/campaign_comparison.hpp"
#include "app/report/gnuplot.hpp"
#include "app/report/math_render.hpp"
#include "app/report/page_text.hpp"
#include "app/report/report_directory.hpp"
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

#include "app/scenario/input_files.hpp"

#include <nlohmann/json.hpp>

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

namespace etalon::app {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

// A caller's string (a path, a description) as visible text: valid UTF-8 kept, a control character
// or an invalid byte written as \n, \t, \r or \xNN (`keep_lines`: newlines and tabs kept).
std::string printable(const std::string& s, bool keep_lines = false) {
  std::string out;
  auto escaped = [&](unsigned char u) {
    if (u == '\n') return std::string("\\n");
    if (u == '\t') return std::string("\\t");
    if (u == '\r') return std::string("\\r");
    char b[8];
    std::snprintf(b, sizeof b, "\\x%02X", u);
    return std::string(b);
  };
  for (std::size_t k = 0; k < s.size();) {
    const auto u = static_cast<unsigned char>(s[k]);
    if (u < 0x80) {
      const bool control = u < 0x20 || u == 0x7f;
      out += control && !(keep_lines && (u == '\n' || u == '\t')) ? escaped(u) : std::string(1, s[k]);
      ++k;
      continue;
    }
    // A UTF-8 sequence: its length from the lead byte, continuation bytes 10xxxxxx, no overlong
    // form, no surrogate, at most U+10FFFF.
    const std::size_t n = u >= 0xc2 && u <= 0xdf ? 2 : u >= 0xe0 && u <= 0xef ? 3 : u >= 0xf0 && u <= 0xf4 ? 4 : 0;
    bool ok = n > 0 && k + n <= s.size();
    for (std::size_t j = 1; ok && j < n; ++j) ok = (static_cast<unsigned char>(s[k + j]) & 0xc0) == 0x80;
    if (ok && n >= 3) {
      const auto u1 = static_cast<unsigned char>(s[k + 1]);
      ok = !(u == 0xe0 && u1 < 0xa0) && !(u == 0xed && u1 >= 0xa0) && !(u == 0xf0 && u1 < 0x90) &&
           !(u == 0xf4 && u1 >= 0x90);
    }
    if (ok) {
      out.append(s, k, n);
      k += n;
    } else {
      out += escaped(u);
      ++k;
    }
  }
  return out;
}

// An id for HTML and file names: `prefix` and the letters, digits, '-' and '_' of `name`, each run
// of other bytes one '_', at most 48 of them. With an index in `prefix` it cannot collide.
std::string safe_id(const std::string& prefix, const std::string& name) {
  std::string out = prefix;
  std::size_t kept = 0;
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    const bool safe = (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || c == '-' || c == '_';
    if (kept == 48) break;
    if (!safe && !out.empty() && out.back() == '_') continue;
    out += safe ? c : '_';
    ++kept;
  }
  return out;
}

// A URL's path or fragment: every byte outside RFC 3986's unreserved set percent-encoded
// ('/' kept between segments when `path`).
std::string url(const std::string& s, bool path = false) {
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    const bool unreserved = (u >= '0' && u <= '9') || (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') ||
                            c == '-' || c == '.' || c == '_' || c == '~' || (path && c == '/');
    if (unreserved) {
      out += c;
    } else {
      char b[4];
      std::snprintf(b, sizeof b, "%%%02X", u);
      out += b;
    }
  }
  return out;
}

// Generated text in the gnuplot script (app/report/gnuplot.hpp refuses anything else).
std::string gp(const std::string& s) { return gnuplot_literal(s); }

struct ProofRow {
  std::string id, equations, form;
  double seconds;
  int agreeing, witness_points;
  bool proved;
};

std::vector<ProofRow> proofs(const std::vector<std::string>& laws, int witness_points, Verbosity v) {
  std::vector<const symbolic::Law*> selected;
  if (laws.empty()) selected = symbolic::law_catalogue();
  for (const auto& key : laws) selected.push_back(&symbolic::find_law(key));
  Progress progress("report proofs", selected.size(), v);
  std::vector<ProofRow> rows;
  for (const symbolic::Law* l : selected) {
    progress.begin(l->id() + " " + l->equations());
    const auto start = std::chrono::steady_clock::now();
    const symbolic::ProofReport r = symbolic::prove_closed_loop(*l, {}, witness_points);
    bool agrees = true;
    for (const auto& e : symbolic::compare_with_derivation(*l, {}, false)) agrees = agrees && e.agrees;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rows.push_back({r.law_id, r.equations, r.reference_form, s, r.witness_points - r.witness_nonzero,
                    r.witness_points, r.proved() && agrees});
    progress.end(rows.back().proved ? "proved" : "NOT proved");
  }
  return rows;
}

// The errata rows: computed, or read from `etalon errata --json` (its "table").
std::vector<symbolic::ErrataRow> errata(const std::string& json_path) {
  if (json_path.empty()) return symbolic::errata_table();
  std::ifstream in(json_path);
  if (!in) throw std::invalid_argument("--errata-json '" + json_path + "' cannot be read");
  json j;
  try {
    in >> j;
  } catch (const json::exception& e) {
    throw std::invalid_argument("--errata-json '" + json_path + "' is not JSON: " + e.what());
  }
  if (!j.contains("table") || !j["table"].is_array() || j["table"].empty())
    throw std::invalid_argument("--errata-json '" + json_path + "' has no non-empty \"table\" (write it with etalon errata --json)");
  std::vector<symbolic::ErrataRow> rows;
  for (const auto& r : j["table"]) {
    symbolic::ErrataRow row;
    for (const auto& [field, target] : std::vector<std::pair<const char*, std::string*>>{
             {"equation", &row.equation}, {"part", &row.part}, {"source", &row.source},
             {"status", &row.status}, {"difference", &row.difference}, {"corrected", &row.corrected},
             {"reading", &row.reading}, {"checked", &row.checked}, {"printed", &row.printed},
             {"derived", &row.derived}, {"corrected_form", &row.corrected_form}}) {
      if (!r.contains(field) || !r[field].is_string())
        throw std::invalid_argument("--errata-json '" + json_path + "': a row's \"" + field +
                                    "\" is missing or not a string");
      *target = r[field].get<std::string>();
    }
    rows.push_back(row);
  }
  return rows;
}

// One simulated trajectory as the plots read it: body state, torque, μ and the exact μ(t).
struct TraceRow {
  double t;
  Eigen::Quaterniond lambda;
  Eigen::Vector3d omega_x, torque;
  Eigen::Vector4d mu, exact_mu;
};
using Trace = std::vector<TraceRow>;

Trace trace_of(const CrosscheckResult& r) {
  Trace out;
  for (const CrosscheckRow& row : r.rows)
    out.push_back({row.t, Eigen::Quaterniond(row.q[0], row.q[1], row.q[2], row.q[3]), row.w, row.u, row.mu, row.ref});
  return out;
}

Trace trace_of(const SimulatedCase& r) {
  Trace out;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const LoopSample& s = r.samples[k];
    out.push_back({s.t, s.lambda, s.omega_x, s.torque, s.mu, r.exact_mu[k]});
  }
  return out;
}

// The plotted columns: t, φ (deg), |rate error|, U_X, |μ_sim − μ_exact|; `id` is generated.
void write_trace(const Trace& trace, const ProgramMotion& program, const Law& law, const std::string& id,
                 const std::filesystem::path& path) {
  std::ofstream out(path);
  out << "# t phi_deg rate_error u1 u2 u3 mu_deviation  (" << id << ")\n";
  auto positive = [](double x) { return x > 0 ? number("%.10e", x) : std::string("NaN"); };
  for (const TraceRow& row : trace) {
    const ProgramSample p = program.at(row.t);
    const Eigen::Quaterniond nu = p.lambda.conjugate() * row.lambda;   // ν* = λ̄°∘λ
    const double phi = error_deg(row.lambda, p.lambda);
    const Eigen::Vector3d rate_error = law.inertial_error()
                                           ? Eigen::Vector3d(row.omega_x - p.omega_z)               // δω_X
                                           : Eigen::Vector3d(row.omega_x - nu.conjugate() * p.omega_z);  // Δω_X
    out << number("%.6f", row.t) << ' ' << positive(phi) << ' ' << number("%.10e", rate_error.norm()) << ' '
        << number("%.10e", row.torque[0]) << ' ' << number("%.10e", row.torque[1]) << ' '
        << number("%.10e", row.torque[2]) << ' ' << positive((row.mu - row.exact_mu).norm()) << '\n';
  }
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

// One 2×2 figure of `runs` (data file relative to the report, legend; both generated): φ on a
// log scale, the rate error, the torque (components of the first run, |U_X| of the others) and
// |μ_sim − μ_exact| on a log scale.
std::string plot_script(const std::vector<std::pair<std::string, std::string>>& runs, const std::string& svg,
                        const std::string& title, const std::string& rate_name) {
  const bool legend = runs.size() > 1;
  auto each = [&](const std::string& columns, const char* style) {
    std::string p = "plot ";
    for (std::size_t k = 0; k < runs.size(); ++k)
      p += (k ? ", " : "") + gnuplot_file(runs[k].first) + " using " + columns + " with lines " + style + " dt " +
           std::to_string(k + 1) + (legend ? " title " + gp(runs[k].second) : std::string(" notitle"));
    return p + "\n";
  };
  std::ostringstream s;
  s << "set encoding utf8\nset terminal svg size 960,640 dynamic font 'sans,10'\n"
    << "set output " << gnuplot_file(svg) << "\n"
    << "set multiplot layout 2,2 title " << gp(title) << " noenhanced\n"
    << "set grid\nset xlabel 't, s'\nset key noenhanced\n"
    << "set logscale y\nset format y '10^{%L}'\n"
    << "set title 'error angle φ, deg (log scale)'\n" << each("1:2", "lw 1.5")
    << "unset logscale y\nset format y '%g'\n"
    << "set title " << gp("rate error |" + rate_name + "|, rad/s") << "\n" << each("1:3", "lw 1.5");
  if (legend) {
    s << "set title '|U_X|, N m'\n" << each("1:(sqrt($4**2+$5**2+$6**2))", "lw 1.5");
  } else {
    s << "set title 'torque U_X, N m'\n"
      << "plot " << gnuplot_file(runs[0].first) << " using 1:4 with lines title 'U_1', '' using 1:5 with lines title 'U_2', "
      << "'' using 1:6 with lines title 'U_3'\n";
  }
  s << "set logscale y\nset format y '10^{%L}'\n"
    << "set title '|μ_{sim} − μ_{exact}| (log scale)'\n" << each("1:7", "lw 1.5")
    << "unset multiplot\nunset output\n";
  return s.str();
}

// A campaign file (a top-level "laws"), which a directory's scenarios leave to --campaign.
bool campaign_file(const std::string& path) {
  try {
    const nlohmann::json j = read_json_file("scenario file", path);
    return j.is_object() && j.contains("laws");
  } catch (const std::invalid_argument&) {
    return false;  // the scenario reader names its fault
  }
}

// The scenario files named by --scenario: a file, or every *.json of a directory (sorted) but
// its campaign files.
std::vector<std::string> scenario_files(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  for (const std::string& a : args) {
    if (fs::is_directory(a)) {
      std::vector<std::string> in_dir;
      for (const auto& e : fs::directory_iterator(a))
        if (e.path().extension() == ".json" && !campaign_file(e.path().string())) in_dir.push_back(e.path().string());
      if (in_dir.empty()) throw std::invalid_argument("--scenario '" + a + "': the directory has no .json file");
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::is_regular_file(a)) {
      files.push_back(a);
    } else {
      throw std::invalid_argument("--scenario '" + a + "': no such file or directory");
    }
  }
  return files;
}

// The tracking stream a scenario file reads ("program.csv", relative to the file), or "".
std::string tracking_csv(const std::string& scenario) {
  try {
    std::ifstream in(scenario);
    const json j = json::parse(in);
    const json& csv = j.at("program").at("csv");
    if (!csv.is_string()) return {};
    fs::path p = csv.get<std::string>();
    return (p.is_relative() ? fs::path(scenario).parent_path() / p : p).string();
  } catch (const json::exception&) {
    return {};
  }
}

// An example scenario: its case, the runtime loop (unless it diverged) and Simbody.
struct ExampleRun {
  std::string path;   // the file as named (the caller's string: HTML only, escaped)
  std::string id;     // "scenario_<k>_<stem's safe bytes>": ids, file names, the plot script
  ScenarioCase c;
  std::optional<SimulatedCase> runtime;   // empty: the sampled controller diverged
  std::string divergence;                 // the ControllerDivergence message
  CrosscheckResult simbody;
  bool passed() const {
    return runtime && runtime->passed(c.mu_tolerance) && simbody.passed();
  }
};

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


// A histogram of each law's values over common bins: `bins` equal bins between the smallest and
// the largest value of all laws (log-spaced when `log`: every value positive). No value at all:
// the bins of [0, 1] (log: [1e-16, 1]), empty.
struct Histogram {
  std::vector<double> edges;                       // bins + 1
  std::vector<std::vector<std::uint64_t>> counts;  // [law][bin]
};

Histogram histogram(const std::vector<std::vector<double>>& by_law, bool log, std::size_t bins = 30) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& values : by_law)
    for (double x : values) lo = std::min(lo, x), hi = std::max(hi, x);
  if (!(lo <= hi)) {
    lo = log ? 1e-16 : 0;
    hi = 1;
  } else if (!(lo < hi)) {
    if (log) lo /= 2, hi *= 2;
    else if (lo == 0) hi = 1;
    else lo -= 0.05 * std::abs(lo), hi += 0.05 * std::abs(hi);
  }
  const double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi;
  Histogram h;
  for (std::size_t k = 0; k <= bins; ++k) {
    const double e = a + (b - a) * static_cast<double>(k) / static_cast<double>(bins);
    h.edges.push_back(log ? std::pow(10.0, e) : e);
  }
  h.edges.front() = lo, h.edges.back() = hi;
  for (const auto& values : by_law) {
    std::vector<std::uint64_t> c(bins, 0);
    for (double x : values) {
      const double u = ((log ? std::log10(x) : x) - a) / (b - a) * static_cast<double>(bins);
      c[std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, std::floor(u))))]++;
    }
    h.counts.push_back(c);
  }
  return h;
}

// The histogram as gnuplot's `steps` draw it, one column per law: x, then the count of each law
// (from 0 up at the first edge, back to 0 at the last).
void write_histogram(const Histogram& h, const std::string& id, const fs::path& path) {
  std::ofstream out(path);
  out << "# x count_per_law  (" << id << ")\n";
  const std::size_t bins = h.edges.size() - 1;
  auto row = [&](double x, std::size_t bin, bool zero) {
    out << number("%.10e", x);
    for (const auto& c : h.counts) out << ' ' << (zero ? 0 : c[bin]);
    out << '\n';
  };
  row(h.edges.front(), 0, true);
  for (std::size_t k = 0; k < bins; ++k) row(h.edges[k], k, false);
  row(h.edges.back(), 0, true);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

// The converged fraction of the flown runs of each law per 10° bin of φ0: bin centre, then one
// column per law (NaN where no run of the bin flew).
void write_phi0_fractions(const std::vector<LawSummary>& laws, const std::string& id, const fs::path& path) {
  std::ofstream out(path);
  out << "# phi0_bin_centre_deg converged_fraction_per_law  (" << id << ")\n";
  const std::size_t bins = laws.empty() ? 0 : laws.front().phi0_bins.size();
  for (std::size_t k = 0; k < bins; ++k) {
    out << number("%g", laws.front().phi0_bins[k].lo_deg + 5);
    for (const LawSummary& s : laws) {
      const AngleBin& b = s.phi0_bins[k];
      const std::uint64_t flown = b.runs - b.refused;
      out << ' ' << (flown ? number("%.10e", static_cast<double>(flown - b.failures) / static_cast<double>(flown))
                           : std::string("NaN"));
    }
    out << '\n';
  }
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

// One figure of a campaign: column k + 2 of `data` for law k, every string generated.
std::string campaign_plot(const std::string& data, const std::string& svg, const std::string& title,
                          const std::string& xlabel, const std::string& ylabel, const std::vector<std::string>& laws,
                          const std::string& settings, const char* style) {
  std::ostringstream s;
  s << "reset\nset encoding utf8\nset terminal svg size 720,420 dynamic font 'sans,10'\n"
    << "set output " << gnuplot_file(svg) << "\n"
    << "set title " << gp(title) << " noenhanced\nset grid\nset key below noenhanced\n"
    << "set xlabel " << gp(xlabel) << "\nset ylabel " << gp(ylabel) << "\n" << settings << "plot ";
  for (std::size_t k = 0; k < laws.size(); ++k)
    s << (k ? ", " : "") << gnuplot_file(data) << " using 1:" << k + 2 << " with " << style << " lw 1.5 dt "
      << k + 1 << " lc " << k + 1 << " title " << gp(laws[k]);
  s << "\nunset output\n";
  return s.str();
}

// A percentile for the page: "–" over no value, "∞" for an infinite one.
std::string percentile(const Percentiles& p, std::size_t level, const char* format) {
  if (p.count == 0) return "&ndash;";
  const double x = p.values[level];
  return std::isfinite(x) ? number(format, x) : std::string("&infin;");
}

// "law_a 3 of 50, law_b 0 of 50" for the caption: `count(law)` of each law's flown runs.
template <class Count>
std::string per_law(const CampaignRun& c, Count count) {
  std::string out;
  for (std::size_t l = 0; l < c.summaries.size(); ++l)
    out += (l ? ", " : "") + html(c.file.campaign.laws[l].name()) + " " + std::to_string(count(l)) + " of " +
           std::to_string(c.summaries[l].flown);
  return out;
}


// --- --sweeps: the loop as flight has it ---------------------------------------------------------

// One run of a sweep: the factor's value (its label generated, "%g"), the run or why there is none,
// and the first-order theory beside it (NaN where there is none).
struct SweepPoint {
  std::string label;
  double epsilon = 0;          // the factor's small parameter: dt (s), σ, |b| (rad/s), δ; U_max (N m)
  std::optional<SimulatedCase> run;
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

// The runtime loop on `c` into `p`: a divergence, an exception or a non-finite deviation is the
// point's failure, never the report's.
void fly_point(SweepPoint& p, const ScenarioCase& c) {
  p.run.reset();
  p.failure.clear();
  try {
    SimulatedCase r = simulate_case(c);
    if (!std::isfinite(r.max_mu_error) || !std::isfinite(r.final_error_deg))
      p.failure = "diverged: non-finite state at t = " + number("%g", r.max_mu_error_time) + " s";
    else
      p.run = std::move(r);
  } catch (const ControllerDivergence& d) {
    p.failure = std::string("diverged: ") + d.what();
  } catch (const std::exception& e) {
    p.failure = std::string("threw: ") + e.what();
  }
}

// μ − μ_exact at every row of a run flown with a row per control step; the rows are dropped.
std::vector<Eigen::Vector4d> take_deviation(SimulatedCase& r) {
  std::vector<Eigen::Vector4d> d;
  d.reserve(r.samples.size());
  for (std::size_t k = 0; k < r.samples.size(); ++k) d.push_back(r.samples[k].mu - r.exact_mu[k]);
  r.samples = {};
  r.exact_mu = {};
  return d;
}

// The tumble as the first-order theory takes it.
DesignScenario design_scenario_of(const ScenarioCase& c) {
  return {c.setup.law, c.setup.inertia, c.program, c.initial, c.torque};
}

// The gyro noise's e(t) = ∂(μ − μ_exact)/∂σ at every control step of the base case, by the loop's
// central difference at σ = ±h with the noise sequence of the file's seed (GyroSensor's draws at
// σ = 1, scaled): a linearity check of the loop, not an independent theory.
std::vector<Eigen::Vector4d> noise_response(const ScenarioCase& b, double h) {
  const double dt = 1 / b.rate_hz;
  std::vector<Eigen::Vector4d> plus;
  for (const double sign : {1.0, -1.0}) {
    GyroErrors unit;
    unit.noise_rad_s = 1;
    auto gyro = std::make_shared<GyroSensor>(unit, b.gyro_seed);
    const RateSensor sensor = [gyro, step = sign * h](double t, const Eigen::Vector3d& w) {
      return (w + step * ((*gyro)(t, w) - w)).eval();
    };
    std::size_t k = 0;
    fly_onboard(b.setup, *b.program, b.torque, b.initial, b.duration, dt, sensor, [&](const LoopSample& s) {
      if (sign > 0) {
        plus.push_back(s.mu);
      } else {
        Eigen::Vector4d& d = plus.at(k);
        d = (d - s.mu) / (2 * h);
        ++k;
      }
    });
    if (sign < 0 && k != plus.size()) throw std::runtime_error("the noise runs have different lengths");
  }
  return plus;
}

// index, label, measured, predicted, own measured, own predicted (NaN where a value is missing, zero
// or not a point of the log axis).
void write_sweep(const Sweep& s, const fs::path& path) {
  std::ofstream out(path);
  out << "# index value max_mu_error first_order own_part epsilon_D  (" << s.id << ")\n";
  auto v = [](double x) { return std::isfinite(x) && x > 0 ? number("%.10e", x) : std::string("NaN"); };
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const SweepPoint& p = s.points[k];
    out << k << ' ' << p.label << ' ' << v(p.run ? p.run->max_mu_error : NAN) << ' ' << v(p.predicted) << ' '
        << v(p.run ? p.own_measured : NAN) << ' ' << v(p.own_predicted) << '\n';
  }
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

std::string sweep_plot(const Sweep& s, const std::string& title) {
  std::ostringstream g;
  const std::string data = gnuplot_file("data/" + s.id + ".dat");
  g << "reset\nset encoding utf8\nset terminal svg size 720,420 dynamic font 'sans,10'\n"
    << "set output " << gnuplot_file("plots/" + s.id + ".svg") << "\n"
    << "set title " << gp(title) << " noenhanced\n"
    << "set grid\nset key " << (s.id == "sweep_rate" ? "top right" : s.id == "sweep_torque_limit" ? "bottom left" : "top left")
    << " noenhanced\nset xlabel " << gp(s.factor) << " noenhanced\n"
    << "set ylabel 'max |μ − μ_{exact}| (log scale)'\nset logscale y\nset format y '10^{%L}'\n"
    << "set offsets 0.3, 0.3, 0, 0\n"
    << "plot " << data << " using 1:3:xticlabels(2) with linespoints lw 1.5 pt 7 title " << gp("measured")
    << ", " << data << " using 1:4 with linespoints dt 2 lw 1.5 pt 6 title "
    << gp(s.id == "sweep_gyro_noise" ? "first order (central difference of the loop: a linearity check)" : "first-order prediction");
  if (s.own)
    g << ", " << data << " using 1:5 with linespoints lw 1 pt 5 title " << gp("its own part, measured: max |μ − μ(ε = 0)|")
      << ", " << data << " using 1:6 with linespoints dt 3 lw 1 pt 4 title " << gp("its own part, predicted: ε D");
  g << "\nunset output\n";
  return g.str();
}

// t, φ (deg; NaN at zero, off the log axis) of a run's samples against its program.
void write_phi(const SimulatedCase& r, const ProgramMotion& program, const std::string& id, const fs::path& path) {
  std::ofstream out(path);
  out << "# t phi_deg  (" << id << ")\n";
  for (const LoopSample& s : r.samples) {
    const double phi = error_deg(s.lambda, program.at(s.t).lambda);
    out << number("%.6f", s.t) << ' ' << (phi > 0 ? number("%.10e", phi) : std::string("NaN")) << '\n';
  }
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

// The section's runs, data files and gnuplot script (appended to `script`).
void run_sweeps(SweepsRun& s, const fs::path& dir, std::string& script, Verbosity verbosity) {
  const std::clock_t start = std::clock();
  const ScenarioCase& b = s.base;
  const double dt0 = 1 / b.rate_hz;   // the file's controller (load_case: a sampled case)
  auto with = [&](auto change) {
    ScenarioCase c = b;
    change(c);
    return c;
  };
  const Eigen::Vector3d skew = Eigen::Vector3d(1, -2, 3).normalized();   // the bias' fixed axis
  const double noise_h = 1e-6;   // rad/s: 1e-3 of the noise sweep's range (see the section's text)
  s.noise_h = noise_h;

  // The first-order theory (first_order_deviation.hpp) on the control steps of the base case, and
  // the torque limit's threshold; the noise's response from the loop (noise_response).
  std::optional<FirstOrderDeviation> held, bias_e, inertia_e;
  std::vector<Eigen::Vector4d> noise_e;
  double noise_D = 0, noise_D_time = 0;
  {
    const std::clock_t theory = std::clock();
    try {
      const DesignScenario tumble = design_scenario_of(b);
      held.emplace(tumble, b.setup.gains, FirstOrderFactor::held_torque(), b.duration, dt0);
      bias_e.emplace(tumble, b.setup.gains, FirstOrderFactor::gyro_bias(skew), b.duration, dt0);
      // The plant (1 + δ) J: ΔJ = J per unit δ.
      inertia_e.emplace(tumble, b.setup.gains, FirstOrderFactor::inertia(b.setup.inertia.matrix()), b.duration, dt0);
      noise_e = noise_response(b, noise_h);
      for (std::size_t k = 0; k < noise_e.size(); ++k)
        if (noise_e[k].norm() > noise_D) noise_D = noise_e[k].norm(), noise_D_time = static_cast<double>(k) * dt0;
      if (noise_e.size() != held->deviation().size()) throw std::runtime_error("the noise runs are not on the control steps");
      const TransientPeaks peaks = transient_peaks(s.saturated.setup.gains, design_scenario_of(s.saturated));
      s.peak_torque = peaks.torque.value, s.peak_torque_time = peaks.torque.t;
      s.held_D = held->sensitivity();
    } catch (const std::exception& e) {
      s.theory_failure = e.what();
      held.reset(), bias_e.reset(), inertia_e.reset(), noise_e.clear();
    }
    s.theory_cpu_s += static_cast<double>(std::clock() - theory) / CLOCKS_PER_SEC;
  }
  const bool theory = s.theory_failure.empty();

  std::vector<std::pair<Sweep, std::vector<ScenarioCase>>> plan;
  {
    Sweep w{"sweep_rate", "controller rate, Hz", "controller rate, Hz", {}, "dt", false, NAN, NAN,
            "tangent-linear: the held torque's mean &minus;(dt/2) U&#775;"};
    std::vector<ScenarioCase> cases;
    for (double hz : {25.0, 50.0, 100.0, 200.0, 400.0}) {
      SweepPoint p;
      p.label = number("%g", hz), p.epsilon = 1 / hz;
      w.points.push_back(p);
      cases.push_back(with([&](ScenarioCase& c) { c.rate_hz = hz, c.output_interval = 1; }));
    }
    if (theory) w.D = held->sensitivity(), w.D_time = held->sensitivity_time();
    plan.emplace_back(w, cases);
  }
  for (const bool bias : {false, true}) {
    Sweep w{bias ? "sweep_gyro_bias" : "sweep_gyro_noise",
            bias ? "gyro bias |b|, rad/s" : "gyro white noise σ per sample, rad/s",
            bias ? "gyro bias |b|, rad/s" : "gyro white noise &sigma; per sample, rad/s", {},
            bias ? "|b|" : "&sigma;", true, NAN, NAN,
            bias ? "tangent-linear: the gyroscopic term J<sup>&minus;1</sup>(b &times; J&omega; + &omega; &times; Jb) and the "
                   "controller's attitude drift &theta;&#775; = b &minus; &omega; &times; &theta;"
                 : "not a theory: the loop's own central difference at &sigma; = &plusmn;" + number("%g", noise_h) +
                       " rad/s, the same noise sequence (a linearity check)"};
    std::vector<ScenarioCase> cases;
    for (double x : {0.0, 1e-5, 1e-4, 1e-3}) {
      SweepPoint p;
      p.label = number("%g", x), p.epsilon = x;
      w.points.push_back(p);
      cases.push_back(with([&](ScenarioCase& c) {
        if (bias) c.gyro.bias = x * skew;
        else c.gyro.noise_rad_s = x;
        c.output_interval = dt0;   // a row per control step: the factor's own part
      }));
    }
    if (theory) {
      if (bias) w.D = bias_e->sensitivity(), w.D_time = bias_e->sensitivity_time();
      else w.D = noise_D, w.D_time = noise_D_time;
    }
    plan.emplace_back(w, cases);
  }
  {
    Sweep w{"sweep_inertia", "plant inertia error δ, %", "plant inertia error &delta;, %", {}, "&delta;", true, NAN, NAN,
            "tangent-linear: the plant's acceleration &minus;&delta; J<sup>&minus;1</sup>(U + M) off the law's"};
    std::vector<ScenarioCase> cases;
    for (double pct : {0.0, 2.0, 5.0, 10.0, 20.0}) {
      SweepPoint p;
      p.label = number("%g", pct), p.epsilon = pct / 100;
      w.points.push_back(p);
      // The plant's principal moments scaled by (1 + δ), its principal axes kept: V diag((1 + δ) I) Vᵀ
      // = (1 + δ) J; the law keeps J (setup.inertia) as its model.
      cases.push_back(with([&](ScenarioCase& c) {
        c.setup.plant.inertia = InertiaTensor((1 + pct / 100) * b.setup.inertia.matrix());
        c.output_interval = dt0;
      }));
    }
    if (theory) w.D = inertia_e->sensitivity(), w.D_time = inertia_e->sensitivity_time();
    plan.emplace_back(w, cases);
  }
  {
    // The torque limit across its threshold, the saturated slew's start (continuous law): U_max as
    // fractions of the exact transient's peak |U_X|, and the file's own 1 N m.
    Sweep w{"sweep_torque_limit", "torque limit |U_X| ≤ U_max, N m", "torque limit |U<sub>X</sub>| &le; U<sub>max</sub>, N m",
            {}, "U<sub>max</sub>", false, NAN, NAN,
            "first order in the torque removed, f(U) = limit(U) &minus; U: zero above the exact transient's peak |U<sub>X</sub>|"};
    std::vector<ScenarioCase> cases;
    if (theory) {
      std::vector<double> limits{s.saturated.setup.plant.actuator.max_torque};
      for (double f : {0.5, 0.75, 0.9, 0.97, 0.99, 1.01, 1.5}) limits.push_back(f * s.peak_torque);
      for (double U : limits) {
        SweepPoint p;
        p.label = number("%.4g", U), p.epsilon = U;
        w.points.push_back(p);
        cases.push_back(s.saturated);
        cases.back().setup.plant.actuator.max_torque = U;
      }
      w.D = s.peak_torque, w.D_time = s.peak_torque_time;
      plan.emplace_back(w, cases);
    }
  }
  std::size_t total = 2;
  for (const auto& [w, cases] : plan) total += cases.size();
  Progress progress("report sweeps", total, verbosity);
  for (auto& [w, cases] : plan) {
    std::vector<Eigen::Vector4d> zero;   // the ε = 0 run's μ − μ_exact at every control step
    for (std::size_t k = 0; k < cases.size(); ++k) {
      SweepPoint& p = w.points[k];
      progress.begin(w.id + " " + p.label);
      const std::clock_t run_start = std::clock();
      fly_point(p, cases[k]);
      if (w.id == "sweep_torque_limit") s.limit_cpu_s += static_cast<double>(std::clock() - run_start) / CLOCKS_PER_SEC;
      progress.end(p.run ? number("max |mu - mu_exact| %.3e", p.run->max_mu_error) : p.failure);
      if (!p.run || !theory) continue;
      const std::clock_t theory_start = std::clock();
      try {   // a prediction that cannot be formed is a missing cell, never the report's end
        if (w.id == "sweep_rate") {
          p.predicted = p.epsilon * held->sensitivity();
        } else if (w.id == "sweep_torque_limit") {
          const ActuatorLimits limits = cases[k].setup.plant.actuator;
          const FirstOrderDeviation e(design_scenario_of(cases[k]), cases[k].setup.gains,
                                      FirstOrderFactor::torque([limits](const Eigen::Vector3d& U) -> Eigen::Vector3d {
                                        bool saturated = false;
                                        return limits.limit(U, saturated) - U;
                                      }),
                                      cases[k].duration, 0.01);
          p.predicted = e.sensitivity();
        } else {
          const std::vector<Eigen::Vector4d>& e = w.id == "sweep_gyro_bias" ? bias_e->deviation()
                                                  : w.id == "sweep_inertia" ? inertia_e->deviation()
                                                                            : noise_e;
          p.predicted = first_order_max({{dt0, &held->deviation()}, {p.epsilon, &e}});
          p.own_predicted = p.epsilon * w.D;
          std::vector<Eigen::Vector4d> d = take_deviation(*p.run);
          if (k == 0) {
            zero = std::move(d);
            p.own_measured = 0;
          } else if (!zero.empty() && d.size() == zero.size()) {
            double own = 0;
            for (std::size_t j = 0; j < d.size(); ++j) own = std::max(own, (d[j] - zero[j]).norm());
            p.own_measured = own;
          }
        }
      } catch (const std::exception&) {
        p.predicted = p.own_predicted = p.own_measured = NAN;
      }
      s.theory_cpu_s += static_cast<double>(std::clock() - theory_start) / CLOCKS_PER_SEC;
    }
    write_sweep(w, dir / ("data/" + w.id + ".dat"));
    script += sweep_plot(w, w.id == "sweep_torque_limit"
                                ? "170 deg slew: max |μ − μ_exact| against the torque limit (threshold " +
                                      number("%.4g", s.peak_torque) + " N m)"
                                : "tumble from 179.99 deg: max |μ − μ_exact| against the " + w.factor);
    s.sweeps.push_back(std::move(w));
  }
  // The saturated slew and its designed twin, each its own file's duration (continuous law).
  std::string plots;
  for (auto [point, c, name, legend] :
       {std::make_tuple(&s.saturated_run, &s.saturated, "saturated", "saturated-slew (critical gains)"),
        std::make_tuple(&s.designed_run, &s.designed, "designed", "saturated-slew-designed (designed gains)")}) {
    progress.begin(std::string("sweep_slew ") + name);
    point->label = name;
    fly_point(*point, *c);
    progress.end(point->run ? number("saturated %.1f s", point->run->saturated_time) : point->failure);
    if (!point->run) continue;
    const std::string data = std::string("data/sweep_slew_") + name + ".dat";
    write_phi(*point->run, *c->program, std::string("sweep_slew ") + name, dir / data);
    plots += (plots.empty() ? "plot " : ", ") + gnuplot_file(data) + " using 1:2 with lines lw 1.5 title " + gp(legend);
  }
  script += "reset\nset encoding utf8\nset terminal svg size 720,420 dynamic font 'sans,10'\nset output " +
            gnuplot_file("plots/sweep_slew.svg") + "\nset title " +
            gp("170 deg slew, |U_X| at most 1 N m: error angle φ(t)") + " noenhanced\nset grid\nset key top right noenhanced\n"
            "set xlabel 't, s'\nset ylabel 'φ, deg (log scale)'\nset logscale y\nset format y '10^{%L}'\n" +
            (plots.empty() ? std::string("set label 1 'both runs failed: see the table' at graph 0.3, 0.5\n"
                                         "plot [0:1] [1:10] 1/0 notitle\n")
                           : plots + "\n") +
            "unset output\n";
  s.cpu_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

// measured / predicted, or why there is none.
std::string ratio_cell(double measured, double predicted) {
  if (!std::isfinite(predicted)) return "&mdash;";
  if (predicted == 0) return "(predicted 0)";
  return number("%.4f", measured / predicted);
}

// The ratio at a sweep's point (NaN where there is none).
double point_ratio(const SweepPoint& p, bool own) {
  if (!p.run) return NAN;
  const double m = own ? p.own_measured : p.run->max_mu_error, q = own ? p.own_predicted : p.predicted;
  return std::isfinite(m) && std::isfinite(q) && q > 0 ? m / q : NAN;
}

// The section's HTML.
std::string sweeps_html(const SweepsRun& s) {
  std::ostringstream h;
  const Law& law = s.base.setup.law;
  const bool theory = s.theory_failure.empty();
  h << "<h2 id=\"flight\">The loop as flight has it</h2>\n<p>How far the plant's imperfections move the closed loop "
       "from its reference form: <code>" << html(printable(s.base_path)) << "</code> (" << html(law.id()) << " "
    << html(law.equations()) << ", a 179.99&deg; error and a 1 rad/s tumble) flown by the runtime loop (the "
       "OnboardController, as <code>etalon simulate</code>) with one imperfection at a time, every other as the file "
       "has it (100 Hz, an exact gyro, the plant the law's model), and judged by max |&mu; &minus; &mu;<sub>exact</sub>| "
       "over the run's solution against the exact transient of the law's reference form. Each run flies the file's "
    << number("%g", s.base.duration) << " s. The gyro's errors "
       "are drawn with the file's seed (" << s.base.gyro_seed << "); the bias lies along the fixed axis (1, &minus;2, 3)/&radic;14. "
       "The plant's inertia is (1 + &delta;) J, its principal moments scaled by (1 + &delta;) about the same axes, while the "
       "law keeps J. A run that diverged or threw is a row saying so and no point of its figure. The section took "
    << number("%.2f", s.cpu_s) << " s of CPU, of which the first-order predictions " << number("%.3f", s.theory_cpu_s)
    << " s and the torque-limit sweep's runs " << number("%.3f", s.limit_cpu_s) << " s.</p>\n";
  // The theory.
  h << "<p id=\"sweeps_theory\"><b>Against the first-order theory.</b> On any trajectory of body and controller the "
       "law's variable obeys &mu;&#776; = &minus;P &mu;&#775; &minus; Q &mu; + G (&omega;&#775;<sub>X</sub> &minus; "
       "&epsilon;<sub>X</sub>), G = &part;&mu;&#775;/&part;&omega;<sub>X</sub>: the law makes the reference form exact "
       "when the plant's acceleration is the law's &epsilon;<sub>X</sub>. An imperfection of size &epsilon; that moves "
       "the acceleration by &epsilon; a(t) therefore leaves &mu; &minus; &mu;<sub>exact</sub> = &epsilon; e(t) + "
       "O(&epsilon;<sup>2</sup>), where e obeys the reference form forced along the exact transient, "
       "e&#776; + p<sub>0</sub> e&#775; + q<sub>0</sub> e = G a, integrated by Boost.Odeint without flying the loop "
       "(<code>runtime/design/first_order_deviation.hpp</code>). The factors: the torque the controller forms at each "
       "sample and holds for dt differs from the continuous law's by &minus;(&tau; &minus; t<sub>k</sub>) U&#775;, whose "
       "mean &minus;(dt/2) U&#775; is first order in dt (&epsilon; = dt, a = &minus;&frac12;J<sup>&minus;1</sup>U&#775;); "
       "the inertia error (&epsilon; = &delta;, a = &minus;J<sup>&minus;1</sup>(U + M)); a constant gyro bias "
       "(&epsilon; = |b|: the law's gyroscopic term formed with the measured rate, and the controller's attitude drift "
       "&theta;&#775; = b &minus; &omega; &times; &theta;, which &mu;, taken at the body's own attitude, sees). "
       "D = max<sub>t</sub> |e(t)| is the sensitivity d max|&mu; &minus; &mu;<sub>exact</sub>|/d&epsilon; at "
       "&epsilon; &rarr; 0. The gyro's white noise is not in this theory (a per-sample forcing of the sampled loop, "
       "which the continuous forcing does not describe): its e(t) is the loop's own central difference at &sigma; = "
       "&plusmn;" << number("%g", s.noise_h) << " rad/s with the same noise sequence, a linearity check and not an "
       "independent prediction (a step of 1e-3 of the sweep's range: at 1e-9 rad/s the integrator's own noise, about "
       "1e-12 in &mu;, would be 1e-3 of the difference). Every run at 100 Hz also carries the held torque's first order, "
       "so its prediction is max<sub>t</sub> |dt e<sub>dt</sub>(t) + &epsilon; e(t)| (first order in both; at &epsilon; = 0 "
       "the 100 Hz run's own), and the factor's own part, max |&mu; &minus; &mu;<sub>&epsilon;=0</sub>| over the control "
       "steps, is set against &epsilon; D.</p>\n";
  if (!theory) {
    h << "<p class=\"bad\">No first-order prediction: " << html(printable(s.theory_failure)) << "</p>\n";
  } else {
    // Where it holds and where it breaks down, from the runs.
    h << "<p id=\"sweeps_holds\">Measured / predicted, ";
    double worst_own = 0, worst_all = 0;
    std::string worst_own_at, worst_all_at;
    for (const Sweep& w : s.sweeps) {
      if (w.id == "sweep_torque_limit") continue;
      h << w.factor_html << " (D = " << number("%.4g", w.D) << ", |e| largest at t = " << number("%.2f", w.D_time)
        << " s; " << w.theory_html << "): ";
      bool first = true;
      for (const SweepPoint& p : w.points) {
        const double r = point_ratio(p, w.own);
        if (!std::isfinite(r) || (w.own && p.epsilon == 0)) continue;
        h << (first ? "" : ", ") << number("%.4f", r) << " at " << html(p.label);
        first = false;
        const double all = point_ratio(p, false);
        if (w.own && std::abs(r - 1) > worst_own) worst_own = std::abs(r - 1), worst_own_at = w.factor_html + " at " + html(p.label);
        if (std::isfinite(all) && std::abs(all - 1) > worst_all)
          worst_all = std::abs(all - 1), worst_all_at = w.factor_html + " at " + html(p.label);
      }
      h << (w.own ? " (its own part); " : "; ");
    }
    h << "so the first order holds over these sweeps to " << number("%.2g", worst_own)
      << " for the factors' own parts (furthest from 1: " << worst_own_at << ") and to " << number("%.2g", worst_all)
      << " for the whole deviation (" << worst_all_at << "). A ratio leaves 1 with &epsilon;, as the next order does: "
         "the held torque's distance from 1 halves as dt does, the inertia error's grows with &delta;. The whole deviation's prediction is least accurate where the held torque's part and the factor's cancel in "
         "part (their maxima near the same time with opposite signs), the mixed term dt &middot; &epsilon;, second order, "
         "then not small against what is left. The bias's own part holds although the controller's attitude drifts by "
         "|b| t (0.1 rad in 100 s at 1e-3 rad/s): 0.1 rad is still a small angle.</p>\n";
    // The torque limit: the points below the threshold by their η = 1 − U_max/peak, the exponent
    // from the two nearest the threshold.
    std::vector<std::pair<double, double>> below;   // η, measured / predicted; and the measured values
    std::vector<std::pair<double, double>> measured_below;
    double above_max = 0;
    std::size_t above = 0;
    for (const Sweep& w : s.sweeps)
      if (w.id == "sweep_torque_limit")
        for (const SweepPoint& p : w.points) {
          if (!p.run) continue;
          const double eta = 1 - p.epsilon / s.peak_torque;
          if (eta > 0) {
            below.emplace_back(eta, point_ratio(p, false));
            measured_below.emplace_back(eta, p.run->max_mu_error);
          } else {
            above_max = std::max(above_max, p.run->max_mu_error), ++above;
          }
        }
    std::sort(below.begin(), below.end());
    std::sort(measured_below.begin(), measured_below.end());
    const bool at_start = s.peak_torque_time <= 1e-9 * std::max(1.0, s.saturated.duration);
    h << "<p id=\"sweeps_torque_theory\"><b>The torque limit</b> is not a small parameter: its first order is in the "
         "torque the limit removes, f(U) = limit(U) &minus; U (a = J<sup>&minus;1</sup> f), which vanishes identically "
         "while U<sub>max</sub> is above the exact transient's peak |U<sub>X</sub>| (<code>runtime/design/transient_peaks.hpp"
         "</code>: " << number("%.6g", s.peak_torque) << " N m at t = " << number("%.3f", s.peak_torque_time)
      << " s, <code>" << html(printable(s.saturated_path)) << "</code>'s start without its limit): the threshold. Above it "
         "there is no deviation at all: the " << above << " runs above it are off their reference form by at most "
      << number("%.1e", above_max) << ", the integrator's tolerance. Just below it, with &eta; = 1 &minus; "
         "U<sub>max</sub>/peak, the limit clips "
      << (at_start ? "from the start (the torque is largest at t = 0 and falls as the body turns) for a time &prop; &eta;"
                   : "around the peak for a time &prop; &radic;&eta;")
      << " by a torque &prop; &eta;, so the deviation grows as &eta;<sup>" << (at_start ? "2" : "3/2") << "</sup>";
    if (measured_below.size() >= 2 && measured_below[0].second > 0 && measured_below[1].second > 0)
      h << " (measured: exponent " << number("%.2f", std::log(measured_below[1].second / measured_below[0].second) /
                                                     std::log(measured_below[1].first / measured_below[0].first))
        << " between &eta; = " << number("%.3g", measured_below[0].first) << " and " << number("%.3g", measured_below[1].first) << ")";
    h << ". Measured / predicted ";
    for (std::size_t k = 0; k < below.size(); ++k)
      h << (k ? ", " : "") << number("%.4f", below[k].second) << " at &eta; = " << number("%.3g", below[k].first);
    h << ": the first order holds as &eta; &rarr; 0 and breaks down far below the threshold, where the clip holds for "
         "seconds and the loop leaves its transient (the file's own limit).</p>\n";
  }
  h << "<table id=\"sweeps_table\"><thead><tr><th>factor</th><th>value</th>"
       "<th>max |&mu; &minus; &mu;<sub>exact</sub>|</th><th>at t, s</th><th>final error, deg</th><th>max |U<sub>X</sub>|, "
       "N m</th><th>first-order prediction</th><th>measured / predicted</th><th>its own part: max |&mu; &minus; "
       "&mu;<sub>&epsilon;=0</sub>|</th><th>&epsilon; D</th><th>measured / predicted</th></tr></thead><tbody>\n";
  for (const Sweep& w : s.sweeps)
    for (const SweepPoint& p : w.points) {
      h << "<tr><td>" << w.factor_html << "</td><td>" << html(p.label) << "</td>";
      if (p.run) {
        h << "<td>" << number("%.3e", p.run->max_mu_error) << "</td><td>" << number("%.2f", p.run->max_mu_error_time)
          << "</td><td>" << number("%.3e", p.run->final_error_deg) << "</td><td>" << number("%.4g", p.run->max_torque) << "</td>";
        h << "<td>" << (std::isfinite(p.predicted) ? number("%.3e", p.predicted) : std::string("&mdash;"))
          << "</td><td class=\"ratio\">" << ratio_cell(p.run->max_mu_error, p.predicted) << "</td>";
        if (w.own)
          h << "<td>" << (std::isfinite(p.own_measured) ? number("%.3e", p.own_measured) : std::string("&mdash;"))
            << "</td><td>" << (std::isfinite(p.own_predicted) ? number("%.3e", p.own_predicted) : std::string("&mdash;"))
            << "</td><td class=\"ratio\">" << (p.epsilon == 0 ? std::string("&mdash;") : ratio_cell(p.own_measured, p.own_predicted))
            << "</td>";
        else
          h << "<td colspan=\"3\">the whole deviation (its &epsilon; = 0 is the exact transient)</td>";
      } else {
        h << "<td colspan=\"9\" class=\"bad\">" << html(printable(p.failure)) << "</td>";
      }
      h << "</tr>\n";
    }
  h << "</tbody></table>\n";
  for (const Sweep& w : s.sweeps) {
    std::size_t failed = 0;
    for (const SweepPoint& p : w.points) failed += p.run ? 0 : 1;
    h << "<figure id=\"" << html(w.id) << "\"><img src=\"" << html(url("plots/" + w.id + ".svg", true)) << "\" alt=\""
      << html(w.id) << "\"><figcaption>Max |&mu; &minus; &mu;<sub>exact</sub>| against the " << w.factor_html
      << ", measured and its first-order prediction"
      << (w.own ? std::string(", and the factor's own part beside &epsilon; D (D = ") + number("%.4g", w.D) + ")" : std::string())
      << (w.id == "sweep_torque_limit" ? std::string("; a prediction of 0 (above the threshold ") +
                                             number("%.4g", s.peak_torque) + " N m) is off the log axis"
                                       : std::string())
      << (failed ? ", " + std::to_string(failed) + " failed runs not plotted (see the table)" : std::string()) << ".</figcaption></figure>\n";
  }
  auto saturated = [](const SweepPoint& p) {
    return p.run ? number("%.1f s", p.run->saturated_time) + " of " + number("%g s", p.run->end_time) : html(printable(p.failure));
  };
  h << "<h3 id=\"sweep_slew_runs\">Saturated and unsaturated: the same start</h3>\n<p><code>" << html(printable(s.saturated_path))
    << "</code> and <code>" << html(printable(s.designed_path)) << "</code>: the same 170&deg; rest-to-rest slew on actuators "
       "limited to |U<sub>X</sub>| &le; 1 N m, the continuous law, each its file's duration.</p>\n"
       "<table id=\"sweeps_slew\"><thead><tr><th>file</th><th>gains</th><th>saturated time</th>"
       "<th>max |&mu; &minus; &mu;<sub>exact</sub>|</th><th>final error, deg</th><th>max |U<sub>X</sub>|, N m</th></tr></thead><tbody>\n";
  for (const auto& [path, c, p] : {std::make_tuple(&s.saturated_path, &s.saturated, &s.saturated_run),
                                   std::make_tuple(&s.designed_path, &s.designed, &s.designed_run)}) {
    h << "<tr><td>" << html(printable(*path)) << "</td><td>" << html(printable(c->setup.gains.describe())) << "</td>";
    if (p->run)
      h << "<td>" << number("%.1f s", p->run->saturated_time) << "</td><td>" << number("%.3e", p->run->max_mu_error)
        << "</td><td>" << number("%.3e", p->run->final_error_deg) << "</td><td>" << number("%.4g", p->run->max_torque) << "</td>";
    else
      h << "<td colspan=\"4\" class=\"bad\">" << html(printable(p->failure)) << "</td>";
    h << "</tr>\n";
  }
  h << "</tbody></table>\n<figure id=\"sweep_slew\"><img src=\"" << html(url("plots/sweep_slew.svg", true))
    << "\" alt=\"sweep_slew\"><figcaption>Error angle &phi;(t), log scale, of both runs: the critical gains saturated for "
    << saturated(s.saturated_run) << ", the designed gains for " << saturated(s.designed_run)
    << " (a failed run is not plotted).</figcaption></figure>\n";
  return h.str();
}

}  // namespace

CLI::App* add_report_command(CLI::App& app, ReportOptions& o) {
  CLI::App* r = app.add_subcommand("report", "one HTML page: proofs, errata, cross-check plots (gnuplot)");
  r->add_option("dir", o.dir,
                "directory to write (index.html, plots/, data/): built aside, then replaces DIR whole "
                "(new, empty or an earlier report only; never holding an input)")
      ->required();
  r->add_option("--law", o.laws, "only this law's proof and cases, by id or equations (repeatable)");
  r->add_option("--duration", o.duration, "simulated seconds per case (default 300)")->check(CLI::PositiveNumber);
  r->add_option("--witness-points", o.witness_points, "witness points per proof")->check(CLI::Range(1, 100000));
  r->add_option("--scenario", o.scenarios,
                 "also run and plot a scenario file, or every *.json of a directory (repeatable; "
                 "e.g. examples)");
  CLI::Option* campaign =
      r->add_option("--campaign", o.campaigns,
                    "also fly a Monte Carlo campaign file (as etalon montecarlo reads it) and summarize and plot its runs "
                    "(repeatable; e.g. examples/montecarlo-regular.json)");
  r->add_option("--campaign-runs", o.campaign_runs, "runs per law of every --campaign instead of the file's \"runs\"")
      ->check(CLI::Range(std::uint64_t{1}, campaign_envelope::max_runs))
      ->needs(campaign);
  r->add_flag("--sweeps", o.sweeps,
              "also the section \"The loop as flight has it\": examples/tumble-179.99deg-100hz.json of the source tree "
              "swept over controller rate, gyro noise and bias, inertia error, the saturated slew's start over its torque "
              "limit, each run beside its first-order prediction, and the saturated slew beside its designed twin (well "
              "under a second of CPU)");
  r->add_option("--errata-json", o.errata_json, "errata rows from `etalon errata --json FILE` instead of recomputing");
  return r;
}

int run_report(const ReportOptions& o, Verbosity verbosity) {
  // The caller's input first (an unknown law, a bad errata file), then the tool, then the work.
  CrosscheckScenario scenario = default_scenario();
  if (o.duration > 0) scenario.duration = o.duration;
  scenario.cases = cases_of(scenario, o.laws);   // an unknown law: std::invalid_argument naming it
  std::vector<ExampleRun> examples;
  std::vector<BaselineExample> baseline_examples;   // "law": "baseline:…" (baseline_examples.hpp)
  std::vector<std::string> inputs = o.scenarios;   // DIR is replaced whole: none of them in it
  for (const std::string& f : scenario_files(o.scenarios)) {   // a malformed file: named, exit 2
    ScenarioCase c = load_case(f, o.duration);
    if (c.baseline)
      baseline_examples.push_back({f, std::move(c), std::nullopt, std::nullopt, ""});
    else
      examples.push_back({f, safe_id("scenario_" + std::to_string(examples.size() + 1) + "_", fs::path(f).stem().string()),
                          std::move(c), std::nullopt, "", {}});
    inputs.push_back(f);
    if (const std::string csv = tracking_csv(f); !csv.empty()) inputs.push_back(csv);
  }
  std::vector<CampaignRun> campaigns;
  for (const std::string& f : o.campaigns) {   // a malformed file: named with its key, exit 2
    campaigns.push_back({f, safe_id("campaign_" + std::to_string(campaigns.size() + 1) + "_", fs::path(f).stem().string()),
                         load_campaign(f), {}, {}});
    CampaignFile& file = campaigns.back().file;
    if (o.campaign_runs > 0) file.runs = o.campaign_runs;
    inputs.insert(inputs.end(), file.inputs.begin(), file.inputs.end());
  }
  std::optional<SweepsRun> sweeps;
  if (o.sweeps) {   // the source tree's examples, loaded and checked now: a missing one is exit 2
    const fs::path examples = fs::path(o.source_root) / "examples";
    const std::string paths[] = {(examples / "tumble-179.99deg-100hz.json").string(),
                                 (examples / "saturated-slew.json").string(),
                                 (examples / "saturated-slew-designed.json").string()};
    for (const std::string& f : paths) {
      if (!fs::is_regular_file(f))
        throw std::invalid_argument("--sweeps: '" + f + "' is not a file (the source tree's examples)");
      inputs.push_back(f);
    }
    sweeps.emplace(SweepsRun{paths[0], paths[1], paths[2], load_case(paths[0]), load_case(paths[1]),
                             load_case(paths[2])});
    sweeps->base.output_interval = 1;
  }
  std::vector<symbolic::ErrataRow> errata_rows;
  if (!o.errata_json.empty()) {
    errata_rows = errata(o.errata_json);
    inputs.push_back(o.errata_json);
  }
  const fs::path final_dir = checked_report_dir(o.dir, inputs);
  const std::string gnuplot = find_gnuplot();
  if (gnuplot.empty()) {
    std::fprintf(stderr, "etalon report: gnuplot is not on PATH (Debian package gnuplot-nox; "
                         "scripts/install-deps installs it)\n");
    return kToolMissing;
  }
  // Everything is written into a temporary beside DIR, which replaces DIR at the end; an
  // exception on the way removes it and leaves DIR as it was.
  ReportDirectory out(final_dir);
  const fs::path& dir = out.work();
  for (const char* sub : {"plots", "data"})
    if (!fs::create_directory(dir / sub))
      throw std::runtime_error("cannot create '" + (dir / sub).string() + "'");
  if (o.errata_json.empty()) {
    Progress progress("report errata", 1, verbosity);
    progress.begin("every numbered formula of secs. 1, 2, 5");
    errata_rows = errata("");
    progress.end(std::to_string(errata_rows.size()) + " rows");
  }
  const std::vector<ProofRow> proof_rows = proofs(o.laws, o.witness_points, verbosity);
  // The mathematics typeset offline (math_render.hpp) and the traceability matrix of the source tree.
  const bool have_katex = copy_katex(dir);
  std::vector<EquationTrace> trace_rows;
  if (fs::is_directory(fs::path(o.source_root) / "symbolic") && fs::is_directory(fs::path(o.source_root) / "tests"))
    trace_rows = trace_matrix(o.source_root, errata_rows);

  std::vector<CrosscheckResult> results;
  std::string script;
  {
    Progress progress("report crosscheck", scenario.cases.size(), verbosity);
    const std::shared_ptr<const ProgramMotion> program = program_motion(scenario);
    for (const CrosscheckCase& c : scenario.cases) {
      progress.begin(std::string(c.law.id()) + " " + c.regime);
      results.push_back(run_crosscheck_case(scenario, c));
      const CrosscheckResult& r = results.back();
      const std::string name = safe_id("", r.law + "_" + r.regime);
      const std::string data = "data/" + name + ".dat";
      write_trace(trace_of(r), *program, c.law, name, dir / data);
      script += plot_script({{data, "Simbody"}}, "plots/" + name + ".svg",
                            r.law + " " + r.equations + ", " + r.regime + ", from " +
                                number("%.0f", r.initial_error_deg) + " deg",
                            c.law.inertial_error() ? "δω_X" : "Δω_X");
      progress.end(number("max |mu - mu_exact| %.3e", r.max_mu_error));
    }
  }
  if (!baseline_examples.empty()) {
    Progress progress("report baseline examples", baseline_examples.size(), verbosity);
    for (BaselineExample& e : baseline_examples) {
      progress.begin(e.c.law_name());
      fly_baseline_example(e);
      progress.end(e.passed() ? "ok" : "FAILED");
    }
  }
  if (!examples.empty()) {
    Progress progress("report examples", examples.size(), verbosity);
    for (ExampleRun& e : examples) {
      progress.begin(e.id);
      const Law& law = e.c.setup.law;
      std::vector<std::pair<std::string, std::string>> runs;
      try {
        e.runtime = simulate_case(e.c);
        const std::string data = "data/" + e.id + "_runtime.dat";
        write_trace(trace_of(*e.runtime), *e.c.program, law, e.id + " runtime", dir / data);
        runs.emplace_back(data, e.c.rate_hz > 0 ? "runtime, OnboardController at " + number("%g", e.c.rate_hz) + " Hz"
                                                : std::string("runtime closed loop"));
      } catch (const ControllerDivergence& d) {
        e.divergence = d.what();
      }
      e.simbody = crosscheck_on_simbody(e.c);
      const std::string data = "data/" + e.id + "_simbody.dat";
      write_trace(trace_of(e.simbody), *e.c.program, law, e.id + " Simbody", dir / data);
      runs.emplace_back(data, "Simbody, continuous law");
      // The title names the id; the file's name is the caller's, for the page only.
      script += plot_script(runs, "plots/" + e.id + ".svg", e.id + ": " + law.id() + " " + law.equations(),
                            law.inertial_error() ? "δω_X" : "Δω_X");
      progress.end(e.passed() ? "ok" : "FAILED");
    }
  }
  if (!campaigns.empty()) {
    Progress progress("report campaigns", campaigns.size(), verbosity);
    const int threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    for (CampaignRun& c : campaigns) {
      const Campaign& campaign = c.file.campaign;
      progress.begin(c.id + ", " + std::to_string(c.file.runs) + " runs x " + std::to_string(campaign.laws.size()) + " laws");
      c.results = run_campaign(campaign, run_indices(c.file.runs), threads);
      std::vector<std::string> legends;
      std::vector<std::vector<double>> settling, torque, deviation;
      for (std::size_t l = 0; l < campaign.laws.size(); ++l) {
        c.summaries.push_back(summarize(c.results.by_law[l], c.file.confidence));
        legends.push_back(campaign_law_legend(campaign.laws[l]));  // generated text
        settling.emplace_back(), torque.emplace_back(), deviation.emplace_back();
        for (const RunResult& r : c.results.by_law[l]) {
          if (!r.flown()) continue;
          if (std::isfinite(r.settling_time)) settling.back().push_back(r.settling_time);   // never settled: counted
          if (std::isfinite(r.peak_torque)) torque.back().push_back(r.peak_torque);
          if (std::isfinite(r.max_mu_error) && r.max_mu_error > 0) deviation.back().push_back(r.max_mu_error);
        }
      }
      // The files and the titles name the id only; the file's name is the caller's, for the page.
      const std::string base = "data/" + c.id;
      write_histogram(histogram(settling, false), c.id + " settling time", dir / (base + "_settling.dat"));
      write_histogram(histogram(torque, false), c.id + " peak torque", dir / (base + "_torque.dat"));
      write_histogram(histogram(deviation, true), c.id + " max mu deviation", dir / (base + "_mu_error.dat"));
      write_phi0_fractions(c.summaries, c.id + " converged fraction", dir / (base + "_phi0.dat"));
      const std::string counts = "set yrange [0:*]\n";
      script += campaign_plot(base + "_settling.dat", "plots/" + c.id + "_settling.svg", c.id + ": settling time",
                              "settling time, s", "runs", legends, counts, "steps");
      script += campaign_plot(base + "_torque.dat", "plots/" + c.id + "_torque.svg", c.id + ": peak torque",
                              "max |U_X|, N m", "runs", legends, counts, "steps");
      script += campaign_plot(base + "_mu_error.dat", "plots/" + c.id + "_mu_error.svg",
                              c.id + ": max deviation from the exact transient", "max |μ − μ_{exact}| (log scale)", "runs",
                              legends, counts + "set logscale x\nset format x '10^{%L}'\n", "steps");
      script += campaign_plot(base + "_phi0.dat", "plots/" + c.id + "_phi0.svg", c.id + ": converged fraction by initial error angle",
                              "φ_0, deg (10 deg bins)", "converged fraction of the flown runs", legends,
                              "set xrange [0:180]\nset yrange [0:1.05]\nset xtics 0,30,180\n", "linespoints pt 7 ps 0.6");
      c.nominal = fly_nominal(c.file, c.id, dir, script);
      progress.end(c.passed() ? "every flown run converged" : "NOT every flown run converged");
    }
  }
  if (sweeps) run_sweeps(*sweeps, dir, script, verbosity);   // a finding: never the report's failure
  {
    std::ofstream f(dir / "plots.gp");
    if (!(f << script)) throw std::runtime_error("cannot write '" + (dir / "plots.gp").string() + "'");
  }
  run_gnuplot(gnuplot, dir.string(), "plots.gp", "gnuplot.log");

  bool ok = true;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
    << "<title>etalon report</title>\n" << katex_head(have_katex) << "<style>body{font-family:sans-serif;margin:2em;max-width:1100px}"
       "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:2px 6px;"
       "font-size:90%}#errata td:nth-child(-n+3){white-space:nowrap}"
       "#errata td:last-child{overflow-wrap:anywhere}.note{font-size:80%;color:#555}th{background:#eee}.bad{color:#b00;font-weight:bold}img{max-width:100%}img.thumb{max-width:32%;margin-right:1%}"
       "</style></head><body>\n<h1>etalon report</h1>\n"
    << "<p>Chelnokov (2002), part 2: every law proved by computer algebra, its generated kernel "
       "closed around Simbody's rigid body and compared with the exact transient of its reference "
       "form.</p>\n";
  // Contents: every section of the page, then one section per law joining its proof, its prints
  // (the errata rows of its equations) and its cross-check figures.
  h << "<nav id=\"contents\"><h2>Contents</h2><ol><li><a href=\"#proofs_section\">Proofs</a></li>"
       "<li><a href=\"#laws\">Laws, one by one</a></li><li><a href=\"#errata_section\">Errata</a></li>";
  if (!trace_rows.empty()) h << "<li><a href=\"#traceability_matrix\">Traceability</a></li>";
  h << "<li><a href=\"#crosscheck_section\">Cross-check on Simbody</a></li>";
  if (!examples.empty() || !baseline_examples.empty()) h << "<li><a href=\"#examples_section\">Example scenarios</a></li>";
  if (!campaigns.empty()) h << "<li><a href=\"#campaigns_section\">Monte Carlo campaigns</a></li>";
  if (sweeps) h << "<li><a href=\"#flight\">The loop as flight has it</a></li>";
  h << "</ol></nav>\n";
  h << "<h2 id=\"proofs_section\">Proofs</h2>\n<table id=\"proofs\"><thead><tr><th>law</th><th>equations</th>"
       "<th>reference form</th><th>seconds</th><th>witness points (zero residual)</th><th>verdict</th>"
       "</tr></thead><tbody>\n";
  for (const ProofRow& p : proof_rows) {
    ok = ok && p.proved;
    h << "<tr><td>" << html(p.id) << "</td><td>" << html(p.equations) << "</td><td>" << reference_form_html(errata_rows, p.form)
      << "</td><td>" << number("%.2f", p.seconds) << "</td><td>" << p.agreeing << "/" << p.witness_points
      << "</td><td" << (p.proved ? ">proved" : " class=\"bad\">NOT proved") << "</td></tr>\n";
  }
  h << "</tbody></table>\n<h2 id=\"laws\">Laws, one by one</h2>\n";
  for (const ProofRow& p : proof_rows) {
    h << "<section id=\"" << html("law_section_" + p.id) << "\"><h3>" << html(p.id + " " + p.equations) << "</h3>\n<p>Proof: "
      << (p.proved ? "proved" : "<span class=\"bad\">NOT proved</span>") << ", reference form " << html(p.form) << ", "
      << p.agreeing << "/" << p.witness_points << " witness points, " << number("%.2f", p.seconds) << " s. Prints:";
    const std::vector<std::string> own = cited_equations(p.equations);
    std::set<std::string> linked;
    for (const symbolic::ErrataRow& r : errata_rows) {
      const bool mine = r.source == p.id || std::find(own.begin(), own.end(), r.equation) != own.end();
      if (!mine || !linked.insert(r.equation + r.status).second) continue;
      h << " <a href=\"#" << errata_anchor(r.equation) << "\">" << html(r.equation) << "</a> "
        << (r.status == "agrees" ? html(r.status) : "<span class=\"bad\">" + html(r.status) + "</span>") << ";";
    }
    h << " Cross-check:";
    for (const CrosscheckResult& r : results)
      if (r.law == p.id)
        h << " <a href=\"#" << html(safe_id("", r.law + "_" + r.regime)) << "\">" << html(r.regime) << "</a> "
          << number("%.1e", r.max_mu_error) << (r.passed() ? "" : " <span class=\"bad\">EXCEEDS</span>") << ";";
    h << "</p>\n";
    for (const CrosscheckResult& r : results)
      if (r.law == p.id) {
        const std::string name = safe_id("", r.law + "_" + r.regime);
        h << "<img class=\"thumb\" src=\"" << html(url("plots/" + name + ".svg", true)) << "\" alt=\"" << html(name) << "\">";
      }
    h << "</section>\n";
  }
  h << "<h2 id=\"errata_section\">Errata</h2>\n<p>Each numbered formula of secs. 1, 2, 5 against the "
       "derivation (an erratum is a finding, not a failure).</p>\n" << errata_table_html(errata_rows);
  if (!trace_rows.empty())
    h << "<h2 id=\"traceability_matrix\">Traceability</h2>\n<p>Each numbered equation to the code implementing it, "
         "its errata status, its generated kernel, its runtime entry and the tests citing it (etalon trace).</p>\n"
      << traceability_html(trace_rows);
  h << "<h2 id=\"crosscheck_section\">Cross-check on Simbody</h2>\n<p>" << results.size() << " cases, "
    << number("%.0f", scenario.duration) << " s each, tolerance " << number("%.1e", scenario.mu_tolerance)
    << " on max |&mu;<sub>sim</sub> &minus; &mu;<sub>exact</sub>|.</p>\n<table id=\"crosscheck\"><thead>"
       "<tr><th>law</th><th>equations</th><th>regime</th><th>initial error, deg</th><th>max |&mu;<sub>sim"
       "</sub> &minus; &mu;<sub>exact</sub>|</th><th>steps</th><th>verdict</th></tr></thead><tbody>\n";
  for (const CrosscheckResult& r : results) {
    ok = ok && r.passed();
    h << "<tr><td><a href=\"#" << url(safe_id("", r.law + "_" + r.regime)) << "\">" << html(r.law) << "</a></td><td>"
      << html(r.equations) << "</td><td>" << html(r.regime) << "</td><td>" << number("%.0f", r.initial_error_deg)
      << "</td><td>" << number("%.3e", r.max_mu_error) << "</td><td>" << r.steps << "</td><td"
      << (r.passed() ? ">within tolerance" : " class=\"bad\">EXCEEDS TOLERANCE") << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
  for (const CrosscheckResult& r : results) {
    const std::string name = safe_id("", r.law + "_" + r.regime);
    h << "<h3 id=\"" << html(name) << "\">" << html(r.law + " " + r.equations + ", " + r.regime)
      << "</h3>\n<img src=\"" << html(url("plots/" + name + ".svg", true)) << "\" alt=\"" << html(name)
      << ": error angle, rate error, torque, deviation from the exact transient\">\n";
  }
  if (!examples.empty()) {
    h << "<h2 id=\"examples_section\">Example scenarios</h2>\n<p>Each scenario file run by the runtime closed loop (as <code>etalon "
         "simulate</code>: the continuous law, or the OnboardController at the file's rate) and on Simbody (as "
         "<code>etalon crosscheck SCENARIO</code>: the continuous law), both against the exact transient of "
         "the law's reference form, judged by the file's <code>mu_tolerance</code>.</p>\n<table id=\"examples\">"
         "<thead><tr><th>example</th><th>law</th><th>controller</th><th>duration, s</th><th>final error, deg"
         "</th><th>max |U<sub>X</sub>|, N m</th><th>max |&mu; &minus; &mu;<sub>exact</sub>| runtime</th>"
         "<th>max |&mu; &minus; &mu;<sub>exact</sub>| Simbody</th><th>tolerance</th><th>verdict</th></tr>"
         "</thead><tbody>\n";
    for (const ExampleRun& e : examples) {
      ok = ok && e.passed();
      const Law& law = e.c.setup.law;
      h << "<tr><td><a href=\"#" << html(url(e.id)) << "\">" << html(printable(e.path)) << "</a></td><td>"
        << html(std::string(law.id()) + " " + law.equations()) << "</td><td>"
        << (e.c.rate_hz > 0 ? number("%g Hz", e.c.rate_hz) : std::string("continuous")) << "</td><td>"
        << number("%g", e.c.duration) << "</td>";
      if (e.runtime)
        h << "<td>" << number("%.3e", e.runtime->final_error_deg) << "</td><td>" << number("%.4g", e.runtime->max_torque)
          << "</td><td>" << number("%.3e", e.runtime->max_mu_error) << "</td>";
      else
        h << "<td colspan=\"3\" class=\"bad\">diverged: " << html(e.divergence) << "</td>";
      h << "<td>" << number("%.3e", e.simbody.max_mu_error) << "</td><td>" << number("%.1e", e.c.mu_tolerance)
        << "</td><td" << (e.passed() ? ">within tolerance" : " class=\"bad\">FAILED") << "</td></tr>\n";
    }
    h << "</tbody></table>\n";
    for (const ExampleRun& e : examples) {
      h << "<h3 id=\"" << html(e.id) << "\">" << html(printable(e.path)) << "</h3>\n<p>"
        << html(printable(e.c.spec.description, true)) << "</p>\n<img src=\"" << html(url("plots/" + e.id + ".svg", true))
        << "\" alt=\"" << html(e.id)
        << ": error angle, rate error, torque, deviation from the exact transient\">\n";
    }
  }
  if (!baseline_examples.empty()) {
    if (examples.empty()) h << "<h2 id=\"examples_section\">Example scenarios</h2>\n";
    std::vector<std::string> shown;
    for (BaselineExample& e : baseline_examples) {
      ok = ok && e.passed();
      shown.push_back(printable(e.path));
    }
    h << baseline_examples_html(baseline_examples, shown);
  }
  if (!campaigns.empty()) {
    h << "<h2 id=\"campaigns_section\">Monte Carlo campaigns</h2>\n<p>Each campaign file is flown as <code>etalon montecarlo CAMPAIGN --runs N</code> "
         "flies it: every law the same dispersed runs, judged by the file's criteria. Percentiles are nearest-rank over "
         "the flown runs; a run that never settled has an infinite settling time (&infin;). The statement is the "
         "one-sided Clopper&ndash;Pearson lower bound on the converged probability at the file's confidence "
         "(with no failure in N runs, p = (1 &minus; C)<sup>1/N</sup>).</p>\n";
    for (const CampaignRun& c : campaigns) {
      // A campaign's failures are its finding (the singular laws' region near 180°), shown on the
      // page; they do not make the report fail.
      h << "<h3 id=\"" << html(c.id) << "\">" << html(printable(c.path)) << "</h3>\n<p>" << html(printable(describe(c.file)))
        << "; " << c.file.runs << " runs per law, seed " << c.file.campaign.seed << ", "
        << number("%.2f", c.results.wall_s) << " s wall.</p>\n<table id=\"" << html(c.id + "_laws")
        << "\"><thead><tr><th>law</th><th>equations</th><th>runs</th><th>flown</th><th>converged</th>"
           "<th>converged fraction</th><th>refused</th><th>settling p50, s</th><th>settling p99, s</th>"
           "<th>settling max, s</th><th>peak |U<sub>X</sub>| p99, N m</th><th>max |&mu; &minus; &mu;<sub>exact</sub>| "
           "max</th><th>statement</th></tr></thead><tbody>\n";
      for (std::size_t l = 0; l < c.summaries.size(); ++l) {
        const LawSummary& s = c.summaries[l];
        const CampaignLaw& law = c.file.campaign.laws[l];
        h << "<tr><td>" << html(law.name()) << "</td><td>" << html(law.baseline ? "baseline (not proved)" : law.equations())
          << "</td><td>" << s.runs
          << "</td><td>" << s.flown << "</td><td" << (s.converged == s.flown ? ">" : " class=\"bad\">") << s.converged
          << "</td><td>" << number("%.6f", s.converged_fraction) << "</td><td>" << s.refused << "</td><td>"
          << percentile(s.settling_time, 0, "%.4g") << "</td><td>" << percentile(s.settling_time, 2, "%.4g")
          << "</td><td>" << percentile(s.settling_time, 4, "%.4g") << "</td><td>" << percentile(s.peak_torque, 2, "%.4g")
          << "</td><td>" << (law.baseline ? std::string("&ndash; (no exact transient)") : percentile(s.max_mu_error, 4, "%.3e"))
          << "</td><td>" << html(reviewer_statement(s)) << "</td></tr>\n";
      }
      h << "</tbody></table>\n";
      h << "<p>Side by side: what each law predicts of its own transient, and what it flew.</p>\n"
        << comparison_html(c.file, c.summaries, c.nominal, c.id);
      const auto& by_law = c.results.by_law;
      auto runs_where = [&](auto pred) {
        return [&, pred](std::size_t l) {
          std::uint64_t n = 0;
          for (const RunResult& r : by_law[l])
            if (r.flown() && pred(r)) ++n;
          return n;
        };
      };
      std::uint64_t refused = 0;
      for (const LawSummary& s : c.summaries) refused += s.refused;
      const std::string refusals =
          refused ? " Refused runs (never flown) are in no figure: " +
                        per_law(c, [&](std::size_t l) { return c.summaries[l].refused; }) + " runs." : std::string();
      const std::pair<const char*, std::string> figures[] = {
          {"settling", "Settling time (the first time after which &phi; stays under " +
                           number("%g", c.file.campaign.criteria.settle_deg) + "&deg;) of the flown runs. Never settled, "
                           "not plotted: " + per_law(c, runs_where([](const RunResult& r) { return !std::isfinite(r.settling_time); })) + "."},
          {"torque", "Peak torque max |U<sub>X</sub>| of the flown runs."},
          {"mu_error", "Max |&mu; &minus; &mu;<sub>exact</sub>| of the flown runs, log-spaced bins. Zero (not on the log axis), "
                       "not plotted: " + per_law(c, runs_where([](const RunResult& r) { return !(r.max_mu_error > 0); })) + "."},
          {"phi0", "Converged fraction of the flown runs in each 10&deg; bin of the initial error angle &phi;<sub>0</sub> "
                   "(no point where no run of the bin flew)."}};
      for (const auto& [name, caption] : figures) {
        const std::string file = c.id + "_" + name;
        h << "<figure id=\"" << html(file) << "\"><img src=\"" << html(url("plots/" + file + ".svg", true)) << "\" alt=\""
          << html(file) << "\"><figcaption>" << caption << refusals << "</figcaption></figure>\n";
      }
    }
  }
  if (sweeps) h << sweeps_html(*sweeps);
  h << katex_render_script(have_katex) << "</body></html>\n";
  {
    std::ofstream f(dir / "index.html");
    if (!(f << h.str())) throw std::runtime_error("cannot write '" + (dir / "index.html").string() + "'");
  }
  out.publish();
  const std::string page = (final_dir / "index.html").string();
  std::printf("report: %zu proofs, %zu errata rows, %zu cross-check cases, %zu example scenarios%s, %zu campaigns%s%s\n",
              proof_rows.size(), errata_rows.size(), results.size(), examples.size(),
              baseline_examples.empty() ? "" : (" (and " + std::to_string(baseline_examples.size()) + " of baselines)").c_str(),
              campaigns.size(),
              sweeps ? number(", sweeps (%.2f s CPU)", sweeps->cpu_s).c_str() : "",
              ok ? "" : " (SOMETHING FAILED: see the page)");
  std::printf("report: %s\n", page.c_str());
  return ok ? kOk : kCheckFailed;
}

}  // namespace etalon::app
