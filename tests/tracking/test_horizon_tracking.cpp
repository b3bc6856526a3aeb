// Closed loop of the receding-horizon trackers (solver.horizon_steps > 0) on the analytic suite
// with the default (noisy, lagging) actuators, as `fourws bench track` runs it: no fallback,
// no command breaking a limit by the independent audit (steering acceleration included), every
// path finished, and the short program still reachable by configuration; the short program
// on the same suite without fallbacks either.
#include <gtest/gtest.h>

#include <string>

#include "fourws/eval/closed_loop.hpp"
#include "fourws/eval/suite_paths.hpp"
#include "fourws/tracking/tracker.hpp"

using namespace fourws;
using namespace fourws::tracking;
using namespace fourws::eval;

namespace {

// No CPU-time cap: a step that hits it falls back, and the zero-fallback claim is about the
// program, not about how loaded the machine running the test is (bench track measures that).
TrackerConfig horizonConfig(int steps) {
  TrackerConfig c;
  c.solver.horizon_steps = steps;
  c.solver.max_cpu_time = 60.0;
  return c;  // the default recovery (0.1 s time constant), as bench track runs it
}

TrackingRun runSuitePath(TrackerKind kind, const std::string& name, const TrackerConfig& c) {
  for (const auto& sp : analyticSuite(1, 3)) {
    if (sp.name != name) continue;
    const auto ref = ReferenceTrajectory::fromPath(sp.poses, c);
    auto tracker = makeTracker(kind, c, ref);
    RunOptions o;
    o.seed = 1;
    return runTracking(*tracker, ref, c, o);
  }
  ADD_FAILURE() << "no suite path " << name;
  return {};
}

}  // namespace

// Finished, no fallback, no command breaking a limit by the audit, steering acceleration
// included.
void expectCleanRun(TrackerKind kind, const std::string& path, int horizon_steps) {
  const TrackingRun r = runSuitePath(kind, path, horizonConfig(horizon_steps));
  const RunMetrics& m = r.metrics;
  const std::string what = std::string(toString(kind)) + " h" + std::to_string(horizon_steps);
  EXPECT_TRUE(m.finished) << what;
  EXPECT_EQ(m.fallbacks, 0) << what;
  EXPECT_EQ(m.limit_violations, 0) << what;
  EXPECT_EQ(m.audit.violations(LimitKind::SteerAccel), 0) << what;
  EXPECT_LT(m.max_cross_track, 0.02) << what;
}

class SuitePaths : public ::testing::TestWithParam<std::string> {};

TEST_P(SuitePaths, HorizonTracksWithoutFallbacksOrViolations) {
  expectCleanRun(TrackerKind::Ipopt, GetParam(), 11);
}

// The short program too: since the re-steer brings the wheels to their targets at rest, no
// handover meets a wheel still turning (point_turn_go fell back twice there), and the soft
// drive rows keep it feasible at the friction limit.
TEST_P(SuitePaths, ShortProgramTracksWithoutFallbacksOrViolations) {
  for (TrackerKind kind : {TrackerKind::Ipopt, TrackerKind::Nlopt}) expectCleanRun(kind, GetParam(), 0);
}

INSTANTIATE_TEST_SUITE_P(Tracking, SuitePaths,
                         ::testing::Values("straight", "circle_1m", "figure_eight",
                                           "crab_lane_change", "corner_90", "u_turn",
                                           "point_turn_go", "spiral", "s_curve_heading",
                                           "random_0", "random_1", "random_2"),
                         [](const auto& info) { return info.param; });

TEST(HorizonTracking, ShortProgramStaysReachable) {
  TrackerConfig c = horizonConfig(0);
  EXPECT_EQ(horizonSteps(c), 3);  // the default short program: 0.02 + 2 x 0.1 s
  EXPECT_NEAR(horizonSeconds(c), 0.22, 1e-12);
  c.solver.horizon = 2;  // the 2-step program of before stays reachable
  EXPECT_EQ(horizonSteps(c), 2);
  EXPECT_NEAR(horizonSeconds(c), 0.12, 1e-12);
  c.solver.horizon_steps = 10;
  EXPECT_EQ(horizonSteps(c), 10);
  EXPECT_NEAR(horizonSeconds(c), 0.02 + 9 * 0.1, 1e-12);
  // Both programs drive a corner to its end.
  for (int steps : {0, 10}) {
    const TrackingRun r = runSuitePath(TrackerKind::Ipopt, "corner_90", horizonConfig(steps));
    EXPECT_TRUE(r.metrics.finished) << steps;
  }
}
