#pragma once
// The output files of one run, written as a set. Each output is declared before any work and
// checked at once (std::invalid_argument naming the option and the path): a non-empty path, not a
// directory or another non-regular file, in an existing directory where a file can be created
// (its temporary, PATH.partial, is created there now), not an input of the run and not another
// output of it (paths compared by std::filesystem::weakly_canonical, and by
// std::filesystem::equivalent when both exist). The run writes each output to its temporary;
// commit() renames them all into place once every one is complete. A set destroyed without
// commit() removes its temporaries (and the output directories it created, if empty), so a
// refused or failed run leaves no output, not even a part of the set.
#include <nlohmann/json.hpp>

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
  };
  void check_distinct(const Entry& e) const;
  std::vector<Entry> entries_;
  std::vector<std::string> created_directories_;
  bool committed_ = false;
};

// `j` as the JSON file `path` (2-space indent, a newline at the end; bytes of strings that are not
// UTF-8 replaced by U+FFFD); std::runtime_error if it cannot be written.
void write_json_file(const std::string& path, const nlohmann::json& j);
// Writes `path` (an output's temporary) through `write`; std::runtime_error naming the file if it
// cannot be opened, written or closed.
void write_text_file(const std::string& path, const std::function<void(std::FILE*)>& write);

}  // namespace etalon::app
