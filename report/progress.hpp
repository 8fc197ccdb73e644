#pragma once
// The report's progress, shown by its caller (the etalon command: a line on stderr): each long task
// of the report (the proofs, the cross-check cases, the campaigns...) is a number of steps, each
// begun and ended. Results never go here: they are the page's.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

namespace etalon::report {

// One task's steps as the caller shows them; destroyed when the task ends.
class ProgressSteps {
 public:
  virtual ~ProgressSteps() = default;
  // The next step starts, named `item`.
  virtual void begin(const std::string& item) = 0;
  // The step finished, with a short result (`detail`, possibly empty).
  virtual void end(const std::string& detail) = 0;
};

// Starts a task named `task` ("report proofs") of `total` steps; empty: nothing is shown.
using ProgressFactory = std::function<std::unique_ptr<ProgressSteps>(const std::string& task, std::size_t total)>;

// A task's progress in the report's code: the caller's steps, if any.
class Progress {
 public:
  Progress(const ProgressFactory& progress, const std::string& task, std::size_t total)
      : steps_(progress ? progress(task, total) : nullptr) {}
  void begin(const std::string& item) {
    if (steps_) steps_->begin(item);
  }
  void end(const std::string& detail = {}) {
    if (steps_) steps_->end(detail);
  }

 private:
  std::unique_ptr<ProgressSteps> steps_;
};

}  // namespace etalon::report
