// Time budget and cancellation shared by every planner, OMPL included (through a
// PlannerTerminationCondition built from stopRequested()).
#pragma once

#include <atomic>
#include <chrono>
#include <memory>

namespace retrieval_planner {

// Set from any thread to stop a running planner; planners poll it in their loops.
class CancelToken {
 public:
  void cancel() { flag_.store(true); }
  void reset() { flag_.store(false); }
  bool cancelled() const { return flag_.load(); }

 private:
  std::atomic<bool> flag_{false};
};

using Clock = std::chrono::steady_clock;

// Every budget and time guard of the planners lasts timeScale() times its seconds: the environment
// variable RETRIEVAL_TIME_SCALE, a number from 1 to 1000 (default 1; anything else is refused with a
// message on stderr, and 1 is used). Under a sanitizer or valgrind, where a run is 10-50x slower,
// a matching scale keeps the planners deciding as a release build does instead of running out of
// time. Read once per process.
double timeScale();

// Now plus `seconds` times timeScale().
Clock::time_point deadlineAfter(double seconds);

// A wall-clock deadline plus an optional cancel token. Its seconds are scaled by timeScale();
// remaining() answers in the same scaled seconds (so a budget made from it is consistent), elapsed()
// in real ones (what a run reports).
class Budget {
 public:
  Budget() : start_(Clock::now()), deadline_(Clock::time_point::max()) {}
  Budget(double seconds, const CancelToken* cancel = nullptr)
      : start_(Clock::now()), deadline_(deadlineAfter(seconds)), cancel_(cancel) {}

  bool cancelled() const { return cancel_ != nullptr && cancel_->cancelled(); }
  bool expired() const { return Clock::now() >= deadline_; }
  bool stopRequested() const { return cancelled() || expired(); }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double remaining() const {
    if (deadline_ == Clock::time_point::max()) return 1e9;
    return std::chrono::duration<double>(deadline_ - Clock::now()).count() / timeScale();
  }
  const CancelToken* token() const { return cancel_; }

 private:
  Clock::time_point start_, deadline_;
  const CancelToken* cancel_ = nullptr;
};

}  // namespace retrieval_planner
