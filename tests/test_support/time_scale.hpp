#pragma once
// Wall-clock budgets in tests (a planner's time budget) scaled for slow builds: the
// asan-ubsan preset sets FOURWS_TEST_TIME_SCALE (CMakePresets.json) because sanitized code on a
// loaded machine runs ten times slower or more. Default 1; values that are not finite and
// >= 1 count as 1.
#include <cmath>
#include <cstdlib>

inline double testTimeScale() {
  const char* s = std::getenv("FOURWS_TEST_TIME_SCALE");
  if (!s) return 1.0;
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  return end != s && std::isfinite(v) && v >= 1.0 ? v : 1.0;
}
