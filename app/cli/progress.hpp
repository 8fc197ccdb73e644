#pragma once
// Progress of the etalon command's long runs (the proof suite, cross-check cases, benchmarks):
// one line on stderr, redrawn in place, "verify [3/12] law_2_11  4.2 s", only when stderr is a
// terminal and not under --quiet. --verbose adds one line per finished step ("verify [3/12]
// law_2_11: proved, 1.18 s"), terminal or not, so a log shows what ran. Results never go here:
// they stay on stdout or in files, so a captured run is the same with or without progress.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdio>
#include <mutex>
#include <utility>
#include <string>
#include <thread>

namespace etalon::app {

enum class Verbosity { quiet, normal, verbose };

// --quiet and --verbose of the command line (they exclude each other there).
Verbosity verbosity_from(bool quiet, bool verbose);

// True if the stream is a terminal (isatty of its descriptor).
bool is_terminal(std::FILE* stream);

class Progress {
 public:
  // A run of `total` steps named `task` ("verify"), reporting on stderr.
  Progress(std::string task, std::size_t total, Verbosity verbosity);
  // The same on `out`, drawing the live line only if `terminal` (tests pass their own).
  Progress(std::string task, std::size_t total, Verbosity verbosity, std::FILE* out, bool terminal);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // The next step starts: count + 1 of total, named `item`; the live line shows it and the
  // elapsed time (redrawn every quarter second while the step runs).
  void begin(const std::string& item);
  // The step finished: the live line is cleared (so a result printed next starts a clean line);
  // under --verbose one line "task [i/n] item: detail, seconds" is written.
  void end(const std::string& detail = {});

  std::size_t count() const noexcept { return count_; }
  bool draws() const noexcept { return live_; }

 private:
  void draw_locked();
  void clear_locked();
  void ticker();
  double elapsed_s() const;

  std::string task_;
  std::size_t total_;
  Verbosity verbosity_;
  std::FILE* out_;
  bool live_;   // a terminal and not quiet: the redrawn line
  std::size_t count_ = 0;
  std::string item_;
  bool active_ = false;
  bool stop_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point step_start_ = start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread thread_;
};

}  // namespace etalon::app
