#pragma once
// A campaign across processes and machines (MPI, Open MPI's C API): rank r of n flies the runs
// whose position i in the run list has i mod n = r (on its own threads, campaign_runner.hpp), and
// rank 0 gathers every rank's results into the run list's order. Since a run is a pure function of
// (campaign, run index), the gathered results equal a single process's, whatever n and the thread
// counts. Linked as etalon_campaign_mpi, beside etalon_campaign (which needs no MPI).
#include "etalon/runtime/campaign/campaign_runner.hpp"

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

// Every rank calls it with the same campaign and run list; rank 0 returns the results of all of
// `runs` in their order (wall_s: rank 0's time for the runs and the gathering), the other ranks
// their own part only.
CampaignResults run_campaign_distributed(const Campaign& campaign, const std::vector<std::uint64_t>& runs,
                                         int threads, const MpiSession& mpi, std::size_t lanes);

}  // namespace etalon
