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

// A wall-clock deadline plus an optional cancel token.
class Budget {
 public:
  Budget() : start_(Clock::now()), deadline_(Clock::time_point::max()) {}
  Budget(double seconds, const CancelToken* cancel = nullptr)
      : start_(Clock::now()),
        deadline_(start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds))),
        cancel_(cancel) {}

  bool cancelled() const { return cancel_ != nullptr && cancel_->cancelled(); }
  bool expired() const { return Clock::now() >= deadline_; }
  bool stopRequested() const { return cancelled() || expired(); }
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double remaining() const {
    if (deadline_ == Clock::time_point::max()) return 1e9;
    return std::chrono::duration<double>(deadline_ - Clock::now()).count();
  }
  const CancelToken* token() const { return cancel_; }

 private:
  Clock::time_point start_, deadline_;
  const CancelToken* cancel_ = nullptr;
};

}  // namespace retrieval_planner
