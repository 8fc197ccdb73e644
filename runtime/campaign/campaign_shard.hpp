#pragma once
// A shard: the runs first … first + count − 1 of a campaign (shard I of N takes
// ⌊I·runs/N⌋ … ⌊(I+1)·runs/N⌋ − 1), flown and kept as one HDF5 file DIR/shard-I-of-N.h5: the run
// table of every law (run_table.hpp), the campaign's header and identity (campaign_record.hpp),
// and each law's tally (law_tally.hpp), the partial summary. The file is written under a temporary
// name in DIR (.shard-I-of-N.h5.partial-…) and renamed into place once complete and on disk, so a
// shard file is whole or absent: a process killed while flying leaves only a temporary, which the
// next flight of that shard removes. Memory: one block of runs (shard_block_runs) at a time, whatever the shard's size.
#include "etalon/runtime/campaign/campaign_record.hpp"
#include "etalon/runtime/campaign/campaign_runner.hpp"
#include "etalon/runtime/campaign/run_table.hpp"
#include "etalon/runtime/campaign/law_tally.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

namespace etalon {

struct ShardRange {
  std::uint64_t first = 0, count = 0;
};
// Shard `shard` of `shards` of `runs` runs; std::invalid_argument unless 1 ≤ shards ≤ runs and
// shard < shards.
ShardRange shard_range(std::uint64_t runs, std::uint64_t shard, std::uint64_t shards);
std::string shard_file_name(std::uint64_t shard, std::uint64_t shards);  // "shard-3-of-8.h5"
// The (I, N) of a file named "shard-I-of-N.h5" (I and N decimal, 1 to 15 digits each); none for any
// other name.
std::optional<std::pair<std::uint64_t, std::uint64_t>> shard_of_file_name(const std::string& name);

// Runs flown per block (results held in memory at once: a few tens of MB over four laws).
inline constexpr std::uint64_t shard_block_runs = 1 << 15;

// What a shard file says of itself.
struct ShardInfo {
  std::string path;
  std::uint64_t shard = 0, shards = 0;
  ShardRange range;
  CampaignIdentity identity;
  CampaignHeader header;
  std::vector<LawTally> tallies;  // per law
};

// Reads a shard file's record; std::runtime_error naming the file if it is not a complete shard
// (no HDF5 file, no shard record, tables not as long as its range).
ShardInfo read_shard(const std::string& path);

// Writes one shard, block by block, in run order.
class ShardWriter {
 public:
  ShardWriter(const std::string& dir, const CampaignFile& f, const CampaignIdentity& id, std::uint64_t shard,
              std::uint64_t shards);
  ~ShardWriter();  // without commit(): the temporary removed
  ShardWriter(const ShardWriter&) = delete;
  ShardWriter& operator=(const ShardWriter&) = delete;
  // The results of runs runs[0] … (the next of the shard's range, in order) and their draws
  // (draws[law][i], table_draws).
  void add(const std::vector<std::uint64_t>& runs, const CampaignResults& results,
           const std::vector<std::vector<DrawRow>>& draws);
  // Renames the complete shard into place; std::logic_error if not every run was added.
  ShardInfo commit();
  const std::string& final_path() const noexcept { return final_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string final_;
};

// The draws of law `law`'s runs as its run table keeps them: the dry run's cells (the run built
// from its draw, dispersion.hpp) as numbers, a cell of k numbers (the nominal run's) as k columns.
std::vector<std::string> table_draw_columns(const Campaign& c, std::size_t law);
// [law][i]: the draws of runs[i] for each law.
std::vector<std::vector<DrawRow>> table_draws(const Campaign& c, const std::vector<std::uint64_t>& runs, int threads);

// Called after each block with the runs of the shard flown so far.
using ShardProgress = std::function<void(std::uint64_t flown, std::uint64_t of)>;

// Flies shard `shard` of `shards` on `threads` threads and writes it into `dir` (which exists),
// first removing the temporaries of this shard a killed process left there. std::invalid_argument
// for a bad shard or an existing shard file (named).
ShardInfo fly_shard(const CampaignFile& f, const CampaignIdentity& id, std::uint64_t shard, std::uint64_t shards,
                    const std::string& dir, int threads, std::size_t lanes, const ShardProgress& progress = {});

// The shards of `shards` in `dir`: for each index, the complete shard of this campaign (kept), or
// none (to fly). A shard file of another campaign, version or shard count, or one that is not a
// complete shard, is refused: std::invalid_argument naming it. Temporaries are not looked at.
std::vector<bool> complete_shards(const std::string& dir, const CampaignIdentity& id, std::uint64_t shards);

}  // namespace etalon
