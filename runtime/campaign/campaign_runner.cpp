#include "etalon/runtime/campaign/campaign_runner.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <exception>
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

CampaignResults run_campaign(const Campaign& campaign, const std::vector<std::uint64_t>& runs, int threads) {
  if (threads < 1) throw std::invalid_argument("threads must be >= 1, got " + std::to_string(threads));
  require_valid_campaign(campaign);
  CampaignResults out;
  out.by_law.assign(campaign.laws.size(), std::vector<RunResult>(runs.size()));
  const auto start = std::chrono::steady_clock::now();
  auto fly = [&](std::size_t i) {
    const DrawOrRefusal d = draw_or_refuse(campaign, runs[i]);
    for (std::size_t law = 0; law < campaign.laws.size(); ++law) {
      if (d.draw) {
        out.by_law[law][i] = fly_run(campaign, law, *d.draw);
      } else {
        RunResult& r = out.by_law[law][i];
        r.run = runs[i], r.outcome = RunOutcome::refused, r.message = d.refusal;
      }
    }
  };
  // The arena's threads, every one of them: oneTBB's workers are capped at the hardware's
  // concurrency unless the process allows more, so a request beyond it would run fewer threads
  // than it says.
  tbb::global_control allowed(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, runs.size()), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) fly(i);
    });
  });
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace etalon
