// Wall-clock timing and progress lines for the harness's long-running commands.
#pragma once

#include <chrono>
#include <string>

namespace randcuts {

using Clock = std::chrono::steady_clock;

// Seconds elapsed since `start`.
double seconds_since(Clock::time_point start);

// "m:ss" (minutes may exceed 59).
std::string format_duration(double seconds);

// One stderr line per finished item of a run of `total` items:
// "[  done/total] what  elapsed m:ss  remaining ~m:ss", the estimate from the
// mean time per finished item. Not synchronized: callers serialize calls.
class ProgressLog {
 public:
  explicit ProgressLog(int total) : total_(total), start_(Clock::now()) {}
  void finished(const std::string& what);
  int done() const { return done_; }
  double elapsed_seconds() const { return seconds_since(start_); }

 private:
  int total_;
  int done_ = 0;
  Clock::time_point start_;
};

}  // namespace randcuts
