#pragma once
// A campaign across processes and machines (MPI, Open MPI's C API): the ranks fly blocks of runs
// in turn and rank 0 receives them in run order, or the ranks share the shards of a campaign on a
// shared directory (campaign_shard.hpp). Since a run is a pure function of (campaign, run index),
// the results equal a single process's, whatever the ranks and the thread counts. Linked as
// etalon_campaign_mpi, beside etalon_campaign (which needs no MPI).
#include "etalon/runtime/campaign/campaign_runner.hpp"
#include "etalon/runtime/campaign/campaign_shard.hpp"

#include <functional>
#include <string>

#include <cstdint>
#include <vector>

namespace etalon {

// True when this process was started by an MPI launcher (Open MPI's mpirun/mpiexec, or srun
// and other PMI/PMIx launchers); a plain start never initializes MPI.
bool launched_under_mpi();

// MPI_Init on construction when launched_under_mpi() (rank 0 of 1 otherwise), MPI_Finalize on
// destruction. One per process.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const noexcept { return rank_; }
  int size() const noexcept { return size_; }
  bool active() const noexcept { return active_; }
  // Every rank's value of a flag, OR-ed (a refusal on any rank stops all of them alike).
  bool any(bool flag) const;
  // MPI_Abort with `code` (a rank that cannot go on must not leave the others waiting).
  [[noreturn]] void abort(int code) const;

 private:
  bool active_ = false;
  int rank_ = 0;
  int size_ = 1;
};

// The runs of this rank (run list positions i with i mod size = rank).
std::vector<std::uint64_t> runs_of_rank(const std::vector<std::uint64_t>& runs, int rank, int size);

// Receives a block of runs and their results, on rank 0, in run order.
using BlockSink = std::function<void(const std::vector<std::uint64_t>& runs, const CampaignResults& results)>;

// Every rank calls it with the same campaign and range: the runs first … first + count − 1 in
// blocks (shard_block_runs, smaller over ranks so that each has four or more), block b flown by
// rank b mod size (on its threads) and sent to rank 0,
// which hands the blocks to `sink` in order (its own among them). Rank 0 holds one block at a
// time, so memory does not grow with the runs. Returns the wall time of the runs on this rank.
double fly_blocks_distributed(const Campaign& campaign, std::uint64_t first, std::uint64_t count, int threads,
                              const MpiSession& mpi, std::size_t lanes, const BlockSink& sink);

// Every rank calls it: the shards `todo` (indices of `shards`) shared among the ranks (position
// mod size), each flown and written into `dir` by its rank (fly_shard); returns when every rank
// is done. A rank that fails reports on stderr and the call throws on every rank.
void fly_shards_distributed(const CampaignFile& f, const CampaignIdentity& id, const std::vector<std::uint64_t>& todo,
                            std::uint64_t shards, const std::string& dir, int threads, const MpiSession& mpi,
                            std::size_t lanes, const ShardProgress& progress = {});

}  // namespace etalon
