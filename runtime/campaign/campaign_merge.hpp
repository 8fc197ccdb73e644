#pragma once
// Shards merged into the campaign's summary: the tallies added (law_tally.hpp), the percentiles
// taken exactly over every shard's run table (exact_percentiles.hpp), so the summary is the one a
// single process gives for the same runs whatever the shards and the order they are found in.
// Only a complete set of shards of one campaign and one version merges; anything else is refused
// naming the shard. Memory: a law's percentile histograms (23.6 MB) and one block of rows.
#include "etalon/runtime/campaign/campaign_shard.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace etalon {

// The shard files under `places` (each a directory, searched for shard-I-of-N.h5, or a shard
// file), ordered by shard: std::invalid_argument naming the file or the missing shard unless they
// are every shard 0 … N − 1 of one campaign and version, each once.
std::vector<ShardInfo> shards_to_merge(const std::vector<std::string>& places);

struct MergedCampaign {
  CampaignHeader header;
  CampaignIdentity identity;
  std::vector<LawSummary> laws;
};
MergedCampaign merge_shards(const std::vector<ShardInfo>& shards);

// The per-run rows of every law, law by law in run order, as CSV (docs/montecarlo.md) or as one
// run table (run_table.hpp) at `path`, which must not exist.
void write_runs_csv(const std::vector<ShardInfo>& shards, std::FILE* out);
void write_runs_table(const std::vector<ShardInfo>& shards, const std::string& path);

}  // namespace etalon
