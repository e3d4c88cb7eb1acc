#include "retrieval_planner/cancel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace retrieval_planner {

namespace {

double readTimeScale() {
  const char* text = std::getenv("RETRIEVAL_TIME_SCALE");
  if (text == nullptr || *text == '\0') return 1.0;
  char* end = nullptr;
  const double scale = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(scale) || scale < 1.0 || scale > 1000.0) {
    std::fprintf(stderr, "retrieval_planner: RETRIEVAL_TIME_SCALE='%s' is not a number from 1 to 1000; using 1\n", text);
    return 1.0;
  }
  return scale;
}

}  // namespace

double timeScale() {
  static const double scale = readTimeScale();
  return scale;
}

Clock::time_point deadlineAfter(double seconds) {
  const double scaled = std::max(0.0, seconds) * timeScale();
  if (!(scaled < 1e9)) return Clock::time_point::max();  // ~30 years: no deadline (and no overflow)
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(scaled));
}

}  // namespace retrieval_planner
