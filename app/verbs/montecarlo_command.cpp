#include "app/verbs/montecarlo_command.hpp"

#include "app/cli/exit_status.hpp"
#include "app/cli/output_files.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"
#include "etalon/runtime/campaign/campaign_file.hpp"
#include "etalon/runtime/campaign/dispersion.hpp"
#include "etalon/runtime/scenario/case_scenario.hpp"
#include "verify/scenario_crosscheck.hpp"
#include "app/verbs/case_commands.hpp"
#include "etalon/runtime/campaign/campaign_merge.hpp"
#include "etalon/runtime/campaign/campaign_summary.hpp"
#include "etalon/runtime/campaign/distributed_campaign.hpp"
#include "etalon/runtime/campaign/scratch_directory.hpp"
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <tuple>
#include <cstdlib>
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
  std::string campaign, json_path, csv, h5, law, shard, out, resume;
  std::vector<std::string> merge;
  std::uint64_t shards = 0;
  std::uint64_t runs = 0, seed = 0, replay = 0;
  int threads = 0;
  std::size_t lanes = 0;
  bool dry_run = false;
  std::vector<double> plan;
  CLI::Option *o_runs = nullptr, *o_seed = nullptr, *o_threads = nullptr, *o_lanes = nullptr, *o_json = nullptr, *o_csv = nullptr,
              *o_replay = nullptr, *o_law = nullptr, *o_plan = nullptr, *o_h5 = nullptr, *o_shard = nullptr,
              *o_shards = nullptr, *o_out = nullptr, *o_resume = nullptr, *o_merge = nullptr;
};

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }


// --shard I/N: 0 <= I < N, both decimal (1 to 15 digits).
std::pair<std::uint64_t, std::uint64_t> shard_option(const MontecarloOptions& o) {
  const auto count = [](const std::string& text) {
    return !text.empty() && text.size() <= 15 && text.find_first_not_of("0123456789") == std::string::npos;
  };
  const std::size_t slash = o.shard.find('/');
  if (slash == std::string::npos || !count(o.shard.substr(0, slash)) || !count(o.shard.substr(slash + 1)))
    throw std::invalid_argument("option --shard '" + terminal_text(o.shard) + "' is not I/N (shard I of N, 0 <= I < N, e.g. 3/8)");
  const std::uint64_t i = std::stoull(o.shard.substr(0, slash)), n = std::stoull(o.shard.substr(slash + 1));
  if (n < 1 || i >= n)
    throw std::invalid_argument("option --shard '" + terminal_text(o.shard) + "': shard " + std::to_string(i) +
                                " is no shard of " + std::to_string(n) + " (0 to " + std::to_string(n ? n - 1 : 0) + ")");
  return {i, n};
}

// The campaign's options: the file's, then the command line's.
void apply_options(const MontecarloOptions& o, CampaignFile& f) {
  if (o.o_runs->count()) f.runs = o.runs;
  if (o.o_seed->count()) f.campaign.seed = o.seed;
  // The work of this process: one shard's runs with --shard, else all of them.
  if (o.o_shard->count()) {
    const auto [shard, shards] = shard_option(o);
    require_campaign_budget(f, shard_range(f.runs, shard, shards).count, "option --shard " + o.shard + ":");
  } else if (o.o_runs->count()) {
    require_campaign_budget(f, f.runs, "option --runs");
  }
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
    if (have_samples) write_samples_csv(run, csv);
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
        std::fprintf(file, ",%s\n", csv_quoted(refusal).c_str());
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

// The summary as printed and as --json, --csv and --h5 write it: one source, the merged shards,
// whether they were flown now in one process, over ranks, or by a scheduler's jobs.
struct Timing {
  double flight_s = 0, merge_s = 0;
  std::uint64_t flown_runs = 0;  // runs x laws flown by this command (0 for --merge)
  int threads = 0, ranks = 1;
  std::size_t lanes = 0;
  std::uint64_t shards = 1;
  bool merged_only = false;
};

int report_summary(const std::vector<ShardInfo>& shards, const Timing& t, OutputFiles& out, const std::string& csv,
                   const std::string& h5, const std::string& json_file) {
  const auto merge_start = std::chrono::steady_clock::now();
  const MergedCampaign m = merge_shards(shards);
  const CampaignHeader& h = m.header;
  if (t.merged_only)
    std::printf("runs: %llu per law, seed %llu, merged from %llu shard%s\n", static_cast<unsigned long long>(h.runs),
                static_cast<unsigned long long>(h.seed), static_cast<unsigned long long>(shards.size()),
                shards.size() == 1 ? "" : "s");
  else
    std::printf("runs: %llu per law, seed %llu, %d thread%s x %d rank%s, %zu lockstep lane%s\n",
                static_cast<unsigned long long>(h.runs), static_cast<unsigned long long>(h.seed), t.threads,
                t.threads == 1 ? "" : "s", t.ranks, t.ranks == 1 ? "" : "s", t.lanes, t.lanes == 1 ? "" : "s");
  std::printf("%-33s %-14s %7s %9s %9s %7s %10s %10s %12s %12s\n", "law", "equations", "flown", "converged", "fraction",
              "refused", "settle_p50", "predict_p50", "torque_p99", "mu_err_max");
  bool all = true;
  for (std::size_t l = 0; l < h.laws.size(); ++l) {
    const LawSummary& s = m.laws[l];
    const LawHeader& law = h.laws[l];
    all = all && s.converged == s.runs;  // refused runs did not converge either
    // A percentile over no run is no number ("-"); a baseline has no exact transient.
    const auto cell = [](const Percentiles& p, std::size_t level, const char* format) {
      char text[32] = "-";
      if (p.count > 0) std::snprintf(text, sizeof text, format, p.values[level]);
      return std::string(text);
    };
    const std::string mu = law.baseline ? "-" : cell(s.max_mu_error, 4, "%.3e");
    std::printf("%-33s %-14s %7llu %9llu %9.6f %7llu %10s %10s %12s %12s\n", law.law.c_str(), law.equations.c_str(),
                static_cast<unsigned long long>(s.flown), static_cast<unsigned long long>(s.converged), s.converged_fraction,
                static_cast<unsigned long long>(s.refused), cell(s.settling_time, 0, "%.4g").c_str(),
                cell(s.predicted_settling_time, 0, "%.4g").c_str(), cell(s.peak_torque, 2, "%.4g").c_str(), mu.c_str());
    if (law.baseline && s.flown > 0)
      std::printf("  classical baseline, not proved: predicted by its small-angle linearization (max |phi - phi_lin| "
                  "%.3g deg at p50, %.3g at most); sign switches %.0f at p50, %.0f at most\n",
                  s.max_phi_deviation_deg.values[0], s.max_phi_deviation_deg.values[4], s.sign_switches.values[0],
                  s.sign_switches.values[4]);
    std::printf("  %s\n", reviewer_statement(s).c_str());
    if (law.limits_actuators)
      std::printf("  actuators saturated in %llu of %llu flown runs, for %.4g s at p50, %.4g s at most\n",
                  static_cast<unsigned long long>(s.saturated), static_cast<unsigned long long>(s.flown),
                  s.saturated_time.values[0], s.saturated_time.values[4]);
    if (law.singular_at_180 || s.flown != s.converged) {
      std::string line;
      for (const AngleBin& b : s.phi0_bins)
        if (b.runs > b.refused) {
          char bin[64];
          std::snprintf(bin, sizeof bin, " %g-%g:%.3g%%", b.lo_deg, b.lo_deg + 10,
                        100.0 * static_cast<double>(b.failures) / static_cast<double>(b.runs - b.refused));
          line += bin;
        }
      std::printf("  failure rate by phi0 bin (deg):%s\n", line.c_str());
    }
  }
  if (!csv.empty()) write_text_file(csv, [&](std::FILE* file) { write_runs_csv(shards, file); });
  if (!h5.empty()) {
    std::remove(h5.c_str());  // the temporary OutputFiles made: the table is created afresh there
    write_runs_table(shards, h5);
  }
  const double merge_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - merge_start).count();
  json timing;
  if (t.merged_only) {
    timing = {{"merged_shards", shards.size()}, {"merge_s", merge_s}};
    std::printf("merged %llu shards in %.3f s\n", static_cast<unsigned long long>(shards.size()), merge_s);
  } else {
    const double rate = t.flight_s > 0 ? static_cast<double>(t.flown_runs) / t.flight_s : 0;
    std::printf("wall %.3f s, %.0f runs/s (runs x laws over the wall time)\n", t.flight_s, rate);
    timing = {{"wall_s", t.flight_s}, {"runs_per_second", rate}, {"threads", t.threads}, {"ranks", t.ranks},
              {"lanes", t.lanes}, {"shards", t.shards}, {"merge_s", merge_s}};
  }
  if (!json_file.empty()) write_json_file(json_file, campaign_summary_json(h, m.laws, timing));
  out.commit();
  return all ? kOk : kCheckFailed;
}

// --merge DIR ...: the shards' summary, as one process would have given it.
int merge_command(const MontecarloOptions& o, OutputFiles& out) {
  for (CLI::Option* excluded : {o.o_runs, o.o_seed, o.o_threads, o.o_lanes, o.o_replay, o.o_law, o.o_shard, o.o_shards,
                                o.o_out, o.o_resume})
    if (excluded->count())
      throw std::invalid_argument("option --merge takes no " + excluded->get_name() + " (the shards hold their campaign)");
  if (o.dry_run) throw std::invalid_argument("option --merge takes no --dry-run");
  if (!o.campaign.empty()) throw std::invalid_argument("option --merge takes no campaign file (the shards hold their campaign)");
  const std::vector<ShardInfo> shards = shards_to_merge(o.merge);
  for (const ShardInfo& s : shards) out.input("shard", s.path);
  const std::string csv = o.o_csv->count() ? out.add("--csv", o.csv) : "";
  const std::string h5 = o.o_h5->count() ? out.add("--h5", o.h5) : "";
  const std::string json_file = o.o_json->count() ? out.add("--json", o.json_path) : "";
  std::printf("merge: %llu shards of %s\n", static_cast<unsigned long long>(shards.size()),
              terminal_text(shards.front().header.campaign, kEchoPathChars).c_str());
  Timing t;
  t.merged_only = true;
  return report_summary(shards, t, out, csv, h5, json_file);
}

// A directory the shards go to: made if missing; std::invalid_argument naming the option if it
// cannot be.
std::string shard_directory(const char* option, const std::string& dir) {
  if (dir.empty()) throw std::invalid_argument(std::string("option ") + option + ": an empty directory name");
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir, ec))
    throw std::invalid_argument(std::string("option ") + option + " '" + terminal_text(dir, kEchoPathChars) +
                                "' is not a directory and cannot be made one");
  return dir;
}

// The scratch directory of a campaign flown with no --out (scratch_directory.hpp), known to the
// signal handler too, which removes it if the run is stopped.
class SignalCleanedScratch {
 public:
  SignalCleanedScratch() : slot_(register_temporary(dir_.path(), TemporaryKind::tree)) {}
  ~SignalCleanedScratch() { unregister_temporary(slot_); }   // before dir_ removes the tree
  SignalCleanedScratch(const SignalCleanedScratch&) = delete;
  SignalCleanedScratch& operator=(const SignalCleanedScratch&) = delete;
  const std::string& path() const noexcept { return dir_.path(); }

 private:
  ScratchDirectory dir_;
  int slot_;
};

// Shards a campaign is cut into when --shards is not given: one per 10^5 runs (a checkpoint a
// thread flies in about a minute), at least one per rank, at most one per run.
std::uint64_t default_shards(std::uint64_t runs, int ranks) {
  return std::min<std::uint64_t>(runs, std::max<std::uint64_t>(static_cast<std::uint64_t>(ranks), (runs + 99'999) / 100'000));
}

// The shard count of a --resume directory: that of the shards it holds, if any.
std::uint64_t shards_held(const std::string& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (const auto named = shard_of_file_name(e.path().filename().string())) return named->second;
  return 0;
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
  if (o.o_merge->count()) {
    if (mpi.size() > 1) throw std::invalid_argument("option --merge runs in one process, not over MPI ranks");
    OutputFiles out;
    return merge_command(o, out);
  }
  if (o.campaign.empty()) throw std::invalid_argument("montecarlo needs a campaign file (or --plan P C, or --merge DIR)");
  if (o.o_replay->count() && o.dry_run) throw std::invalid_argument("options --replay and --dry-run exclude each other");
  if (o.o_law->count() && !o.o_replay->count()) throw std::invalid_argument("option --law selects the law of --replay");
  if (o.o_out->count() && o.o_resume->count()) throw std::invalid_argument("options --out and --resume exclude each other");
  const bool sharded = o.o_out->count() || o.o_resume->count();
  if ((o.o_replay->count() || o.dry_run) && (sharded || o.o_shard->count() || o.o_shards->count()))
    throw std::invalid_argument(std::string("option ") + (o.dry_run ? "--dry-run" : "--replay") + " flies no shards");
  if (o.o_shard->count() && !sharded) throw std::invalid_argument("option --shard needs --out DIR or --resume DIR");
  if (o.o_shard->count() && o.o_shards->count()) throw std::invalid_argument("option --shard I/N gives the shard count itself; no --shards");
  if (o.o_shards->count() && !sharded) throw std::invalid_argument("option --shards needs --out DIR or --resume DIR");
  if (o.o_shard->count())
    for (CLI::Option* summary : {o.o_json, o.o_csv, o.o_h5})
      if (summary->count())
        throw std::invalid_argument("option --shard writes the shard only; " + summary->get_name() +
                                    " belongs to the merge (montecarlo --merge DIR " + summary->get_name() + " FILE)");
  CampaignFile f = load_campaign(o.campaign);
  apply_options(o, f);
  const bool root = mpi.rank() == 0;
  // Every rank checks the same inputs; only rank 0 declares and writes the outputs.
  OutputFiles out;
  std::string csv, h5, json_file;
  if (root) {
    for (const std::string& in : f.inputs) out.input("campaign input", in);
    if (o.o_csv->count()) csv = out.add("--csv", o.csv);
    if (o.o_h5->count()) {
      if (o.o_replay->count() || o.dry_run) throw std::invalid_argument("option --h5 writes a campaign's per-run tables, not a replay or a dry run");
      h5 = out.add("--h5", o.h5);
    }
    if (o.o_json->count()) json_file = out.add("--json", o.json_path);
  }
  const int threads = o.o_threads->count() ? o.threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (root) std::printf("campaign: %s\n          %s\n", terminal_text(o.campaign, kEchoPathChars).c_str(), describe(f).c_str());
  if (o.o_replay->count()) return root ? replay(o, f, out, csv, json_file) : kOk;
  if (o.dry_run) return root ? dry_run(f, out, csv, json_file) : kOk;

  const Campaign& c = f.campaign;
  const std::size_t lanes = o.o_lanes->count() ? o.lanes : campaign_lanes(c);
  const CampaignIdentity id = campaign_identity(f);
  Timing t;
  t.threads = threads, t.ranks = mpi.size(), t.lanes = lanes;
  const auto start = std::chrono::steady_clock::now();
  std::vector<ShardInfo> shards;
  if (!sharded) {
    // One shard in a scratch directory; over ranks, rank 0 receives the blocks into it.
    std::optional<SignalCleanedScratch> scratch;
    std::optional<ShardWriter> writer;
    if (root) scratch.emplace(), writer.emplace(scratch->path(), f, id, 0, 1);
    fly_blocks_distributed(c, 0, f.runs, threads, mpi, lanes, [&](const std::vector<std::uint64_t>& runs, const CampaignResults& r) {
      writer->add(runs, r, table_draws(c, runs, threads));
    });
    if (!root) return kOk;
    shards.push_back(writer->commit());
    writer.reset();
    t.flight_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    t.flown_runs = f.runs * c.laws.size();
    return report_summary(shards, t, out, csv, h5, json_file);
  }
  const bool resume = o.o_resume->count() != 0;
  const char* option = resume ? "--resume" : "--out";
  const std::string dir = shard_directory(option, resume ? o.resume : o.out);
  std::uint64_t count = 0, only = 0;
  if (o.o_shard->count()) {
    std::tie(only, count) = shard_option(o);
  } else if (o.o_shards->count()) {
    count = o.shards;
    if (count > f.runs)
      throw std::invalid_argument("option --shards " + std::to_string(count) + " exceeds the runs (" + std::to_string(f.runs) + ")");
  } else {
    const std::uint64_t held = resume ? shards_held(dir) : 0;
    count = held ? held : default_shards(f.runs, mpi.size());
  }
  if (o.o_shard->count()) shard_range(f.runs, only, count);  // refuses a shard the runs do not have
  // Shards already there: under --resume the complete ones of this campaign are kept, under --out
  // none may be there yet (a shard is never written over).
  const std::vector<bool> complete = complete_shards(dir, id, count);
  // Every rank has looked before any writes a shard (the same shards to fly on every rank).
  mpi.any(false);
  std::vector<std::uint64_t> todo;
  for (std::uint64_t i = 0; i < count; ++i) {
    if (o.o_shard->count() && i != only) continue;
    if (complete[i] && !resume)
      throw std::invalid_argument("option --out: shard '" + terminal_text((std::filesystem::path(dir) / shard_file_name(i, count)).string(), kEchoPathChars) +
                                  "' exists already (--resume DIR keeps it and flies the missing shards)");
    if (!complete[i]) todo.push_back(i);
  }
  if (root)
    std::printf("shards: %llu of %llu to fly into %s (%llu complete)\n", static_cast<unsigned long long>(todo.size()),
                static_cast<unsigned long long>(o.o_shard->count() ? 1 : count), terminal_text(dir, kEchoPathChars).c_str(),
                static_cast<unsigned long long>(o.o_shard->count() ? 1 - todo.size() : count - todo.size()));
  fly_shards_distributed(f, id, todo, count, dir, threads, mpi, lanes);
  t.flight_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!root) return kOk;
  std::uint64_t flown = 0;
  for (std::uint64_t i : todo) flown += shard_range(f.runs, i, count).count;
  t.flown_runs = flown * c.laws.size();
  t.shards = count;
  if (o.o_shard->count()) {
    const ShardRange r = shard_range(f.runs, only, count);
    std::printf("shard %llu/%llu: runs %llu to %llu %s %s\n", static_cast<unsigned long long>(only),
                static_cast<unsigned long long>(count), static_cast<unsigned long long>(r.first),
                static_cast<unsigned long long>(r.first + r.count - 1), todo.empty() ? "already complete in" : "written to",
                terminal_text((std::filesystem::path(dir) / shard_file_name(only, count)).string(), kEchoPathChars).c_str());
    out.commit();
    return kOk;  // the verdict is the merge's
  }
  shards = shards_to_merge({dir});
  return report_summary(shards, t, out, csv, h5, json_file);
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
  o->o_h5 = m->add_option("--h5", o->h5, "write every run of every law as HDF5, one table per law (docs/cluster.md)");
  o->o_out = m->add_option("--out", o->out, "fly the campaign as shard files into DIR (made if missing; no shard may be there yet)");
  o->o_resume = m->add_option("--resume", o->resume, "as --out, keeping the complete shards in DIR and flying the missing ones");
  o->o_shard = m->add_option("--shard", o->shard, "I/N: fly shard I of N only (0 <= I < N) into --out or --resume DIR");
  o->o_shards = m->add_option("--shards", o->shards, "the shards of --out or --resume (default: one per 1e5 runs, at least one per rank)")
                    ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1'000'000}));
  o->o_merge = m->add_option("--merge", o->merge, "merge the shards in DIR (or shard files) into the campaign's summary")
                   ->expected(1, 1 << 20);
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
