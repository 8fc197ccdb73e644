#include "app/verbs/report_publish.hpp"

#include "app/cli/output_files.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"
#include "report/report_directory.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include <fcntl.h>
#include <stdlib.h>

namespace etalon::app {
namespace fs = std::filesystem;

namespace {
// mkdtemp on `dir`/`prefix`XXXXXX; "" (errno set) if it fails.
fs::path temporary(const fs::path& dir, const std::string& prefix) {
  std::string name = (dir / (prefix + "XXXXXX")).string();
  return mkdtemp(name.data()) ? fs::path(name) : fs::path();
}

std::string shown_path(const std::string& path) { return "'" + terminal_text(path, kEchoPathChars) + "'"; }
}  // namespace

ReportDirectory::ReportDirectory(const fs::path& dir) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_.parent_path(), ec);
  if (ec) throw std::invalid_argument("report directory " + shown_path(dir_.string()) + ": its parent cannot be created: " + ec.message());
  {
    const PublishSection held;   // no signal between the folder and its registration
    work_ = temporary(dir_.parent_path(), "." + dir_.filename().string() + ".partial-");
    if (work_.empty())
      throw std::invalid_argument("report directory " + shown_path(dir_.string()) + ": cannot create a directory in " +
                                  shown_path(dir_.parent_path().string()) + ": " + std::strerror(errno));
    try {
      slot_ = register_temporary(work_.string(), TemporaryKind::tree);
    } catch (const std::exception&) {
      fs::remove(work_, ec);
      throw;
    }
  }
}

ReportDirectory::~ReportDirectory() {
  std::error_code ec;
  if (!published_ && !work_.empty()) fs::remove_all(work_, ec);
  unregister_temporary(slot_);
}

void ReportDirectory::publish() {
  const std::string from = work_.string(), to = dir_.string();
  std::error_code ec;
  // A file put into the earlier report while this one ran is the user's: refused, as before the run.
  if (fs::is_directory(fs::symlink_status(dir_, ec))) report::check_earlier_report(dir_, "report directory " + shown_path(to));
  report::write_manifest(work_);
  const PublishSection publishing;   // a signal waits for the exchange
  if (!fs::exists(fs::symlink_status(dir_, ec))) {
    if (std::rename(from.c_str(), to.c_str()) != 0)
      throw std::runtime_error("cannot rename " + shown_path(from) + " to " + shown_path(to) + ": " + std::strerror(errno));
    published_ = true;
    unregister_temporary(slot_);
    slot_ = -1;
    return;
  }
#ifdef RENAME_EXCHANGE
  // Linux: the two directories swap in one step; the temporary then holds the old report.
  if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0) {
    published_ = true;
    fs::remove_all(work_, ec);
    unregister_temporary(slot_);
    slot_ = -1;
    return;
  }
#endif
  // POSIX: the old report aside (over an empty directory of our own), the new one in, the old removed.
  const fs::path aside = temporary(dir_.parent_path(), "." + dir_.filename().string() + ".old-");
  if (aside.empty())
    throw std::runtime_error("cannot create a directory in " + shown_path(dir_.parent_path().string()) + ": " + std::strerror(errno));
  if (std::rename(to.c_str(), aside.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    fs::remove(aside, ec);
    throw std::runtime_error("cannot move the old report " + shown_path(to) + " aside: " + why);
  }
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::rename(aside.c_str(), to.c_str());   // the old one back
    throw std::runtime_error("cannot rename " + shown_path(from) + " to " + shown_path(to) + ": " + why);
  }
  published_ = true;
  unregister_temporary(slot_);
  slot_ = -1;
  fs::remove_all(aside, ec);
}

}  // namespace etalon::app
