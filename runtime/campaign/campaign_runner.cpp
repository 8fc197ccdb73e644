#include "etalon/runtime/campaign/campaign_runner.hpp"

#include "etalon/runtime/campaign/lockstep_group.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <algorithm>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>

namespace etalon {

std::vector<std::uint64_t> run_indices(std::uint64_t count) {
  std::vector<std::uint64_t> runs(count);
  for (std::uint64_t k = 0; k < count; ++k) runs[k] = k;
  return runs;
}

DrawOrRefusal draw_or_refuse(const Campaign& c, std::uint64_t run) {
  try {
    return {draw_run(c.seed, run, c.dispersions, nominal_run(c.laws.at(0))), {}};
  } catch (const std::exception& e) {
    return {std::nullopt, e.what()};
  }
}

std::size_t campaign_lanes(const Campaign& campaign) noexcept {
  return !campaign.laws.empty() && campaign.laws.front().rate_hz > 0 ? 1 : default_lockstep_lanes();
}

CampaignResults run_campaign(const Campaign& campaign, const std::vector<std::uint64_t>& runs, int threads) {
  return run_campaign(campaign, runs, threads, campaign_lanes(campaign));
}

CampaignResults run_campaign(const Campaign& campaign, const std::vector<std::uint64_t>& runs, int threads,
                             std::size_t lanes) {
  if (threads < 1) throw std::invalid_argument("threads must be >= 1, got " + std::to_string(threads));
  if (lanes < 1 || lanes > max_lockstep_lanes)
    throw std::invalid_argument("lanes must be in [1, " + std::to_string(max_lockstep_lanes) + "], got " +
                                std::to_string(lanes));
  require_valid_campaign(campaign);
  CampaignResults out;
  out.by_law.assign(campaign.laws.size(), std::vector<RunResult>(runs.size()));
  const auto start = std::chrono::steady_clock::now();
  auto refuse = [&](std::size_t i, const std::string& why) {
    for (std::size_t law = 0; law < campaign.laws.size(); ++law) {
      RunResult& r = out.by_law[law][i];
      r.run = runs[i], r.outcome = RunOutcome::refused, r.message = why;
    }
  };
  // Group g: runs[g·group_runs …], each law's runs flown in lockstep (the continuous loop's steps,
  // the sampled loop's plant steps over the lanes).
  const bool in_lanes = lanes > 1;
  // Runs per group: a fixed grouping by position in `runs`, the same whatever the threads (a run's
  // figures do not depend on its group anyway, lockstep_group.hpp). Up to four lane-loads, so that
  // the group's last runs, flying with its lanes emptying, are a small part of it, and at least 16
  // groups where the runs allow, for the threads to share; one run without lanes.
  const std::size_t group_runs = in_lanes ? std::clamp<std::size_t>(runs.size() / 16, lanes, 4 * lanes) : 1;
  auto fly_group = [&](std::size_t g, LockstepStacks& stacks) {
    const std::size_t first = g * group_runs, count = std::min(group_runs, runs.size() - first);
    std::vector<std::optional<RunDraw>> draws(count);
    for (std::size_t j = 0; j < count; ++j) {
      DrawOrRefusal d = draw_or_refuse(campaign, runs[first + j]);
      if (d.draw) draws[j] = std::move(d.draw);
      else refuse(first + j, d.refusal);
    }
    for (std::size_t law = 0; law < campaign.laws.size(); ++law) {
      if (!in_lanes) {
        for (std::size_t j = 0; j < count; ++j)
          if (draws[j]) out.by_law[law][first + j] = fly_run(campaign, law, *draws[j]);
        continue;
      }
      std::vector<std::size_t> flown;  // the group's runs with a draw
      for (std::size_t j = 0; j < count; ++j)
        if (draws[j]) flown.push_back(j);
      fly_in_lockstep(
          flown.size(), lanes,
          [&](std::size_t k, StepSeat& seat) {
            const std::size_t j = flown[k];
            out.by_law[law][first + j] = fly_run(campaign, law, *draws[j], nullptr, &seat);
          },
          &stacks);
    }
  };
  const std::size_t groups = (runs.size() + group_runs - 1) / group_runs;
  // The arena's threads, every one of them: oneTBB's workers are capped at the hardware's
  // concurrency unless the process allows more, so a request beyond it would run fewer threads
  // than it says.
  tbb::global_control allowed(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, groups), [&](const tbb::blocked_range<std::size_t>& r) {
      LockstepStacks stacks;  // this thread's, for its groups in turn
      for (std::size_t g = r.begin(); g != r.end(); ++g) fly_group(g, stacks);
    });
  });
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace etalon
