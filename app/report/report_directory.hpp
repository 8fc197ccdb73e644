#pragma once
// The report's directory, built aside and published whole: the page, its plots and its data are
// written into a temporary directory next to DIR (same filesystem), which replaces DIR by rename
// only when everything is written. A failed run removes the temporary and leaves DIR as it was; so
// does a run stopped by SIGINT, SIGTERM or SIGHUP (the temporary is in the table of temporaries,
// app/cli/output_files.hpp, which the signal handler empties).
//
// A report directory holds a manifest, DIR/.etalon-manifest, written last: every directory and
// regular file of the report with its size and FNV-1a hash. An existing DIR is replaced only when
// it is empty or its content is exactly what its manifest lists (files the report wrote, unchanged
// since): a file of the user's anywhere in it (DIR/data/notes.txt), a changed file, a symbolic link
// or a directory without a manifest is refused by name, so the replacement never deletes anything
// but an earlier report.
#include <filesystem>
#include <string>
#include <vector>

namespace etalon::app {

// The manifest's name in DIR.
inline constexpr const char* report_manifest = ".etalon-manifest";

// DIR made absolute and normalized, checked before any work: not the root, not an existing
// non-directory, an existing directory only if it is empty or an earlier report whose content is
// exactly its manifest's, neither equal to nor containing any of `inputs` (the run's files and
// directories). std::invalid_argument naming DIR (and the input, the first foreign or changed
// file) otherwise.
std::filesystem::path checked_report_dir(const std::string& dir, const std::vector<std::string>& inputs);

class ReportDirectory {
 public:
  // Creates DIR's parent if needed and the temporary DIR/../.NAME.partial-XXXXXX (registered for
  // removal on a signal).
  explicit ReportDirectory(const std::filesystem::path& dir);
  ReportDirectory(const ReportDirectory&) = delete;
  ReportDirectory& operator=(const ReportDirectory&) = delete;
  // Removes the temporary unless published.
  ~ReportDirectory();

  const std::filesystem::path& work() const { return work_; }
  const std::filesystem::path& dir() const { return dir_; }

  // Writes the manifest of the temporary, then puts the temporary in DIR's place: an existing DIR
  // is renamed aside, the temporary renamed in, the old one removed (a failed rename puts the old
  // one back); a signal meanwhile waits for the exchange. std::runtime_error on failure.
  void publish();

 private:
  std::filesystem::path dir_, work_;
  int slot_ = -1;   // work_ in the table of temporaries
  bool published_ = false;
};

}  // namespace etalon::app
