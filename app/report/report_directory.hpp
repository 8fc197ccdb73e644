#pragma once
// The report's directory, built aside and published whole: the page, its plots and its data are
// written into a temporary directory next to DIR (same filesystem), which replaces DIR by rename
// only when everything is written. A failed run removes the temporary and leaves DIR as it was.
#include <filesystem>
#include <string>
#include <vector>

namespace etalon::app {

// The files an etalon report directory holds (top level); an existing DIR is replaced only if it is
// empty or holds nothing else.
inline constexpr const char* report_entries[] = {"index.html", "plots", "data", "plots.gp", "gnuplot.log",
                                                 "katex"};   // KaTeX, copied (math_render.hpp)

// DIR made absolute and normalized, checked before any work: not the root, not an existing
// non-directory, an existing directory only if it is empty or an earlier report (report_entries
// only), neither equal to nor containing any of `inputs` (the run's files and directories).
// std::invalid_argument naming DIR (and the input or entry) otherwise.
std::filesystem::path checked_report_dir(const std::string& dir, const std::vector<std::string>& inputs);

class ReportDirectory {
 public:
  // Creates DIR's parent if needed and the temporary DIR/../.NAME.partial-XXXXXX.
  explicit ReportDirectory(const std::filesystem::path& dir);
  ReportDirectory(const ReportDirectory&) = delete;
  ReportDirectory& operator=(const ReportDirectory&) = delete;
  // Removes the temporary unless published.
  ~ReportDirectory();

  const std::filesystem::path& work() const { return work_; }
  const std::filesystem::path& dir() const { return dir_; }

  // Puts the temporary in DIR's place: an existing DIR is renamed aside, the temporary renamed in,
  // the old one removed (a failed rename puts the old one back). std::runtime_error on failure.
  void publish();

 private:
  std::filesystem::path dir_, work_;
  bool published_ = false;
};

}  // namespace etalon::app
