#include "app/cli/progress.hpp"

#include <unistd.h>

namespace etalon::app {

Verbosity verbosity_from(bool quiet, bool verbose) {
  return quiet ? Verbosity::quiet : verbose ? Verbosity::verbose : Verbosity::normal;
}

bool is_terminal(std::FILE* stream) { return stream && ::isatty(::fileno(stream)) == 1; }

Progress::Progress(std::string task, std::size_t total, Verbosity verbosity)
    : Progress(std::move(task), total, verbosity, stderr, is_terminal(stderr)) {}

Progress::Progress(std::string task, std::size_t total, Verbosity verbosity, std::FILE* out,
                   bool terminal)
    : task_(std::move(task)),
      total_(total),
      verbosity_(verbosity),
      out_(out),
      live_(terminal && verbosity != Verbosity::quiet) {
  if (live_) thread_ = std::thread([this] { ticker(); });
}

Progress::~Progress() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    if (active_) clear_locked();
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

double Progress::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::draw_locked() {
  // \r and "erase to end of line" (ANSI EL): the line is rewritten in place.
  std::fprintf(out_, "\r%s [%zu/%zu] %s  %.1f s\033[K", task_.c_str(), count_, total_, item_.c_str(),
               elapsed_s());
  std::fflush(out_);
}

void Progress::clear_locked() {
  std::fputs("\r\033[K", out_);
  std::fflush(out_);
}

void Progress::ticker() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, std::chrono::milliseconds(250));
    if (!stop_ && active_) draw_locked();
  }
}

void Progress::begin(const std::string& item) {
  std::fflush(stdout);   // results printed so far appear before the live line
  std::lock_guard<std::mutex> lock(mutex_);
  ++count_;
  item_ = item;
  active_ = true;
  step_start_ = std::chrono::steady_clock::now();
  if (live_) draw_locked();
}

void Progress::end(const std::string& detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (active_ && live_) clear_locked();
  active_ = false;
  if (verbosity_ == Verbosity::verbose) {
    const double step_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - step_start_).count();
    std::fprintf(out_, "%s [%zu/%zu] %s: %s%s%.2f s\n", task_.c_str(), count_, total_, item_.c_str(),
                 detail.c_str(), detail.empty() ? "" : ", ", step_s);
    std::fflush(out_);
  }
}

}  // namespace etalon::app
