// The wall-clock budget of a plan (planner.time_limit_ms), shared by every phase that can take long on a large
// map: building the world (rasterising, the distance field, the checker's tables), the planner's cell grid, the
// heuristic's lazy Dijkstra, the search and its connections. Each long loop asks the deadline between bounded
// chunks of work (a row, a Dijkstra ring, 16 expansions), so a plan returns within a few milliseconds of the
// limit whatever phase it is in (docs/planner.md, "The time limit").
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadsteer {

using Clock = std::chrono::steady_clock;

/// Thrown by Deadline::enforce; what() names the phase that ran out of time. The planner catches it and reports
/// the time limit as what stopped the plan; it never escapes HybridAStar::plan or plan_scenario.
class TimeLimitReached : public std::runtime_error {
 public:
  explicit TimeLimitReached(const std::string& phase) : std::runtime_error(phase) {}
};

/// Thrown by Deadline::enforce (and the search's budget check) once the plan's cancel check answers true. The
/// planner catches it and returns FailureReason::cancelled; it never escapes HybridAStar::plan or plan_scenario.
class PlanCancelled : public std::runtime_error {
 public:
  PlanCancelled() : std::runtime_error("cancelled") {}
};

/// Asked between bounded chunks of a plan's work (as the deadline is): true stops the plan. It lets a caller that
/// cannot share memory with the plan (the browser's worker, polling a flag the page sets) stop it without killing
/// the thread; it must be cheap and must not throw.
using CancelCheck = std::function<bool()>;

class Deadline {
 public:
  /// No limit.
  Deadline() = default;

  /// `ms` after `start`; limits above a day are a day (so that the clock arithmetic cannot overflow).
  static Deadline after(Clock::time_point start, double ms) {
    const double capped = ms < 86.4e6 ? ms : 86.4e6;
    return Deadline(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(capped)));
  }

  /// This deadline, also ended by `cancel` (PlanCancelled from enforce); an empty check changes nothing.
  Deadline with_cancel(CancelCheck cancel) const {
    Deadline out = *this;
    out.cancel_ = std::move(cancel);
    return out;
  }

  bool bounded() const { return bounded_; }
  Clock::time_point at() const { return at_; }

  /// Whether the time is up (reads the clock only when bounded).
  bool passed() const { return bounded_ && Clock::now() >= at_; }

  /// Throws PlanCancelled when the cancel check says so, TimeLimitReached(phase) when the time is up.
  void enforce(const char* phase) const {
    if (cancel_ && cancel_()) throw PlanCancelled();
    if (passed()) throw TimeLimitReached(phase);
  }

 private:
  explicit Deadline(Clock::time_point at) : bounded_(true), at_(at) {}

  bool bounded_ = false;
  Clock::time_point at_{};
  CancelCheck cancel_;
};

/// `out` = `count` copies of `value`, written a chunk at a time with `deadline` checked between chunks. On this
/// kind of machine the first touch of fresh memory dominates (a 64 MB table costs about 300 ms in page faults on
/// a virtual machine), so a large table filled in one call would overrun the time limit by that much.
template <typename T>
void assign_within(std::vector<T>& out, std::size_t count, const T& value, const Deadline& deadline, const char* phase) {
  constexpr std::size_t kChunk = std::size_t{1} << 14;
  out.clear();
  out.reserve(count);
  while (out.size() < count) {
    deadline.enforce(phase);
    out.insert(out.end(), std::min(kChunk, count - out.size()), value);
  }
}

/// `out` = a copy of `from`, a chunk at a time with `deadline` checked between chunks (as assign_within).
template <typename T>
void copy_within(std::vector<T>& out, const std::vector<T>& from, const Deadline& deadline, const char* phase) {
  constexpr std::size_t kChunk = std::size_t{1} << 14;
  out.clear();
  out.reserve(from.size());
  while (out.size() < from.size()) {
    deadline.enforce(phase);
    const auto begin = from.begin() + static_cast<std::ptrdiff_t>(out.size());
    out.insert(out.end(), begin, begin + static_cast<std::ptrdiff_t>(std::min(kChunk, from.size() - out.size())));
  }
}

}  // namespace quadsteer
