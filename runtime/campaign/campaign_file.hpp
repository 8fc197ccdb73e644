#pragma once
// A Monte Carlo campaign file (docs/campaign.md): a scenario file (docs/scenario.md, the same keys
// and the same refusals) plus the campaign keys "laws", "dispersions", "gyro", "criteria", "runs",
// "seed", "confidence", "integration_tolerance". Each law of "laws" gets the scenario's case
// (load_case_json with its own "law" and "gains"), so every refusal names the file and the key;
// the whole file is checked before any run.
#include "etalon/runtime/scenario/case_scenario.hpp"
#include "etalon/runtime/campaign/campaign.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace etalon {

namespace campaign_envelope {
// Runs of one campaign (per law): the summary's memory does not grow with them (shards on disk,
// campaign_shard.hpp); a process's work is bounded by the budget below, a cluster's by its shards.
inline constexpr std::uint64_t max_runs = 1'000'000'000'000;
inline constexpr double max_seed = 9007199254740992.0;  // 2^53: seeds a JSON number holds exactly
inline constexpr int max_threads = 1024;
inline constexpr double max_noise_rad_s = 1;            // gyro noise σ per sample
inline constexpr double max_relative = 0.9;             // |δ| of an inertia or gain factor 1 + δ
// The work budget of a whole campaign, checked before the first run: runs × laws × each run's
// estimated work (scenario_envelope.hpp's WorkEstimate) at a measured cost per step, at most
// one core-hour. A sampled run costs its controller steps at 5 µs (the most measured: 1e4 Hz;
// 0.9 µs at 100 Hz), a continuous run its estimated integrator steps at 2e-9 s (measured: the
// regular campaign's 6 660 runs/s on one core, 7.5e4 estimated steps a run). Beyond it: shards.
inline constexpr double max_core_seconds = 3600;
inline constexpr double control_step_s = 5e-6;
inline constexpr double integrator_step_s = 2e-9;
}  // namespace campaign_envelope

struct CampaignFile {
  std::string path;
  Campaign campaign;
  std::vector<ScenarioCase> cases;   // one per law of campaign.laws: the nominal case
  std::uint64_t runs = 1000;         // "runs" (the command line's --runs overrides)
  double confidence = 0.9;           // "confidence" of the reviewer's statement
  std::vector<std::string> inputs;   // files the campaign reads (no output may be one)
};

// Reads and checks the file; std::invalid_argument naming the file and the key.
CampaignFile load_campaign(const std::string& path);

// The campaign's estimated cost, core-seconds, at `runs` runs per law (campaign_envelope).
double estimated_core_seconds(const CampaignFile& campaign, std::uint64_t runs);
// std::invalid_argument unless that is within campaign_envelope::max_core_seconds, naming
// `runs_key` ("runs" in the file, or the option "--runs"), the rate, duration and laws it comes from.
void require_campaign_budget(const CampaignFile& campaign, std::uint64_t runs, const std::string& runs_key);

// The campaign's description on one line (laws, controller, dispersions).
std::string describe(const CampaignFile& c);

}  // namespace etalon
