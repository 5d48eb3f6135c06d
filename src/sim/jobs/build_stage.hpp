#pragma once
// What the current thread is building (private to src/sim): the words an allocation failure
// is reported with ("too large for this machine: memory ran out while <stage>", RunCase).
// Set by a scope around each stage of a job; a sweep's worker threads each have their own.
// A stage left by an exception is kept as the failed one, for the catch that reports it.
#include <exception>
#include <string>
#include <utility>

namespace scole::sim::jobs {

/// Names the stage for the lifetime of the object (the previous one comes back after it).
class BuildStage {
 public:
  explicit BuildStage(std::string what) : unwinding_(std::uncaught_exceptions()) {
    if (Current().empty()) Failed().clear();  // the outermost stage of a job: a new start
    previous_ = std::exchange(Current(), std::move(what));
  }
  ~BuildStage() {
    if (std::uncaught_exceptions() > unwinding_ && Failed().empty()) Failed() = Current();
    Current() = std::move(previous_);
  }
  BuildStage(const BuildStage&) = delete;
  BuildStage& operator=(const BuildStage&) = delete;
  /// The innermost stage an exception left since the job began ("" when none), cleared.
  static std::string TakeFailed() { return std::exchange(Failed(), std::string()); }

 private:
  static std::string& Current() {
    thread_local std::string stage;
    return stage;
  }
  static std::string& Failed() {
    thread_local std::string stage;
    return stage;
  }
  int unwinding_;
  std::string previous_;
};

}  // namespace scole::sim::jobs
