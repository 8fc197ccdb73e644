#include "app/verbs/montecarlo_command.hpp"

#include "app/cli/exit_status.hpp"
#include "app/cli/output_files.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"
#include "etalon/runtime/campaign/campaign_file.hpp"
#include "etalon/runtime/campaign/dispersion.hpp"
#include "etalon/runtime/scenario/case_scenario.hpp"
#include "verify/scenario_crosscheck.hpp"
#include "app/verbs/case_commands.hpp"
#include "etalon/runtime/campaign/campaign_summary.hpp"
#include "etalon/runtime/campaign/distributed_campaign.hpp"
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

namespace etalon::app {

namespace {

using nlohmann::json;
namespace ce = campaign_envelope;

struct MontecarloOptions {
  std::string campaign, json_path, csv, law;
  std::uint64_t runs = 0, seed = 0, replay = 0;
  int threads = 0;
  std::size_t lanes = 0;
  bool dry_run = false;
  std::vector<double> plan;
  CLI::Option *o_runs = nullptr, *o_seed = nullptr, *o_threads = nullptr, *o_lanes = nullptr, *o_json = nullptr, *o_csv = nullptr,
              *o_replay = nullptr, *o_law = nullptr, *o_plan = nullptr;
};

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json percentiles_json(const Percentiles& p) {
  json values = json::array();
  for (double v : p.values) values.push_back(finite_or_null(v));
  return {{"count", p.count}, {"values", values}};
}

json summary_json(const LawSummary& s) {
  json bins = json::array();
  for (const AngleBin& b : s.phi0_bins)
    if (b.runs)
      bins.push_back({{"phi0_deg", {b.lo_deg, b.lo_deg + 10}}, {"runs", b.runs}, {"refused", b.refused},
                      {"failures", b.failures},
                      {"failure_rate", b.runs > b.refused ? finite_or_null(static_cast<double>(b.failures) / static_cast<double>(b.runs - b.refused)) : json(nullptr)}});
  return {{"runs", s.runs}, {"flown", s.flown}, {"converged", s.converged}, {"not_converged", s.not_converged},
          {"failed", s.failed}, {"refused", s.refused}, {"converged_fraction", s.converged_fraction},
          {"confidence", s.confidence}, {"converged_lower_bound", s.converged_lower_bound},
          {"statement", reviewer_statement(s)},
          {"percentile_levels", Percentiles::levels},
          {"settling_time_s", percentiles_json(s.settling_time)}, {"peak_rate_rad_s", percentiles_json(s.peak_rate)},
          {"peak_torque_n_m", percentiles_json(s.peak_torque)}, {"max_mu_error", percentiles_json(s.max_mu_error)},
          {"final_error_deg", percentiles_json(s.final_error_deg)},
          {"predicted_settling_time_s", percentiles_json(s.predicted_settling_time)},
          {"max_phi_deviation_deg", percentiles_json(s.max_phi_deviation_deg)},
          {"sign_switches", percentiles_json(s.sign_switches)},
          {"saturated_runs", s.saturated}, {"saturated_time_s", percentiles_json(s.saturated_time)},
          {"worst_runs", {{"settling_time", s.worst_settling}, {"peak_torque", s.worst_torque}, {"max_mu_error", s.worst_mu_error}}},
          {"phi0_bins", bins}};
}

// Up to `n` runs that did not converge, with their messages.
json failures_json(const std::vector<RunResult>& runs, std::size_t n = 20) {
  json out = json::array();
  for (const RunResult& r : runs) {
    if (r.outcome == RunOutcome::converged) continue;
    if (out.size() == n) break;
    out.push_back({{"run", r.run}, {"outcome", to_string(r.outcome)}, {"phi0_deg", r.phi0_deg},
                   {"final_error_deg", r.final_error_deg}, {"message", r.message}});
  }
  return out;
}

std::string csv_text(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : c == '\n' || c == '\r' ? std::string(" ") : std::string(1, c);
  return out + "\"";
}

void write_runs_csv(const std::string& path, const Campaign& c, const CampaignResults& r) {
  write_text_file(path, [&](std::FILE* f) {
    // max_mu_error is empty for a baseline (no exact transient); "baseline" is 1 for one.
    std::fputs("law,baseline,run,outcome,phi0_deg,rate0,settling_time,predicted_settling_time,peak_rate,peak_torque,"
               "max_mu_error,max_phi_deviation_deg,final_error_deg,final_rate,end_time,samples,saturated_time,sign_switches,"
               "message\n", f);
    for (std::size_t l = 0; l < c.laws.size(); ++l)
      for (const RunResult& x : r.by_law[l]) {
        const bool baseline = c.laws[l].baseline.has_value();
        char mu[32] = "";
        if (!baseline) std::snprintf(mu, sizeof mu, "%.17g", x.max_mu_error);
        std::fprintf(f, "%s,%d,%llu,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s,%.17g,%.17g,%.17g,%.17g,%llu,%.17g,%llu,%s\n",
                     c.laws[l].law_name().c_str(), baseline ? 1 : 0, static_cast<unsigned long long>(x.run),
                     to_string(x.outcome), x.phi0_deg, x.rate0, x.settling_time, x.predicted_settling_time, x.peak_rate,
                     x.peak_torque, mu, x.max_phi_deviation_deg, x.final_error_deg, x.final_rate, x.end_time,
                     static_cast<unsigned long long>(x.samples), x.saturated_time,
                     static_cast<unsigned long long>(x.sign_switches), csv_text(x.message).c_str());
      }
  });
}

// The campaign's options: the file's, then the command line's.
void apply_options(const MontecarloOptions& o, CampaignFile& f) {
  if (o.o_runs->count()) f.runs = o.runs;
  if (o.o_seed->count()) f.campaign.seed = o.seed;
  const std::uint64_t flown = f.runs * f.campaign.laws.size();
  if (flown > ce::max_flown)
    throw std::invalid_argument(std::string(o.o_runs->count() ? "option --runs " : "key \"runs\" ") + std::to_string(f.runs) +
                                " x " + std::to_string(f.campaign.laws.size()) + " laws = " + std::to_string(flown) +
                                " runs exceed the envelope's " + std::to_string(ce::max_flown) + " (every result is kept for the summary)");
  if (o.o_runs->count()) require_campaign_budget(f, f.runs, "option --runs");
  if (o.o_replay->count() && o.replay >= f.runs)
    throw std::invalid_argument("option --replay " + std::to_string(o.replay) + " is no run of this campaign (runs 0 to " +
                                std::to_string(f.runs - 1) + ")");
}

std::size_t replay_law(const MontecarloOptions& o, const CampaignFile& f) {
  const auto& laws = f.campaign.laws;
  std::string ids;
  for (const RunSpec& l : laws) ids += (ids.empty() ? "" : ", ") + l.law_name();
  if (!o.o_law->count()) {
    if (laws.size() == 1) return 0;
    throw std::invalid_argument("option --replay needs --law: the campaign flies " + ids);
  }
  for (std::size_t i = 0; i < laws.size(); ++i)
    if (o.law == laws[i].law_name() || (!laws[i].baseline && o.law == laws[i].setup.law.equations())) return i;
  throw std::invalid_argument("option --law '" + terminal_text(o.law) + "' is no law of the campaign (" + ids + ")");
}

// --replay K: the run flown alone, its samples every output_interval, and its figures (the
// campaign's own reduction of the same run, so they equal the campaign's record of it).
int replay(const MontecarloOptions& o, const CampaignFile& f, OutputFiles& out, const std::string& csv,
           const std::string& json_file) {
  const Campaign& c = f.campaign;
  const std::size_t law = replay_law(o, f);
  const DrawOrRefusal d = draw_or_refuse(c, o.replay);
  const RunResult figures = d.draw ? fly_run(c, law, *d.draw) : RunResult{o.replay, RunOutcome::refused, d.refusal};
  const bool baseline = c.laws[law].baseline.has_value();
  std::printf("replay: run %llu of %s%s: %s", static_cast<unsigned long long>(o.replay), c.laws[law].law_name().c_str(),
              baseline ? " (classical baseline, not proved)" : "", to_string(figures.outcome));
  if (figures.flown()) {
    std::printf(", phi0 %.4g deg, settling %.4g s (predicted %.4g s%s), peak |U_X| %.4g N m", figures.phi0_deg,
                figures.settling_time, figures.predicted_settling_time, baseline ? ", linearized" : ", exact",
                figures.peak_torque);
    if (!baseline) std::printf(", max |mu - mu_exact| %.3e", figures.max_mu_error);
    std::printf(", final error %.3e deg", figures.final_error_deg);
  }
  std::printf("%s%s\n", figures.message.empty() ? "" : ": ", terminal_text(figures.message, 400).c_str());
  // The rows of the same flight the figures come from (fly_run keeps them when asked).
  FlownRun run;
  bool have_samples = false;
  if (figures.flown() && figures.outcome != RunOutcome::failed) {
    fly_run(c, law, *d.draw, &run);
    have_samples = true;
  }
  if (!csv.empty()) {
    if (have_samples && baseline) write_baseline_csv(run, csv);
    else if (have_samples) write_simulated_csv(run, csv);
    else out.discard(o.csv);
  }
  if (!json_file.empty())
    write_json_file(json_file, {{"campaign", f.path}, {"seed", c.seed}, {"run", o.replay}, {"law", c.laws[law].law_name()},
                                {"baseline", baseline},
                                {"predicted_settling_time_s", finite_or_null(figures.predicted_settling_time)},
                                {"prediction", baseline ? "small-angle linearization (not an exact transient)" : "exact transient"},
                                {"max_phi_deviation_deg", figures.max_phi_deviation_deg},
                                {"outcome", to_string(figures.outcome)}, {"message", figures.message},
                                {"phi0_deg", figures.phi0_deg}, {"rate0", figures.rate0},
                                {"settling_time_s", finite_or_null(figures.settling_time)}, {"peak_rate_rad_s", figures.peak_rate},
                                {"peak_torque_n_m", figures.peak_torque},
                                {"max_mu_error", baseline ? json(nullptr) : json(figures.max_mu_error)},
                                {"final_error_deg", figures.final_error_deg}, {"saturated_time_s", figures.saturated_time},
                                {"samples", run.samples.size()}});
  out.commit();
  return figures.outcome == RunOutcome::converged ? kOk : kCheckFailed;
}

// --dry-run: the draws, and whether each reached the run built from it.
int dry_run(const CampaignFile& f, OutputFiles& out, const std::string& csv, const std::string& json_file) {
  const Campaign& c = f.campaign;
  struct Check { std::uint64_t checked = 0, mismatched = 0; };
  std::map<std::string, Check> checks;
  auto check = [&](const std::string& name, double drawn, double used) {
    Check& k = checks[name];
    ++k.checked;
    if (!(std::abs(drawn - used) <= 1e-9 * std::max(1.0, std::abs(drawn)))) ++k.mismatched;
  };
  std::FILE* file = csv.empty() ? nullptr : std::fopen(csv.c_str(), "w");
  if (!csv.empty() && !file) throw std::runtime_error("cannot write " + csv);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> guard(file, [](std::FILE* p) { return p ? std::fclose(p) : 0; });
  if (file) {
    std::fputs("law,run", file);  // then every registered dispersion's columns (dispersion.hpp)
    for (const std::string& column : dry_run_columns(c.dispersions)) std::fprintf(file, ",%s", column.c_str());
    std::fputs(",refusal\n", file);
  }
  std::uint64_t refused = 0;
  for (std::uint64_t k = 0; k < f.runs; ++k) {
    const DrawOrRefusal d = draw_or_refuse(c, k);
    for (std::size_t law = 0; law < c.laws.size(); ++law) {
      std::optional<RunSpec> rc;
      std::string refusal = d.refusal;
      if (d.draw) {
        try {
          rc.emplace(build_run(c, law, *d.draw));
        } catch (const std::exception& e) {
          refusal = e.what();
        }
      }
      if (!rc) ++refused;
      if (rc)  // what the plant and the law were given, against the draw: each dispersion's checks
        for (const Dispersion* x : registered_dispersions()) x->check_reached(c, law, *d.draw, *rc, check);
      if (file) {
        const RunDraw x = d.draw ? *d.draw : RunDraw{};
        std::fprintf(file, "%s,%llu", c.laws[law].law_name().c_str(), static_cast<unsigned long long>(k));
        for (const std::string& cell : dry_run_cells(c.dispersions, x, rc ? &*rc : nullptr)) std::fprintf(file, ",%s", cell.c_str());
        std::fprintf(file, ",%s\n", csv_text(refusal).c_str());
      }
    }
  }
  if (file) {
    const bool failed = std::ferror(file) != 0;
    if (std::fclose(guard.release()) != 0 || failed) throw std::runtime_error("error writing " + csv);
  }
  bool all = true;
  json reached = json::object();
  std::printf("dry run: %llu runs x %zu laws drawn, %llu refused before flying\n", static_cast<unsigned long long>(f.runs),
              c.laws.size(), static_cast<unsigned long long>(refused));
  for (const auto& [name, k] : checks) {
    all = all && k.mismatched == 0;
    reached[name] = {{"checked", k.checked}, {"mismatched", k.mismatched}};
    std::printf("  %-28s %llu runs checked, %s\n", name.c_str(), static_cast<unsigned long long>(k.checked),
                k.mismatched ? (std::to_string(k.mismatched) + " did NOT reach the run").c_str() : "every drawn value reached the run");
  }
  if (!json_file.empty())
    write_json_file(json_file, {{"campaign", f.path}, {"seed", c.seed}, {"runs", f.runs}, {"dry_run", true},
                                {"refused", refused}, {"dispersions_reached", reached}});
  out.commit();
  return all ? kOk : kCheckFailed;
}

int run_montecarlo(const MontecarloOptions& o, const MpiSession& mpi) {
  if (o.o_plan->count()) {
    if (!o.campaign.empty()) throw std::invalid_argument("option --plan takes no campaign file");
    const std::uint64_t n = runs_needed(o.plan[0], o.plan[1]);
    if (mpi.rank() == 0)
      std::printf("plan: %llu runs without a failure state \"%s\" ((1 - C)^(1/N) >= p)\n",
                  static_cast<unsigned long long>(n), plan_statement(o.plan[0], o.plan[1]).c_str());
    return kOk;
  }
  if (o.campaign.empty()) throw std::invalid_argument("montecarlo needs a campaign file (or --plan P C)");
  if (o.o_replay->count() && o.dry_run) throw std::invalid_argument("options --replay and --dry-run exclude each other");
  if (o.o_law->count() && !o.o_replay->count()) throw std::invalid_argument("option --law selects the law of --replay");
  CampaignFile f = load_campaign(o.campaign);
  apply_options(o, f);
  const bool root = mpi.rank() == 0;
  // Every rank checks the same inputs; only rank 0 declares and writes the outputs.
  OutputFiles out;
  std::string csv, json_file;
  if (root) {
    for (const std::string& in : f.inputs) out.input("campaign input", in);
    if (o.o_csv->count()) csv = out.add("--csv", o.csv);
    if (o.o_json->count()) json_file = out.add("--json", o.json_path);
  }
  const int threads = o.o_threads->count() ? o.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (root) std::printf("campaign: %s\n          %s\n", terminal_text(o.campaign, kEchoPathChars).c_str(), describe(f).c_str());
  if (o.o_replay->count()) return root ? replay(o, f, out, csv, json_file) : kOk;
  if (o.dry_run) return root ? dry_run(f, out, csv, json_file) : kOk;

  const Campaign& c = f.campaign;
  const std::size_t lanes = o.o_lanes->count() ? o.lanes : campaign_lanes(c);
  const CampaignResults r = run_campaign_distributed(c, run_indices(f.runs), threads, mpi, lanes);
  if (!root) return kOk;
  const double flown_runs = static_cast<double>(f.runs * c.laws.size());
  std::printf("runs: %llu per law, seed %llu, %d thread%s x %d rank%s, %zu lockstep lane%s\n",
              static_cast<unsigned long long>(f.runs), static_cast<unsigned long long>(c.seed), threads,
              threads == 1 ? "" : "s", mpi.size(), mpi.size() == 1 ? "" : "s", lanes, lanes == 1 ? "" : "s");
  std::printf("%-33s %-14s %7s %9s %9s %7s %10s %10s %12s %12s\n", "law", "equations", "flown", "converged", "fraction",
              "refused", "settle_p50", "predict_p50", "torque_p99", "mu_err_max");
  json laws = json::array();
  bool all = true;
  for (std::size_t l = 0; l < c.laws.size(); ++l) {
    const LawSummary s = summarize(r.by_law[l], f.confidence);
    all = all && s.converged == s.runs;  // refused runs did not converge either
    const bool baseline = c.laws[l].baseline.has_value();
    // A percentile over no run is no number ("-"); a baseline has no exact transient.
    const auto cell = [](const Percentiles& p, std::size_t level, const char* format) {
      char text[32] = "-";
      if (p.count > 0) std::snprintf(text, sizeof text, format, p.values[level]);
      return std::string(text);
    };
    const std::string mu = baseline ? "-" : cell(s.max_mu_error, 4, "%.3e");
    std::printf("%-33s %-14s %7llu %9llu %9.6f %7llu %10s %10s %12s %12s\n", c.laws[l].law_name().c_str(),
                c.laws[l].law_equations().c_str(), static_cast<unsigned long long>(s.flown),
                static_cast<unsigned long long>(s.converged), s.converged_fraction,
                static_cast<unsigned long long>(s.refused), cell(s.settling_time, 0, "%.4g").c_str(),
                cell(s.predicted_settling_time, 0, "%.4g").c_str(), cell(s.peak_torque, 2, "%.4g").c_str(), mu.c_str());
    if (baseline && s.flown > 0)
      std::printf("  classical baseline, not proved: predicted by its small-angle linearization (max |phi - phi_lin| "
                  "%.3g deg at p50, %.3g at most); sign switches %.0f at p50, %.0f at most\n",
                  s.max_phi_deviation_deg.values[0], s.max_phi_deviation_deg.values[4], s.sign_switches.values[0],
                  s.sign_switches.values[4]);
    std::printf("  %s\n", reviewer_statement(s).c_str());
    if (c.laws[l].setup.plant.actuator.limits_torque() || c.laws[l].setup.plant.actuator.limits_rate())
      std::printf("  actuators saturated in %llu of %llu flown runs, for %.4g s at p50, %.4g s at most\n",
                  static_cast<unsigned long long>(s.saturated), static_cast<unsigned long long>(s.flown),
                  s.saturated_time.values[0], s.saturated_time.values[4]);
    if ((!baseline && c.laws[l].setup.law.singular_at_180()) || s.flown != s.converged) {
      std::string line;
      for (const AngleBin& b : s.phi0_bins)
        if (b.runs > b.refused)
        {
          char cell[64];
          std::snprintf(cell, sizeof cell, " %g-%g:%.3g%%", b.lo_deg, b.lo_deg + 10,
                        100.0 * static_cast<double>(b.failures) / static_cast<double>(b.runs - b.refused));
          line += cell;
        }
      std::printf("  failure rate by phi0 bin (deg):%s\n", line.c_str());
    }
    json lj = summary_json(s);
    lj["law"] = c.laws[l].law_name();
    lj["equations"] = c.laws[l].law_equations();
    lj["baseline"] = baseline;
    lj["prediction"] = baseline ? "small-angle linearization (not an exact transient)" : "exact transient";
    if (baseline) {
      const BaselineSpec& b = *c.laws[l].baseline;
      lj["gains"] = {{"zeta", b.zeta}, {"omega_n", b.omega_n}};
      if (b.baseline().has_hysteresis()) lj["gains"]["hysteresis"] = b.hysteresis;
      lj["max_mu_error"] = nullptr;
    } else {
      lj["gains"] = c.laws[l].setup.gains.describe();
    }
    lj["not_converged_runs"] = failures_json(r.by_law[l]);
    laws.push_back(lj);
  }
  const double rate = r.wall_s > 0 ? flown_runs / r.wall_s : 0;
  std::printf("wall %.3f s, %.0f runs/s (runs x laws over the wall time)\n", r.wall_s, rate);
  if (!csv.empty()) write_runs_csv(csv, c, r);
  if (!json_file.empty()) {
    const ConvergenceCriteria& k = c.criteria;
    const RunSpec& run = c.laws.front();
    write_json_file(json_file, {{"campaign", f.path}, {"seed", c.seed}, {"runs", f.runs},
                                {"controller", run.rate_hz > 0 ? json{{"rate_hz", run.rate_hz}, {"gyro_noise_rad_s", run.gyro.noise_rad_s}} : json("continuous")},
                                {"duration_s", run.duration},
                                {"criteria", {{"final_error_deg", k.final_error_deg}, {"final_rate_rad_s", k.final_rate_error}, {"settle_deg", k.settle_deg}}},
                                {"laws", laws},
                                {"timing", {{"wall_s", r.wall_s}, {"runs_per_second", rate}, {"threads", threads}, {"ranks", mpi.size()},
                                            {"lanes", lanes}}}});
  }
  out.commit();
  return all ? kOk : kCheckFailed;
}

}  // namespace

namespace {

// An unsigned 64-bit integer as the user typed it, checked before CLI11 converts it (a strtoull
// would take "-1" as 2^64 - 1); the refusal echoes the text escaped.
CLI::Validator unsigned_64() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos &&
                            (text.size() < 20 || (text.size() == 20 && text <= "18446744073709551615"));
        return digits ? "" : "must be an unsigned 64-bit integer, got '" + terminal_text(text) + "'";
      },
      "UINT64");
}

}  // namespace

CLI::App* add_montecarlo_command(CLI::App& app) {
  auto o = std::make_shared<MontecarloOptions>();
  CLI::App* m = app.add_subcommand("montecarlo", "fly a campaign file's dispersed runs (threads, MPI ranks) and summarize them");
  m->add_option("campaign", o->campaign, "campaign file (docs/campaign.md)");
  o->o_runs = m->add_option("--runs", o->runs, "runs per law instead of the file's")
                  ->check(CLI::Range(std::uint64_t{1}, ce::max_runs));
  o->o_seed = m->add_option("--seed", o->seed, "master seed instead of the file's (an unsigned 64-bit integer)")
                  ->check(unsigned_64());
  o->o_threads = m->add_option("--threads", o->threads, "threads per process (default: the hardware's)")
                     ->check(CLI::Range(1, ce::max_threads));
  o->o_lanes = m->add_option("--lanes", o->lanes,
                             "runs flown in lockstep per thread, their integrators' steps over SIMD lanes (1: each run "
                             "alone; the same figures either way; default: twice the SIMD width in doubles for "
                             "the continuous loop, 1 for the sampled)")
                   ->check(CLI::Range(std::size_t{1}, max_lockstep_lanes));
  o->o_json = m->add_option("--json", o->json_path, "write the summary as JSON");
  o->o_csv = m->add_option("--csv", o->csv, "write one row per run and law (--replay: the run's samples; --dry-run: the draws)");
  o->o_replay = m->add_option("--replay", o->replay, "fly run K alone and write its samples to --csv")
                    ->check(unsigned_64());   // checked as text: "-1" is no run, not 2^64 - 1
  o->o_law = m->add_option("--law", o->law, "the law of --replay (id or equation numbers)");
  m->add_flag("--dry-run", o->dry_run, "draw the runs without flying them; check that each draw reached its run");
  o->o_plan = m->add_option("--plan", o->plan, "P C: runs without failure needed for \"converged in >= P at confidence C\"")
                  ->expected(2)
                  ->check(CLI::Range(0.0, 1.0));
  m->callback([o] {
    MpiSession mpi;
    int status = kOk;
    try {
      if (o->o_plan->count() && (!(o->plan[0] > 0 && o->plan[0] < 1) || !(o->plan[1] > 0 && o->plan[1] < 1)))
        throw std::invalid_argument("option --plan: P and C must be in (0, 1), got " + format_number(o->plan[0]) + " " + format_number(o->plan[1]));
      status = run_montecarlo(*o, mpi);
    } catch (const std::invalid_argument& e) {
      if (mpi.rank() == 0) std::fprintf(stderr, "etalon: %s\n", e.what());
      status = kBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "etalon: internal error: %s\n", terminal_text(e.what(), 400).c_str());
      if (mpi.active() && mpi.size() > 1) mpi.abort(kInternalError);
      status = kInternalError;
    }
    std::fflush(stdout);
    if (status != kOk) throw CLI::RuntimeError(status);
  });
  return m;
}

}  // namespace etalon::app
