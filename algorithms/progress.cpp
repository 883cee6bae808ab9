#include "algorithms/progress.h"

#include <algorithm>
#include <cstdio>

namespace randcuts {

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string format_duration(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%d:%02d", s / 60, s % 60);
  return buf;
}

void ProgressLog::finished(const std::string& what) {
  ++done_;
  const double elapsed = elapsed_seconds();
  const int width = std::max<int>(3, static_cast<int>(std::to_string(total_).size()));  // aligned up to 999
  std::fprintf(stderr, "[%*d/%d] %s  elapsed %s  remaining ~%s\n", width, done_, total_, what.c_str(),
               format_duration(elapsed).c_str(), format_duration(elapsed / done_ * (total_ - done_)).c_str());
}

}  // namespace randcuts
