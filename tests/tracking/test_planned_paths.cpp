// Paths planned on the project maps (RRTConnect, fixed seed, simplified, 0.05 m spacing, the
// paper robot's footprint) tracked to their end in the ideal simulator, as in `fourws bench
// track`'s plan_* cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "test_support/time_scale.hpp"
#include "fourws/maps/footprint.hpp"
#include "fourws/maps/map_loader.hpp"
#include "fourws/maps/scenarios.hpp"
#include "fourws/planning/path_planner.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/tracking/tracker.hpp"

using namespace fourws;
using namespace fourws::tracking;
using namespace fourws::eval;

namespace {

std::vector<Pose2> plannedPath(const std::string& scenario) {
  const auto all = maps::loadScenarios(FOURWS_PROJECT_MAPS_DIR "/scenarios.yaml",
                                       FOURWS_SHARED_MAPS_DIR);
  const auto it = std::find_if(all.begin(), all.end(),
                               [&](const maps::Scenario& s) { return s.name == scenario; });
  if (it == all.end()) {
    ADD_FAILURE() << "no scenario " << scenario;
    return {};
  }
  const maps::OccupancyGrid grid = maps::loadMap(it->map_yaml);
  const planning::PathPlanner planner(grid, maps::Footprint::paperRobot());
  planning::PlanRequest rq;
  rq.start = it->start;
  rq.goal = it->goal;
  rq.planner = planning::PlannerType::RRTConnect;
  rq.seed = 1;
  rq.time_budget = 5.0 * testTimeScale();
  rq.compute_clearance = false;
  const planning::PlanResult res = planner.plan(rq);
  EXPECT_TRUE(res.solved()) << scenario << ": " << res.message;
  return res.path;
}

}  // namespace

// The dense planned path (small heading wiggles from the smoothing) is driven to its end with
// millimetre errors and no broken limit.
TEST(PlannedPaths, IpoptDrivesAWarehousePlanToTheEnd) {
  const std::vector<Pose2> path = plannedPath("warehouse_aisles");
  ASSERT_GT(path.size(), 100u);
  TrackerConfig config;
  config.solver.max_cpu_time = 60.0;  // no cap: the figures must not depend on the machine's speed
  const auto ref = ReferenceTrajectory::fromPath(path, config);
  auto tracker = makeTracker(TrackerKind::Ipopt, config, ref);
  RunOptions o;
  o.actuators = sim::ActuatorModel::ideal();
  const TrackingRun r = runTracking(*tracker, ref, config, o);
  const RunMetrics& m = r.metrics;
  EXPECT_TRUE(m.finished);
  EXPECT_LT(m.final_position_error, 0.01);
  EXPECT_LT(m.max_cross_track, 0.01);
  EXPECT_LT(m.rms_cross_track, 0.002);
  EXPECT_EQ(m.limit_violations, 0);
  EXPECT_LE(m.reference_ratio, 1.10);  // the full-limit bound: completion_ratio (bench track)
}

// The receding horizon drives the two planned paths the short program needs fallbacks on
// (bench track: maze_corners, doorway_crab) to their end within every limit, with the default
// actuators as bench track runs them. (Not yet without fallbacks: measured 307 and 43, as many
// as the short program's 303 and 58, in episodes with a wheel at the steering range's end.)
TEST(PlannedPaths, RecedingHorizonDrivesMazeAndDoorwayWithinTheLimits) {
  for (const char* scenario : {"maze_corners", "doorway_crab"}) {
    const std::vector<Pose2> path = plannedPath(scenario);
    ASSERT_GT(path.size(), 10u) << scenario;
    TrackerConfig config;
    config.solver.horizon_steps = 11;
    config.solver.max_cpu_time = 60.0;  // the program's outcome, not the machine's speed
    const auto ref = ReferenceTrajectory::fromPath(path, config);
    auto tracker = makeTracker(TrackerKind::Ipopt, config, ref);
    RunOptions o;
    o.seed = 1;
    const TrackingRun r = runTracking(*tracker, ref, config, o);
    EXPECT_TRUE(r.metrics.finished) << scenario;
    EXPECT_EQ(r.metrics.limit_violations, 0) << scenario;
    EXPECT_LT(r.metrics.max_cross_track, 0.05) << scenario;
  }
}
