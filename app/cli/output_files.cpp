#include "app/cli/output_files.hpp"

#include "etalon/runtime/scenario/echoed_text.hpp"

#include <fcntl.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>
#include <system_error>

namespace etalon::app {

namespace fs = std::filesystem;

namespace {

std::string shown_path(const std::string& path) { return "'" + terminal_text(path, kEchoPathChars) + "'"; }

[[noreturn]] void refuse(const std::string& option, const std::string& path, const std::string& why) {
  throw std::invalid_argument(option + " " + shown_path(path) + ": " + why);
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

// --- The table of temporaries and the signal handler -------------------------------------------
// Fixed storage, so the handler reads it without allocating: a slot's path is written while its
// state is kWriting (the handler skips it), then published by a release store of its kind. Slots
// are taken in turn and reused only after every other one (a handler in another thread never
// reads a path being rewritten in practice: 256 temporaries would have to come and go meanwhile).
constexpr int kSlots = 256;
constexpr std::size_t kSlotPath = 4096;
constexpr int kFree = 0, kWriting = 1, kFile = 2, kDirectory = 3, kTree = 4;
char slot_path[kSlots][kSlotPath];
std::atomic<int> slot_state[kSlots];
std::atomic<int> next_slot{0};
std::atomic<int> publishing{0};   // threads inside a PublishSection
std::atomic<int> stopping{0};     // 1: a handler is removing the temporaries, 2: it is done
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Removes everything below the open directory `dir` (closed here), depth-first, with
// async-signal-safe calls only (getdents64 through syscall, unlinkat, openat); a bounded depth.
void remove_below(int dir, int depth) {
  alignas(8) char buf[2048];
  for (int pass = 0; pass < 64; ++pass) {
    bool removed = false;
    ::lseek(dir, 0, SEEK_SET);
    for (;;) {
      const long n = ::syscall(SYS_getdents64, dir, buf, sizeof buf);
      if (n <= 0) break;
      for (long off = 0; off < n;) {
        const char* rec = buf + off;
        unsigned short reclen;
        std::memcpy(&reclen, rec + 16, sizeof reclen);   // struct linux_dirent64: ino, off, reclen
        const char* name = rec + 19;
        off += reclen;
        if (name[0] == '.' && (name[1] == 0 || (name[1] == '.' && name[2] == 0))) continue;
        if (::unlinkat(dir, name, 0) == 0) {
          removed = true;
          continue;
        }
        if (errno != EISDIR && errno != EPERM) continue;
        if (depth < 16) {
          const int sub = ::openat(dir, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
          if (sub >= 0) remove_below(sub, depth + 1);
        }
        if (::unlinkat(dir, name, AT_REMOVEDIR) == 0) removed = true;
      }
    }
    if (!removed) break;
  }
  ::close(dir);
}

void remove_temporaries_now() {
  // Newest first: a directory's files before the directory.
  for (int i = kSlots; i-- > 0;) {
    const int state = slot_state[i].load(std::memory_order_acquire);
    const char* path = slot_path[i];
    if (state == kFile) {
      ::unlink(path);
    } else if (state == kDirectory) {
      ::rmdir(path);
    } else if (state == kTree) {
      const int dir = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
      if (dir >= 0) remove_below(dir, 0);
      ::rmdir(path);
    }
  }
}

extern "C" void on_stop_signal(int sig) {
  const int saved_errno = errno;
  const struct timespec ms{0, 1000000};
  if (stopping.exchange(1) == 0) {
    // A commit in another thread: let it finish (the set is then whole), at most 10 s.
    for (int i = 0; i < 10000 && publishing.load() != 0; ++i) ::nanosleep(&ms, nullptr);
    remove_temporaries_now();
    stopping.store(2);
  } else {
    // Another thread's handler is removing the temporaries: the process ends after it, at most 10 s.
    for (int i = 0; i < 10000 && stopping.load() != 2; ++i) ::nanosleep(&ms, nullptr);
  }
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  ::raise(sig);   // pending until the handler returns (the signal is blocked in it), then fatal
  errno = saved_errno;
}

void install_handler() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const int sig : kSignals) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;   // nohup: ignored
      struct sigaction sa {};
      sa.sa_handler = on_stop_signal;
      sigemptyset(&sa.sa_mask);
      for (const int other : kSignals) sigaddset(&sa.sa_mask, other);   // one handler at a time per thread
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

// A fresh name for a temporary beside `path`: DIR/.NAME.partial-XXXXXX (NAME's first 200 bytes).
std::string temporary_name(const std::string& path) {
  static std::mutex m;
  static std::mt19937_64 random{std::random_device{}() ^
                                static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
                                static_cast<std::uint64_t>(::getpid())};
  static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  const fs::path p(path);
  std::string name = "." + p.filename().string().substr(0, 200) + ".partial-";
  {
    const std::lock_guard<std::mutex> lock(m);
    for (int k = 0; k < 6; ++k) name += kAlphabet[random() % (sizeof kAlphabet - 1)];
  }
  return (p.parent_path() / name).string();
}

}  // namespace

int register_temporary(const std::string& path, TemporaryKind kind) {
  install_handler();
  std::error_code ec;
  const std::string absolute = fs::absolute(path, ec).string();
  if (ec || absolute.size() >= kSlotPath) throw std::runtime_error("temporary " + shown_path(path) + ": path too long");
  for (int tries = 0; tries < kSlots; ++tries) {
    const int i = next_slot.fetch_add(1) % kSlots;
    int expected = kFree;
    if (!slot_state[i].compare_exchange_strong(expected, kWriting)) continue;
    std::memcpy(slot_path[i], absolute.c_str(), absolute.size() + 1);
    slot_state[i].store(kind == TemporaryKind::file ? kFile : kind == TemporaryKind::directory ? kDirectory : kTree,
                        std::memory_order_release);
    return i;
  }
  throw std::runtime_error("temporary " + shown_path(path) + ": more than " + std::to_string(kSlots) +
                           " temporaries at once");
}

void unregister_temporary(int slot) {
  if (slot >= 0 && slot < kSlots) slot_state[slot].store(kFree, std::memory_order_release);
}

PublishSection::PublishSection() {
  sigset_t hold;
  sigemptyset(&hold);
  for (const int sig : kSignals) sigaddset(&hold, sig);
  pthread_sigmask(SIG_BLOCK, &hold, &saved_mask_);
  publishing.fetch_add(1);
}

PublishSection::~PublishSection() {
  publishing.fetch_sub(1);
  pthread_sigmask(SIG_SETMASK, &saved_mask_, nullptr);   // a held signal is delivered now
}

OutputFiles::~OutputFiles() {
  if (committed_) return;
  std::error_code ignored;
  for (const Entry& e : entries_)
    if (e.output && !e.temporary.empty()) {
      fs::remove(e.temporary, ignored);
      unregister_temporary(e.slot);
    }
  for (auto it = created_directories_.rbegin(); it != created_directories_.rend(); ++it) {
    if (fs::is_empty(it->first, ignored)) fs::remove(it->first, ignored);
    unregister_temporary(it->second);
  }
}

void OutputFiles::check_distinct(const Entry& e) const {
  for (const Entry& other : entries_) {
    if (!e.output && !other.output) continue;
    if (e.canonical == other.canonical || same_file(e.path, other.path)) {
      const Entry& out = e.output ? e : other;
      const Entry& in = e.output ? other : e;
      refuse(out.what, out.path,
             "is also " + (in.output ? "the output of " + in.what : "the run's " + in.what) + " " +
                 shown_path(in.path) + (in.output ? "" : ": it would be overwritten"));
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
      refuse(option, path, "cannot create directory " + shown_path(it->string()) + ": " + ec.message());
    created_directories_.emplace_back(it->string(), -1);
    created_directories_.back().second = register_temporary(it->string(), TemporaryKind::directory);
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
    refuse(option, path, "directory " + shown_path(dir.string()) + " does not exist");
  Entry e{option, path, canonical_of(path), "", true};
  check_distinct(e);
  // The temporary beside the output (rename stays within one file system), under a fresh random
  // name (a stale one of a killed run is never in the way); created now, so an unwritable place is
  // found before the run, and registered before it exists, so a signal never leaves it behind.
  for (int n = 0; n < 100 && e.temporary.empty(); ++n) {
    const std::string name = temporary_name(path);
    e.slot = register_temporary(name, TemporaryKind::file);
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      e.temporary = name;
      break;
    }
    const int error = errno;
    unregister_temporary(e.slot);
    e.slot = -1;
    if (error != EEXIST) refuse(option, path, std::string("cannot be created: ") + std::strerror(error));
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
      unregister_temporary(e.slot);
      e.slot = -1;
      e.temporary.clear();
    }
}

void OutputFiles::commit() {
  const PublishSection publishing_now;   // a signal waits for the whole set
  for (Entry& e : entries_) {
    if (!e.output || e.temporary.empty()) continue;
    std::error_code ec;
    fs::rename(e.temporary, e.path, ec);
    if (ec) throw std::runtime_error("cannot rename " + shown_path(e.temporary) + " to " + shown_path(e.path) + ": " + ec.message());
    unregister_temporary(e.slot);
    e.slot = -1;
  }
  for (const auto& [dir, slot] : created_directories_) unregister_temporary(slot);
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
  if (!out) throw std::runtime_error("cannot write JSON file " + shown_path(path));
}

}  // namespace etalon::app
