#pragma once
// The output files of one run, written as a set. Each output is declared before any work and
// checked at once (std::invalid_argument naming the option and the path): a non-empty path, not a
// directory or another non-regular file, in an existing directory where a file can be created
// (its temporary, DIR/.NAME.partial-XXXXXX with a fresh random suffix, is created there now, so a
// stale temporary of an earlier run never blocks the output), not an input of the run and not
// another output of it (paths compared by std::filesystem::weakly_canonical, and by
// std::filesystem::equivalent when both exist). The run writes each output to its temporary;
// commit() renames them all into place once every one is complete. A set destroyed without
// commit() removes its temporaries (and the output directories it created, if empty), so a
// refused or failed run leaves no output, not even a part of the set.
//
// Stopped by a signal: every temporary of the process (these files, the directories they
// created, the report's folder being built) is registered in a fixed table, which a handler of
// SIGINT, SIGTERM and SIGHUP empties (async-signal-safe: unlink, rmdir, a bounded removal of a
// folder's tree) before it re-raises the signal with its default disposition, so the process
// ends with the signal's status (a shell shows 128 + N: 130, 143, 129) and leaves no temporary
// and no part of a set. A commit is atomic towards a signal: it is held off in the committing
// thread, and a handler running in another thread waits for the commit to end (the set is then
// complete) before the process ends.
#include <nlohmann/json.hpp>

#include <signal.h>

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace etalon::app {

class OutputFiles {
 public:
  OutputFiles() = default;
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  // An input of the run (`what`: "scenario file", "program.csv"): no output may be it.
  void input(const std::string& what, const std::string& path);
  // Declares the output `path` given by `option` ("--csv"); returns the temporary to write.
  std::string add(const std::string& option, const std::string& path);
  // A directory for outputs (crosscheck --csv DIR): must be a directory or creatable as one
  // (created now; removed again without commit() if it was created and is still empty).
  void directory(const std::string& option, const std::string& path);
  // The temporary of a declared output.
  const std::string& temporary(const std::string& path) const;
  // Leaves the declared output `path` unwritten: its temporary is removed, commit() skips it (a
  // diverged run's CSV).
  void discard(const std::string& path);
  // Renames every temporary into place (std::runtime_error naming the file if one cannot be).
  void commit();

 private:
  struct Entry {
    std::string what, path, canonical, temporary;
    bool output;
    int slot = -1;   // in the table of temporaries (register_temporary), -1 if none
  };
  void check_distinct(const Entry& e) const;
  std::vector<Entry> entries_;
  std::vector<std::pair<std::string, int>> created_directories_;   // path, slot
  bool committed_ = false;
};

// `j` as the JSON file `path` (2-space indent, a newline at the end; bytes of strings that are not
// UTF-8 replaced by U+FFFD); std::runtime_error if it cannot be written.
void write_json_file(const std::string& path, const nlohmann::json& j);
// Writes `path` (an output's temporary) through `write`; std::runtime_error naming the file if it
// cannot be opened, written or closed.
void write_text_file(const std::string& path, const std::function<void(std::FILE*)>& write);

// The process's table of temporaries, emptied by the signal handler (installed at the first
// registration; a signal the process was started ignoring stays ignored).
enum class TemporaryKind {
  file,        // unlinked
  directory,   // removed if empty (an output directory the run created)
  tree,        // removed with everything below it (a report's folder being built)
};
// Registers `path` (made absolute); returns its slot. std::runtime_error if the table is full or
// the path is longer than the table holds (the caller refuses the output then).
int register_temporary(const std::string& path, TemporaryKind kind);
// The temporary of `slot` is gone (published or removed): the handler forgets it.
void unregister_temporary(int slot);

// While alive, the calling thread publishes (renames temporaries into place): SIGINT, SIGTERM and
// SIGHUP are held off in it, and a handler running in another thread waits for the destructor.
class PublishSection {
 public:
  PublishSection();
  ~PublishSection();
  PublishSection(const PublishSection&) = delete;
  PublishSection& operator=(const PublishSection&) = delete;

 private:
  sigset_t saved_mask_;   // the thread's signal mask before
};

}  // namespace etalon::app
