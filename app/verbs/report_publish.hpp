#pragma once
// etalon report's directory, built aside and published whole: the page, its plots and its data are
// written into a temporary directory next to DIR (same filesystem), which replaces DIR by rename
// only when everything is written. A failed run removes the temporary and leaves DIR as it was; so
// does a run stopped by SIGINT, SIGTERM or SIGHUP (the temporary is in the table of temporaries,
// app/cli/output_files.hpp, which the signal handler empties). What DIR may hold, and its
// manifest: report/report_directory.hpp.
#include <filesystem>

namespace etalon::app {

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
