#include "etalon/runtime/campaign/distributed_campaign.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace etalon {

namespace {

// RunResult as bytes: the fixed fields, then the message's length and bytes. Doubles travel as
// their bit patterns (exact, infinities included).
class Writer {
 public:
  template <class T>
  void put(const T& x) {
    const auto* p = reinterpret_cast<const char*>(&x);
    bytes_.insert(bytes_.end(), p, p + sizeof x);
  }
  void put(const RunResult& r) {
    put(r.run), put(static_cast<std::uint8_t>(r.outcome));
    for (double x : {r.phi0_deg, r.rate0, r.settling_time, r.peak_rate, r.peak_torque, r.max_mu_error,
                     r.final_error_deg, r.final_rate, r.end_time, r.saturated_time, r.predicted_settling_time,
                     r.max_phi_deviation_deg})
      put(x);
    put(r.samples);
    put(r.sign_switches);
    put(static_cast<std::uint64_t>(r.message.size()));
    bytes_.insert(bytes_.end(), r.message.begin(), r.message.end());
  }
  const std::vector<char>& bytes() const noexcept { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class Reader {
 public:
  Reader(const char* p, const char* end) : p_(p), end_(end) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T x;
    std::memcpy(&x, p_, sizeof x);
    p_ += sizeof x;
    return x;
  }
  RunResult result() {
    RunResult r;
    r.run = get<std::uint64_t>();
    r.outcome = static_cast<RunOutcome>(get<std::uint8_t>());
    for (double* x : {&r.phi0_deg, &r.rate0, &r.settling_time, &r.peak_rate, &r.peak_torque, &r.max_mu_error,
                      &r.final_error_deg, &r.final_rate, &r.end_time, &r.saturated_time, &r.predicted_settling_time,
                      &r.max_phi_deviation_deg})
      *x = get<double>();
    r.samples = get<std::uint64_t>();
    r.sign_switches = get<std::uint64_t>();
    const auto n = get<std::uint64_t>();
    need(n);
    r.message.assign(p_, p_ + n);
    p_ += n;
    return r;
  }

 private:
  void need(std::uint64_t n) const {
    if (static_cast<std::uint64_t>(end_ - p_) < n) throw std::runtime_error("a rank's gathered results are truncated");
  }
  const char* p_;
  const char* end_;
};

}  // namespace

bool launched_under_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

MpiSession::MpiSession() {
  if (!launched_under_mpi()) return;
  MPI_Init(nullptr, nullptr);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  if (active_) MPI_Finalize();
}

bool MpiSession::any(bool flag) const {
  if (!active_) return flag;
  int in = flag ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return out != 0;
}

void MpiSession::abort(int code) const {
  if (active_) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

std::vector<std::uint64_t> runs_of_rank(const std::vector<std::uint64_t>& runs, int rank, int size) {
  if (size < 1 || rank < 0 || rank >= size)
    throw std::invalid_argument("rank " + std::to_string(rank) + " of " + std::to_string(size) + " is no rank");
  std::vector<std::uint64_t> mine;
  for (std::size_t i = static_cast<std::size_t>(rank); i < runs.size(); i += static_cast<std::size_t>(size))
    mine.push_back(runs[i]);
  return mine;
}

double fly_blocks_distributed(const Campaign& campaign, std::uint64_t first, std::uint64_t count, int threads,
                              const MpiSession& mpi, std::size_t lanes, const BlockSink& sink) {
  const auto start = std::chrono::steady_clock::now();
  const int size = mpi.active() ? mpi.size() : 1, rank = mpi.active() ? mpi.rank() : 0;
  // Over ranks, at least four blocks a rank where the runs allow (every rank flies, and a rank that
  // finishes early waits for at most a quarter of another's share).
  const std::uint64_t block =
      size == 1 ? shard_block_runs
                : std::clamp<std::uint64_t>((count + 4 * static_cast<std::uint64_t>(size) - 1) / (4 * static_cast<std::uint64_t>(size)),
                                            1, shard_block_runs);
  const std::uint64_t blocks = (count + block - 1) / block;
  auto runs_of_block = [&](std::uint64_t b) {
    const std::uint64_t from = first + b * block, n = std::min(block, first + count - from);
    std::vector<std::uint64_t> runs(n);
    for (std::uint64_t k = 0; k < n; ++k) runs[k] = from + k;
    return runs;
  };
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const int owner = static_cast<int>(b % static_cast<std::uint64_t>(size));
    if (owner != rank && rank != 0) continue;
    const std::vector<std::uint64_t> runs = runs_of_block(b);
    if (owner == rank) {
      const CampaignResults r = run_campaign(campaign, runs, threads, lanes);
      if (rank == 0) {
        sink(runs, r);
        continue;
      }
      Writer w;
      for (const auto& law : r.by_law)
        for (const RunResult& x : law) w.put(x);
      if (w.bytes().size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        throw std::runtime_error("rank " + std::to_string(rank) + ": a block's results exceed one MPI message");
      MPI_Send(w.bytes().data(), static_cast<int>(w.bytes().size()), MPI_CHAR, 0, 0, MPI_COMM_WORLD);
      continue;
    }
    // Rank 0: block b from its owner.
    MPI_Status status;
    MPI_Probe(owner, 0, MPI_COMM_WORLD, &status);
    int bytes = 0;
    MPI_Get_count(&status, MPI_CHAR, &bytes);
    std::vector<char> buffer(static_cast<std::size_t>(bytes));
    MPI_Recv(buffer.data(), bytes, MPI_CHAR, owner, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    Reader rd(buffer.data(), buffer.data() + buffer.size());
    CampaignResults r;
    r.by_law.assign(campaign.laws.size(), std::vector<RunResult>(runs.size()));
    for (auto& law : r.by_law)
      for (RunResult& x : law) x = rd.result();
    sink(runs, r);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void fly_shards_distributed(const CampaignFile& f, const CampaignIdentity& id, const std::vector<std::uint64_t>& todo,
                            std::uint64_t shards, const std::string& dir, int threads, const MpiSession& mpi,
                            std::size_t lanes, const ShardProgress& progress) {
  const int size = mpi.active() ? mpi.size() : 1, rank = mpi.active() ? mpi.rank() : 0;
  bool failed = false;
  for (std::size_t i = static_cast<std::size_t>(rank); i < todo.size(); i += static_cast<std::size_t>(size)) {
    try {
      fly_shard(f, id, todo[i], shards, dir, threads, lanes, progress);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "etalon: rank %d, shard %llu: %s\n", rank, static_cast<unsigned long long>(todo[i]), e.what());
      failed = true;
      break;
    }
  }
  if (mpi.any(failed)) throw std::runtime_error("a rank could not fly its shards (its message above); --resume completes them");
}

}  // namespace etalon
