#include "app/report/report_directory.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <stdexcept>

#include <fcntl.h>
#include <stdlib.h>

namespace etalon::app {
namespace fs = std::filesystem;

namespace {
// `inner` is `outer` or below it (both absolute and normalized).
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (o->empty()) continue;   // a trailing separator
    else if (i == inner.end() || *i != *o) return false;
  return true;
}

fs::path normalized(const std::string& p) {
  std::error_code ec;
  fs::path n = fs::weakly_canonical(fs::absolute(p), ec);
  if (ec) n = fs::absolute(p).lexically_normal();
  return n;
}

// mkdtemp on `dir`/`prefix`XXXXXX; "" (errno set) if it fails.
fs::path temporary(const fs::path& dir, const std::string& prefix) {
  std::string name = (dir / (prefix + "XXXXXX")).string();
  return mkdtemp(name.data()) ? fs::path(name) : fs::path();
}
}  // namespace

fs::path checked_report_dir(const std::string& dir, const std::vector<std::string>& inputs) {
  if (dir.empty()) throw std::invalid_argument("report directory '' is empty");
  const fs::path p = normalized(dir);
  const std::string named = "report directory '" + dir + "'";
  if (!p.has_filename() || p == p.root_path() || p.filename() == "." || p.filename() == "..")
    throw std::invalid_argument(named + " names no directory of its own (" + p.string() + ")");
  for (const std::string& input : inputs)
    if (within(normalized(input), p))
      throw std::invalid_argument(named + " is or contains the input '" + input +
                                  "' (the report replaces the directory whole): write it elsewhere");
  std::error_code ec;
  const fs::file_status s = fs::status(p, ec);
  if (fs::exists(s) && !fs::is_directory(s)) throw std::invalid_argument(named + " exists and is not a directory");
  if (fs::is_directory(s)) {
    fs::directory_iterator it(p, ec);
    if (ec) throw std::invalid_argument(named + " cannot be read: " + ec.message());
    for (; it != fs::directory_iterator(); it.increment(ec)) {
      const std::string entry = it->path().filename().string();
      if (std::find(std::begin(report_entries), std::end(report_entries), entry) == std::end(report_entries))
        throw std::invalid_argument(named + " holds '" + entry +
                                    "', which is not an etalon report's (index.html, plots, data, plots.gp, "
                                    "gnuplot.log, katex; the report replaces the directory whole): choose a new or "
                                    "empty directory");
    }
    if (ec) throw std::invalid_argument(named + " cannot be read: " + ec.message());
  }
  return p;
}

ReportDirectory::ReportDirectory(const fs::path& dir) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_.parent_path(), ec);
  if (ec) throw std::invalid_argument("report directory '" + dir_.string() + "': its parent cannot be created: " + ec.message());
  work_ = temporary(dir_.parent_path(), "." + dir_.filename().string() + ".partial-");
  if (work_.empty())
    throw std::invalid_argument("report directory '" + dir_.string() + "': cannot create a directory in '" +
                                dir_.parent_path().string() + "': " + std::strerror(errno));
}

ReportDirectory::~ReportDirectory() {
  std::error_code ec;
  if (!published_ && !work_.empty()) fs::remove_all(work_, ec);
}

void ReportDirectory::publish() {
  const std::string from = work_.string(), to = dir_.string();
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir_, ec))) {
    if (std::rename(from.c_str(), to.c_str()) != 0)
      throw std::runtime_error("cannot rename '" + from + "' to '" + to + "': " + std::strerror(errno));
    published_ = true;
    return;
  }
#ifdef RENAME_EXCHANGE
  // Linux: the two directories swap in one step; the temporary then holds the old report.
  if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0) {
    published_ = true;
    fs::remove_all(work_, ec);
    return;
  }
#endif
  // POSIX: the old report aside (over an empty directory of our own), the new one in, the old removed.
  const fs::path aside = temporary(dir_.parent_path(), "." + dir_.filename().string() + ".old-");
  if (aside.empty())
    throw std::runtime_error("cannot create a directory in '" + dir_.parent_path().string() + "': " + std::strerror(errno));
  if (std::rename(to.c_str(), aside.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    fs::remove(aside, ec);
    throw std::runtime_error("cannot move the old report '" + to + "' aside: " + why);
  }
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::rename(aside.c_str(), to.c_str());   // the old one back
    throw std::runtime_error("cannot rename '" + from + "' to '" + to + "': " + why);
  }
  published_ = true;
  fs::remove_all(aside, ec);
}

}  // namespace etalon::app
