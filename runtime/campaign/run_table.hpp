#pragma once
// A campaign's per-run results as an HDF5 file (Debian's libhdf5, its C API), read by h5py,
// pandas, MATLAB: one table per law, the group "/<law id>", whose columns are equal-length 1-D
// datasets, each with its "units" attribute:
//   run (uint64), outcome, message (UTF-8 strings), outcome_code (uint64: RunOutcome's order), the figures of RunResult (float64; samples
//   and sign_switches uint64) and the run's draws, "draw.<column>" (float64: the dry run's columns,
//   dispersion.hpp, a column of several numbers as "draw.<column>.<i>"; NaN where the dry run has
//   no number, a run refused before its draw or its build).
// The group's attributes: "equations", "baseline" (0/1), "index" (the law's place in the
// campaign); the file's "laws" attribute lists the groups in that order. Written in blocks of
// rows (chunked, extendable datasets), read back in blocks: memory does not grow with the runs.
// Errors are std::runtime_error naming the file (HDF5's own error printing is turned off).
#include "etalon/runtime/campaign/run_outcome.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace etalon {

struct TableLaw {
  std::string id, equations;
  bool baseline = false;
  std::vector<std::string> draw_columns;  // without the "draw." prefix
};

// One row's draws, in the order of its law's draw columns.
using DrawRow = std::vector<double>;

class RunTableWriter {
 public:
  // Creates `path` (which must not exist); `rows`: the rows each law's table will have (its
  // chunks are no larger).
  RunTableWriter(const std::string& path, const std::vector<TableLaw>& laws, std::uint64_t rows);
  ~RunTableWriter();
  RunTableWriter(const RunTableWriter&) = delete;
  RunTableWriter& operator=(const RunTableWriter&) = delete;
  // Rows appended to law `law`'s table: results[i] with draws[i] (each as long as its draw columns).
  void append(std::size_t law, const std::vector<RunResult>& results, const std::vector<DrawRow>& draws);
  void set_attribute(const std::string& name, const std::string& text);
  // Flushes and closes the file (its data on disk, fsync); the destructor closes without it.
  void close();
  const std::string& path() const noexcept { return path_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

class RunTableReader {
 public:
  explicit RunTableReader(const std::string& path);
  ~RunTableReader();
  RunTableReader(const RunTableReader&) = delete;
  RunTableReader& operator=(const RunTableReader&) = delete;
  const std::vector<TableLaw>& laws() const noexcept;
  std::uint64_t rows(std::size_t law) const;
  // Rows first … first + count − 1 of law `law`'s table; `draws` too when not null. figures_only:
  // the outcomes and the numeric figures alone (no run index, samples or message: a faster read).
  std::vector<RunResult> read(std::size_t law, std::uint64_t first, std::uint64_t count,
                              std::vector<DrawRow>* draws = nullptr, bool figures_only = false) const;
  // A string attribute of the root; std::runtime_error naming it when absent.
  std::string attribute(const std::string& name) const;
  bool has_attribute(const std::string& name) const;
  const std::string& path() const noexcept { return path_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
};

// Rows read and written per block by the campaign's readers (a few MB).
inline constexpr std::uint64_t table_block_rows = 1 << 15;

}  // namespace etalon
