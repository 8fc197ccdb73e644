#pragma once
// The runs of a campaign spread over threads (oneTBB): each run index is drawn once (draw_run) and
// flown by every law (fly_run); results are stored by index, so they are the same whatever the
// thread count, and the same as any other process's for the same indices (distributed_campaign.hpp).
#include "etalon/runtime/campaign/lockstep_group.hpp"
#include "etalon/runtime/campaign/run_outcome.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace etalon {

// results[law][i] is the run runs[i] of campaign.laws[law].
struct CampaignResults {
  std::vector<std::vector<RunResult>> by_law;
  double wall_s = 0;  // wall-clock time of the runs
};

// threads ≥ 1 and lanes in [1, max_lockstep_lanes] (std::invalid_argument otherwise);
// require_valid_campaign first. A run whose draw is refused (an inertia dispersion finding no
// body) is refused for every law. With lanes > 1 the runs fly in lockstep groups
// (lockstep_group.hpp): the same figures, to the bit, as with lanes = 1, where each run takes its
// own steps.
CampaignResults run_campaign(const Campaign& campaign, const std::vector<std::uint64_t>& runs, int threads,
                             std::size_t lanes);
// The same with campaign_lanes(campaign).
CampaignResults run_campaign(const Campaign& campaign, const std::vector<std::uint64_t>& runs, int threads);

// The lanes that pay for `campaign`: default_lockstep_lanes() for the continuous loop, whose shared
// step is nearly all of a run; 1 for the sampled loops, whose shared step (the plant's) is a sixth
// of a control step and flies no faster in lanes (docs/benchmarks.md).
std::size_t campaign_lanes(const Campaign& campaign) noexcept;

// Runs 0 … count − 1.
std::vector<std::uint64_t> run_indices(std::uint64_t count);

// The draw of one run, or the refusal of it for every law (as run_campaign records it).
struct DrawOrRefusal {
  std::optional<RunDraw> draw;
  std::string refusal;
};
DrawOrRefusal draw_or_refuse(const Campaign& campaign, std::uint64_t run);

}  // namespace etalon
