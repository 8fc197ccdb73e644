// Monte Carlo campaigns (docs/montecarlo.md) from Python: etalon.montecarlo flies a campaign file
// as `etalon montecarlo FILE` does in one process (one shard in a scratch directory, merged), the
// GIL released while it flies, and returns the summary (the --json record) and every run (the
// --csv columns) as numpy arrays filled from the run tables directly.
#include "python/bindings/bindings.hpp"
#include "python/bindings/python_values.hpp"

#include "etalon/runtime/campaign/campaign_file.hpp"
#include "etalon/runtime/campaign/campaign_merge.hpp"
#include "etalon/runtime/campaign/campaign_record.hpp"
#include "etalon/runtime/campaign/campaign_runner.hpp"
#include "etalon/runtime/campaign/campaign_shard.hpp"
#include "etalon/runtime/campaign/lockstep_group.hpp"
#include "etalon/runtime/campaign/run_table.hpp"
#include "etalon/runtime/campaign/scratch_directory.hpp"

#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace etalon::python {

namespace {

namespace ce = campaign_envelope;

// Thrown through the flight when the progress callback raised: the Python error is kept and raised
// again once the GIL is back.
struct CallbackRaised {};

// A fixed-width numpy unicode column of ASCII strings (law ids, outcomes), filled in place.
py::array ascii_column(const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const std::string& s : values) width = std::max(width, s.size());
  const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(values.size())};
  py::array a(py::dtype("<U" + std::to_string(width)), shape);
  auto* out = static_cast<std::uint32_t*>(a.mutable_data());
  std::memset(out, 0, values.size() * width * sizeof(std::uint32_t));
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t k = 0; k < values[i].size(); ++k) out[i * width + k] = static_cast<unsigned char>(values[i][k]);
  return a;
}

// The runs of every law, the CSV's columns (write_runs_csv) in its row order: law by law, runs in order.
py::dict run_columns(const ShardInfo& shard, py::dict& draws_out) {
  const CampaignHeader& h = shard.header;
  const RunTableReader table(shard.path);
  const std::uint64_t per_law = shard.range.count;
  const std::size_t n = static_cast<std::size_t>(per_law) * h.laws.size();
  const char* numeric[] = {"phi0_deg", "rate0", "settling_time", "predicted_settling_time", "peak_rate", "peak_torque",
                           "max_mu_error", "max_phi_deviation_deg", "final_error_deg", "final_rate", "end_time",
                           "saturated_time"};
  constexpr std::size_t n_numeric = sizeof numeric / sizeof numeric[0];
  std::vector<py::array_t<double>> figures;
  for (std::size_t c = 0; c < n_numeric; ++c) figures.emplace_back(static_cast<py::ssize_t>(n));
  py::array_t<std::uint64_t> run(static_cast<py::ssize_t>(n)), samples(static_cast<py::ssize_t>(n)),
      switches(static_cast<py::ssize_t>(n));
  py::array_t<bool> baseline(static_cast<py::ssize_t>(n));
  py::list message;
  std::vector<std::string> law(n), outcome(n);
  std::vector<double*> f;
  for (auto& a : figures) f.push_back(a.mutable_data());
  std::uint64_t *r = run.mutable_data(), *smp = samples.mutable_data(), *sw = switches.mutable_data();
  bool* b = baseline.mutable_data();
  std::size_t row = 0;
  for (std::size_t l = 0; l < h.laws.size(); ++l) {
    const bool is_baseline = h.laws[l].baseline;
    const TableLaw& tl = table.laws()[l];
    std::vector<py::array_t<double>> draw_columns;
    for (std::size_t c = 0; c < tl.draw_columns.size(); ++c) draw_columns.emplace_back(static_cast<py::ssize_t>(per_law));
    std::size_t law_row = 0;
    for (std::uint64_t at = 0; at < per_law; at += table_block_rows) {
      const std::uint64_t count = std::min(table_block_rows, per_law - at);
      std::vector<DrawRow> draws;
      std::vector<RunResult> block;
      {
        py::gil_scoped_release free;
        block = table.read(l, at, count, &draws);
      }
      for (std::size_t i = 0; i < block.size(); ++i, ++row, ++law_row) {
        const RunResult& x = block[i];
        law[row] = h.laws[l].law;
        outcome[row] = to_string(x.outcome);
        b[row] = is_baseline;
        r[row] = x.run;
        smp[row] = x.samples;
        sw[row] = x.sign_switches;
        const double v[] = {x.phi0_deg, x.rate0, x.settling_time, x.predicted_settling_time, x.peak_rate, x.peak_torque,
                            is_baseline ? NAN : x.max_mu_error, x.max_phi_deviation_deg, x.final_error_deg, x.final_rate,
                            x.end_time, x.saturated_time};
        for (std::size_t c = 0; c < n_numeric; ++c) f[c][row] = v[c];
        message.append(py::str(x.message));
        for (std::size_t c = 0; c < draw_columns.size(); ++c) draw_columns[c].mutable_data()[law_row] = draws[i][c];
      }
    }
    py::dict law_draws;
    for (std::size_t c = 0; c < draw_columns.size(); ++c) law_draws[py::str(tl.draw_columns[c])] = draw_columns[c];
    draws_out[py::str(h.laws[l].law)] = law_draws;
  }
  py::dict out;
  out["law"] = ascii_column(law);
  out["baseline"] = baseline;
  out["run"] = run;
  out["outcome"] = ascii_column(outcome);
  for (std::size_t c = 0; c + 1 < n_numeric; ++c) out[numeric[c]] = figures[c];  // phi0_deg … end_time
  out["samples"] = samples;
  out["saturated_time"] = figures[11];
  out["sign_switches"] = switches;
  // Messages as Python strings in an object array (a fixed-width one would be as wide as the longest).
  out["message"] = py::module_::import("numpy").attr("array")(message, py::arg("dtype") = "O");
  return out;
}

py::dict montecarlo(const py::handle& path_like, std::optional<std::uint64_t> runs, std::optional<std::uint64_t> seed,
                    std::optional<int> threads, std::optional<std::size_t> lanes, const py::object& progress, bool table) {
  const std::string path = path_of(path_like, "montecarlo");
  CampaignFile f = load_campaign(path);
  if (runs) {
    if (*runs < 1 || *runs > ce::max_runs)
      throw std::invalid_argument("runs " + std::to_string(*runs) + " is outside 1 to " + std::to_string(ce::max_runs));
    f.runs = *runs;
    require_campaign_budget(f, f.runs, "runs");
  }
  if (seed) f.campaign.seed = *seed;
  const int n_threads = threads ? *threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (n_threads < 1 || n_threads > ce::max_threads)
    throw std::invalid_argument("threads " + std::to_string(n_threads) + " is outside 1 to " + std::to_string(ce::max_threads));
  const std::size_t n_lanes = lanes ? *lanes : campaign_lanes(f.campaign);
  if (n_lanes < 1 || n_lanes > max_lockstep_lanes)
    throw std::invalid_argument("lanes " + std::to_string(n_lanes) + " is outside 1 to " + std::to_string(max_lockstep_lanes));
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw std::invalid_argument("progress must be callable as progress(flown, runs), not a " +
                                py::str(progress.get_type().attr("__name__")).cast<std::string>());

  const ScratchDirectory scratch("etalon-python");   // the campaign's one shard while the call runs
  const CampaignIdentity id = campaign_identity(f);
  std::unique_ptr<py::error_already_set> raised;
  ShardProgress report;
  if (!progress.is_none())
    report = [&](std::uint64_t flown, std::uint64_t of) {
      py::gil_scoped_acquire gil;
      try {
        progress(flown, of);
      } catch (py::error_already_set& e) {
        raised = std::make_unique<py::error_already_set>(std::move(e));
        throw CallbackRaised{};
      }
    };
  const auto start = std::chrono::steady_clock::now();
  std::optional<ShardInfo> shard;
  try {
    py::gil_scoped_release free;
    shard = fly_shard(f, id, 0, 1, scratch.path(), n_threads, n_lanes, report);
  } catch (const CallbackRaised&) {
    throw std::move(*raised);
  }
  const double flight_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto merge_start = std::chrono::steady_clock::now();
  std::optional<MergedCampaign> merged;
  {
    py::gil_scoped_release free;
    merged = merge_shards({*shard});
  }
  const double merge_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - merge_start).count();
  const std::uint64_t flown = f.runs * f.campaign.laws.size();
  const nlohmann::json timing = {{"wall_s", flight_s}, {"runs_per_second", flight_s > 0 ? static_cast<double>(flown) / flight_s : 0},
                                 {"threads", n_threads}, {"ranks", 1}, {"lanes", n_lanes}, {"shards", 1}, {"merge_s", merge_s}};
  py::dict out;
  out["summary"] = to_python(campaign_summary_json(merged->header, merged->laws, timing));
  if (table) {
    py::dict draws;
    out["runs"] = run_columns(*shard, draws);
    out["draws"] = draws;
  }
  return out;
}

}  // namespace

void bind_campaign(py::module_& m) {
  m.def("montecarlo", &montecarlo, py::arg("campaign"), py::arg("runs") = py::none(), py::arg("seed") = py::none(),
        py::arg("threads") = py::none(), py::arg("lanes") = py::none(), py::arg("progress") = py::none(),
        py::arg("table") = true,
        "Flies a campaign file (docs/campaign.md) as `etalon montecarlo FILE [--runs N] [--seed S] [--threads T] "
        "[--lanes L]` does, without the GIL. Returns {'summary': the --json record, 'runs': {column: numpy array} with "
        "the --csv columns and rows (law by law, runs in order; max_mu_error NaN for a baseline), 'draws': {law: "
        "{column: numpy array}} (the run table's draws)}; table=False returns the summary alone. progress(flown, "
        "runs) is called after each block of runs (with the GIL); an exception it raises stops the campaign and is "
        "raised. Bad input is ValueError with the command's message.");
  m.def("version", &etalon_version, "The version of etalon (the project's and the source revision), as shards record it.");
}

}  // namespace etalon::python
