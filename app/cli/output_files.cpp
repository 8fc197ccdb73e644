#include "app/cli/output_files.hpp"

#include "app/cli/terminal_text.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <system_error>

namespace etalon::app {

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& path) { return "'" + terminal_text(path, kEchoPathChars) + "'"; }

[[noreturn]] void refuse(const std::string& option, const std::string& path, const std::string& why) {
  throw std::invalid_argument(option + " " + quoted(path) + ": " + why);
}

std::string canonical_of(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path).lexically_normal().string() : p.string();
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

}  // namespace

OutputFiles::~OutputFiles() {
  if (committed_) return;
  std::error_code ignored;
  for (const Entry& e : entries_)
    if (e.output && !e.temporary.empty()) fs::remove(e.temporary, ignored);
  for (auto it = created_directories_.rbegin(); it != created_directories_.rend(); ++it)
    if (fs::is_empty(*it, ignored)) fs::remove(*it, ignored);
}

void OutputFiles::check_distinct(const Entry& e) const {
  for (const Entry& other : entries_) {
    if (!e.output && !other.output) continue;
    if (e.canonical == other.canonical || same_file(e.path, other.path)) {
      const Entry& out = e.output ? e : other;
      const Entry& in = e.output ? other : e;
      refuse(out.what, out.path,
             "is also " + (in.output ? "the output of " + in.what : "the run's " + in.what) + " " +
                 quoted(in.path) + (in.output ? "" : ": it would be overwritten"));
    }
  }
}

void OutputFiles::input(const std::string& what, const std::string& path) {
  Entry e{what, path, canonical_of(path), "", false};
  check_distinct(e);
  entries_.push_back(e);
}

void OutputFiles::directory(const std::string& option, const std::string& path) {
  if (path.empty()) refuse(option, path, "an empty path");
  const Entry e{option, path, canonical_of(path), "", true};   // no temporary: nothing to rename
  check_distinct(e);
  entries_.push_back(e);
  std::error_code ec;
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec)) refuse(option, path, "exists and is not a directory");
    return;
  }
  // Create the missing levels one by one, remembering them for the rollback.
  fs::path missing = fs::absolute(path).lexically_normal();
  std::vector<fs::path> levels;
  for (fs::path p = missing; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    levels.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = levels.rbegin(); it != levels.rend(); ++it) {
    if (!fs::create_directory(*it, ec) || ec)
      refuse(option, path, "cannot create directory " + quoted(it->string()) + ": " + ec.message());
    created_directories_.push_back(it->string());
  }
}

std::string OutputFiles::add(const std::string& option, const std::string& path) {
  if (path.empty()) refuse(option, path, "an empty path");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::is_directory(st)) refuse(option, path, "is a directory");
  if (fs::exists(st) && !fs::is_regular_file(st)) refuse(option, path, "exists and is not a regular file");
  const fs::path dir = fs::path(path).parent_path();
  if (!dir.empty() && !fs::is_directory(dir, ec))
    refuse(option, path, "directory " + quoted(dir.string()) + " does not exist");
  Entry e{option, path, canonical_of(path), "", true};
  check_distinct(e);
  // The temporary beside the output (rename stays within one file system); created now, so an
  // unwritable place is found before the run.
  for (int n = 0; n < 100 && e.temporary.empty(); ++n) {
    const std::string name = path + ".partial" + (n ? "." + std::to_string(n) : "");
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      e.temporary = name;
    } else if (errno != EEXIST) {
      refuse(option, path, std::string("cannot be created: ") + std::strerror(errno));
    }
  }
  if (e.temporary.empty()) refuse(option, path, "no free temporary name beside it");
  entries_.push_back(e);
  return e.temporary;
}

const std::string& OutputFiles::temporary(const std::string& path) const {
  for (const Entry& e : entries_)
    if (e.output && e.path == path) return e.temporary;
  throw std::logic_error("output " + path + " was not declared");
}

void OutputFiles::discard(const std::string& path) {
  for (Entry& e : entries_)
    if (e.output && e.path == path) {
      std::error_code ignored;
      fs::remove(e.temporary, ignored);
      e.temporary.clear();
    }
}

void OutputFiles::commit() {
  for (const Entry& e : entries_) {
    if (!e.output || e.temporary.empty()) continue;
    std::error_code ec;
    fs::rename(e.temporary, e.path, ec);
    if (ec) throw std::runtime_error("cannot rename " + quoted(e.temporary) + " to " + quoted(e.path) + ": " + ec.message());
  }
  committed_ = true;
}

void write_text_file(const std::string& path, const std::function<void(std::FILE*)>& write) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> guard(f, &std::fclose);
  write(f);
  const bool failed = std::ferror(f) != 0;
  if (std::fclose(guard.release()) != 0 || failed) throw std::runtime_error("error writing " + path);
}

void write_json_file(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  out.close();
  if (!out) throw std::runtime_error("cannot write JSON file " + quoted(path));
}

}  // namespace etalon::app
