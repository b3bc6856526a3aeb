// refinePath (path_refinement.hpp) and planForRobot: the refined path stays collision-free by a
// brute-force rectangle test (no code shared with FootprintChecker), keeps its ends, arrives
// sooner, keeps the wheels off the steering range's ends where it can, and its reference never
// breaks a limit by the independent audit of reference_audit.hpp.
#include <cmath>

#include <gtest/gtest.h>

#include "fourws/plan_and_track/path_refinement.hpp"
#include "fourws/plan_and_track/plan_and_track.hpp"
#include "planning/planning_test_util.hpp"
#include "planning/reference_audit.hpp"

namespace fourws {
namespace {

using planning::test::audit;
using planning::test::expectWithinLimits;
using planning::test::posesFreeBruteForce;

// The warehouse demo problem: from one aisle to the next, turned round.
planning::PlanRequest warehouseRequest(double time_budget) {
  planning::PlanRequest rq;
  rq.start = {4.0, 3.35, 0.0};
  rq.goal = {20.0, 10.95, kPi};
  rq.time_budget = time_budget;
  return rq;
}

// The warehouse demo problem with the planner's own headings (seeded, first solution).
std::vector<Pose2> warehousePlan(const planning::PathPlanner& planner) {
  planning::PlanRequest rq;
  rq.start = {4.0, 3.35, 0.0};
  rq.goal = {20.0, 10.95, kPi};
  rq.planner = planning::PlannerType::RRTConnect;
  rq.heading = planning::HeadingMode::Free;
  rq.seed = 8;  // a plan where each rule alone changes the search's profile
  rq.time_budget = 10.0;
  const planning::PlanResult r = planner.plan(rq);
  EXPECT_TRUE(r.solved()) << r.message;
  return r.path;
}

TEST(PathRefinement, WarehousePathArrivesSoonerFreeAndWithinTheLimits) {
  const maps::OccupancyGrid grid = planning::test::projectMap("warehouse");
  const maps::Footprint fp = maps::Footprint::paperRobot();
  const planning::PathPlanner planner(grid, fp);
  const std::vector<Pose2> path = warehousePlan(planner);
  ASSERT_GE(path.size(), 3u);
  const tracking::TrackerConfig cfg;
  RefineOptions o;
  o.max_evaluations = 1500;  // no time limit: deterministic
  o.step = planner.motionStep();
  const RefineResult r = refinePath(path, cfg, planner.planningChecker(), o);
  EXPECT_GT(r.accepted, 0);
  EXPECT_LT(r.objective_after, r.objective_before);
  EXPECT_LT(r.duration_after, r.duration_before - 1.0);  // seconds sooner
  EXPECT_NEAR(r.duration_after, tracking::ReferenceTrajectory::fromPath(r.path, cfg).duration(), 1e-9);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front().x, path.front().x);
  EXPECT_EQ(r.path.front().yaw, path.front().yaw);
  EXPECT_EQ(r.path.back().x, path.back().x);
  EXPECT_EQ(r.path.back().y, path.back().y);
  EXPECT_EQ(r.path.back().yaw, path.back().yaw);
  EXPECT_TRUE(posesFreeBruteForce(grid, fp, r.path));
  for (std::size_t k = 1; k < r.path.size(); ++k) {
    const double d = std::hypot(r.path[k].x - r.path[k - 1].x, r.path[k].y - r.path[k - 1].y);
    EXPECT_LE(d, o.spacing + 1e-9) << "pose " << k;
  }
  expectWithinLimits(audit(tracking::ReferenceTrajectory::fromPath(r.path, cfg), cfg), "refined warehouse path");
  // Deterministic for a seed without a time limit.
  const RefineResult again = refinePath(path, cfg, planner.planningChecker(), o);
  ASSERT_EQ(again.path.size(), r.path.size());
  for (std::size_t k = 0; k < r.path.size(); ++k) {
    EXPECT_EQ(again.path[k].x, r.path[k].x);
    EXPECT_EQ(again.path[k].yaw, r.path[k].yaw);
  }
}

// Largest share of the path length driven with some wheel within `margin` of +-pi/2, from the
// poses' relative motion (each wheel's velocity direction folded into [-pi/2, pi/2]).
double shareNearRangeEnd(const std::vector<Pose2>& path, const RobotGeometry& g, double margin) {
  double near = 0.0, total = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double c = std::cos(path[k - 1].yaw), s = std::sin(path[k - 1].yaw);
    const double dx = path[k].x - path[k - 1].x, dy = path[k].y - path[k - 1].y;
    const double vx = c * dx + s * dy, vy = -s * dx + c * dy, w = angleDiff(path[k].yaw, path[k - 1].yaw);
    const double len = std::hypot(dx, dy);
    total += len;
    bool any = false;
    for (int i = 0; i < kWheels; ++i) {
      const Eigen::Vector2d& P = g.wheel(i);
      const double ux = vx - w * P.y(), uy = vy + w * P.x();
      if (std::hypot(ux, uy) < 1e-9) continue;
      double d = std::atan2(uy, ux);
      if (std::cos(d) < 0.0) d = wrapToPi(d + kPi);
      any = any || std::abs(d) > 0.5 * kPi - margin;
    }
    if (any) near += len;
  }
  return total > 0.0 ? near / total : 0.0;
}

// A crab sideways along +y at heading 0 puts every wheel at +-90 deg, the range's end; in the
// open the refinement turns the body so that the wheels keep a margin, within the limits.
TEST(PathRefinement, KeepsTheWheelsOffTheSteeringRangesEnds) {
  const int n = 200;
  const maps::OccupancyGrid grid(n, n, 0.05, {0.0, 0.0}, std::vector<std::int8_t>(static_cast<std::size_t>(n * n), 0));
  const maps::FootprintChecker checker(grid, maps::Footprint::paperRobot().inflated(0.025));
  std::vector<Pose2> path;
  for (int k = 0; k <= 120; ++k) path.push_back({5.0, 2.0 + 0.05 * k, 0.0});
  const tracking::TrackerConfig cfg;
  RefineOptions o;
  o.max_evaluations = 3000;
  const double before = shareNearRangeEnd(path, cfg.geometry, o.range_margin);
  EXPECT_GT(before, 0.99);
  const RefineResult r = refinePath(path, cfg, checker, o);
  EXPECT_LT(r.objective_after, r.objective_before);
  EXPECT_LT(shareNearRangeEnd(r.path, cfg.geometry, o.range_margin), 0.5 * before);
  EXPECT_TRUE(posesFreeBruteForce(grid, maps::Footprint::paperRobot(), r.path));
  expectWithinLimits(audit(tracking::ReferenceTrajectory::fromPath(r.path, cfg), cfg), "crab turned off the range end");
  // Without the margin cost the duration alone decides, and the crab is already fastest.
  RefineOptions plain = o;
  plain.margin_weight = 0.0;
  const RefineResult p = refinePath(path, cfg, checker, plain);
  EXPECT_LE(p.duration_after, p.duration_before);
}

// A corner where the body turns clockwise as it drives off: the wheels, parted by the rotation,
// pass +90 deg one side at a time just after the corner's stop, each side a stop of its own.
// The refinement turns the body in place at the corner's stop instead and holds it there while
// the robot drives off, so that every wheel changes branch in that one stop.
TEST(PathRefinement, TurnsInPlaceAtAStopSoThatTheWheelsFlipThere) {
  const int n = 200;
  const maps::OccupancyGrid grid(n, n, 0.05, {0.0, 0.0}, std::vector<std::int8_t>(static_cast<std::size_t>(n * n), 0));
  const maps::FootprintChecker checker(grid, maps::Footprint::paperRobot().inflated(0.025));
  std::vector<Pose2> path;
  for (int k = 0; k <= 40; ++k) path.push_back({2.0 + 0.05 * k, 2.0, degToRad(5.0)});
  for (int k = 1; k <= 60; ++k)  // north, the yaw from +5 to -20 deg over the first 0.35 m
    path.push_back({4.0, 2.0 + 0.05 * k, degToRad(5.0 - 25.0 * std::min(1.0, k / 7.0))});
  const tracking::TrackerConfig cfg;
  const auto before = tracking::ReferenceTrajectory::fromPath(path, cfg);
  ASSERT_EQ(before.legs().size(), 3u);  // from the start, from the corner, from the later flip
  const RefineResult r = turnInPlaceAtStops(path, cfg, checker);
  EXPECT_EQ(r.accepted, 1);
  EXPECT_LT(r.objective_after, r.objective_before);
  EXPECT_NEAR(r.duration_after, tracking::ReferenceTrajectory::fromPath(r.path, cfg).duration(), 1e-9);
  const auto after = tracking::ReferenceTrajectory::fromPath(r.path, cfg);
  // Stops between two drives (not next to a turn in place): the corner and the flip before,
  // none after (the stop before the turn and the one after it are its re-steers).
  const auto drive_stops = [](const tracking::ReferenceTrajectory& ref) {
    const auto drives = [&](int j) { return std::hypot(ref.segmentTwist(j).vx, ref.segmentTwist(j).vy) > 1e-9; };
    int n = 0;
    for (std::size_t l = 1; l < ref.legs().size(); ++l)
      n += drives(ref.legs()[l].first_segment) && drives(ref.legs()[l].first_segment - 1);
    return n;
  };
  EXPECT_EQ(drive_stops(before), 2);
  EXPECT_EQ(drive_stops(after), 0);
  EXPECT_LT(r.duration_after, r.duration_before - 0.5);
  int turned_in_place = 0;
  for (std::size_t k = 1; k < r.path.size(); ++k)
    turned_in_place += r.path[k].x == r.path[k - 1].x && r.path[k].y == r.path[k - 1].y;
  EXPECT_GT(turned_in_place, 0);
  EXPECT_EQ(r.path.back().yaw, path.back().yaw);
  EXPECT_EQ(r.path.front().yaw, path.front().yaw);
  EXPECT_TRUE(posesFreeBruteForce(grid, maps::Footprint::paperRobot(), r.path));
  expectWithinLimits(audit(after, cfg), "turned in place at the corner");
  for (std::size_t k = 1; k < r.path.size(); ++k) {
    EXPECT_LE(std::hypot(r.path[k].x - r.path[k - 1].x, r.path[k].y - r.path[k - 1].y), RefineOptions{}.spacing + 1e-9);
    EXPECT_LE(std::abs(angleDiff(r.path[k].yaw, r.path[k - 1].yaw)),
              RefineOptions{}.spacing / maps::Footprint::paperRobot().inflated(0.025).circumscribedRadius() + 1e-9);
  }
  // A straight drive has no stop but the start's: nothing to turn, the path as given.
  std::vector<Pose2> line;
  for (int k = 0; k <= 40; ++k) line.push_back({2.0 + 0.05 * k, 2.0, 0.0});
  const RefineResult same = turnInPlaceAtStops(line, cfg, checker);
  EXPECT_EQ(same.accepted, 0);
  ASSERT_EQ(same.path.size(), line.size());
  EXPECT_EQ(same.objective_after, same.objective_before);
}

// The same corner with a turn in place of its own (16 deg in 8 poses, as the heading search
// leaves them): a turn inserted at the corner's stop and held over those poses made them
// equal to each other (8 repeats here before the fix), and the path file (docs: cli-and-formats.md) refuses a repeated
// line (maze_corners seed 3, `fourws plan` then `fourws track`). No two consecutive poses of a
// refined path are equal.
TEST(PathRefinement, ATurnHeldOverATurnInPlaceRepeatsNoPose) {
  const int n = 200;
  const maps::OccupancyGrid grid(n, n, 0.05, {0.0, 0.0}, std::vector<std::int8_t>(static_cast<std::size_t>(n * n), 0));
  const maps::FootprintChecker checker(grid, maps::Footprint::paperRobot().inflated(0.025));
  std::vector<Pose2> path;
  for (int k = 0; k <= 40; ++k) path.push_back({2.0 + 0.05 * k, 2.0, degToRad(5.0)});
  for (int k = 1; k <= 8; ++k) path.push_back({4.0, 2.0, degToRad(5.0 - 2.0 * k)});  // to -11 deg in place
  const double y0 = -11.0;
  for (int k = 1; k <= 60; ++k)
    path.push_back({4.0, 2.0 + 0.05 * k, degToRad(y0 + (-20.0 - y0) * std::min(1.0, k / 7.0))});
  const tracking::TrackerConfig cfg;
  for (const RefineResult& r : {turnInPlaceAtStops(path, cfg, checker), refinePath(path, cfg, checker)}) {
    EXPECT_GT(r.accepted, 0);
    for (std::size_t k = 1; k < r.path.size(); ++k) {
      EXPECT_FALSE(r.path[k].x == r.path[k - 1].x && r.path[k].y == r.path[k - 1].y && r.path[k].yaw == r.path[k - 1].yaw)
          << "pose " << k << " repeats pose " << k - 1;
    }
    EXPECT_TRUE(posesFreeBruteForce(grid, maps::Footprint::paperRobot(), r.path));
    expectWithinLimits(audit(tracking::ReferenceTrajectory::fromPath(r.path, cfg), cfg), "turn held over a turn in place");
  }
}

// A sideways crab whose heading wobbles by +-3 deg (a 1 m period) for 3 m between two straight
// drives (maze_corners seed 5 crabbed so for 3.6 m): the wheels pass the range's end by up to
// 3 deg, one side and then the other, are held there, and the reference stops to flip them each
// time their drift budget is spent, which the search's objective (without the drift flips)
// does not see. The last pass shifts the crab's headings off the range's end and the stops go.
TEST(PathRefinement, ShiftsACrabHeldAtTheRangesEndOffIt) {
  const int n = 200;
  const maps::OccupancyGrid grid(n, n, 0.05, {0.0, 0.0}, std::vector<std::int8_t>(static_cast<std::size_t>(n * n), 0));
  const maps::FootprintChecker checker(grid, maps::Footprint::paperRobot().inflated(0.025));
  std::vector<Pose2> path{{2.0, 2.0, 0.0}};
  for (int k = 1; k <= 30; ++k) path.push_back({2.0 + 0.05 * k, 2.0, 0.0});
  for (int k = 1; k <= 60; ++k) {
    const double s = 0.05 * k;
    path.push_back({3.5, 2.0 + s, degToRad(3.0) * std::sin(2.0 * kPi * s / 1.0)});
  }
  for (int k = 1; k <= 30; ++k) path.push_back({3.5 + 0.05 * k, 5.0, 0.0});
  const tracking::TrackerConfig cfg;
  const auto before = tracking::ReferenceTrajectory::fromPath(path, cfg);
  ASSERT_GE(before.legs().size(), 10u);
  RefineOptions o;
  o.max_evaluations = 1;  // no search: the passes alone
  const RefineResult r = refinePath(path, cfg, checker, o);
  EXPECT_GT(r.shifts, 0);
  EXPECT_TRUE(r.changed);
  const auto after = tracking::ReferenceTrajectory::fromPath(r.path, cfg);
  EXPECT_EQ(after.legs().size(), 3u);  // from the start and from the two corners
  EXPECT_LT(after.duration(), 0.5 * before.duration());
  ASSERT_EQ(r.path.size(), path.size());
  EXPECT_EQ(r.path.front().yaw, path.front().yaw);
  EXPECT_EQ(r.path.back().yaw, path.back().yaw);
  for (std::size_t k = 0; k < path.size(); ++k) {
    EXPECT_EQ(r.path[k].x, path[k].x);
    EXPECT_EQ(r.path[k].y, path[k].y);
  }
  EXPECT_TRUE(posesFreeBruteForce(grid, maps::Footprint::paperRobot(), r.path));
  expectWithinLimits(audit(after, cfg), "crab shifted off the range's end");
}

TEST(PathRefinement, RejectsBadOptionsNamingThem) {
  const int n = 40;
  const maps::OccupancyGrid grid(n, n, 0.05, {0.0, 0.0}, std::vector<std::int8_t>(static_cast<std::size_t>(n * n), 0));
  const maps::FootprintChecker checker(grid, maps::Footprint::paperRobot());
  const std::vector<Pose2> path{{1.0, 1.0, 0.0}, {1.05, 1.0, 0.0}};
  const tracking::TrackerConfig cfg;
  const auto message = [&](RefineOptions o) {
    try {
      refinePath(path, cfg, checker, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  RefineOptions o;
  o.range_margin = -0.1;
  EXPECT_NE(message(o).find("range_margin = -0.1"), std::string::npos);
  o = {};
  o.max_evaluations = 0;
  EXPECT_NE(message(o).find("max_evaluations = 0"), std::string::npos);
  o = {};
  o.spacing = 0.0;
  EXPECT_NE(message(o).find("spacing = 0"), std::string::npos);
  EXPECT_THROW(refinePath({path[0]}, cfg, checker, {}), std::invalid_argument);
}

// planForRobot with heading auto refines within the budget; with free it does not.
TEST(PathRefinement, PlanForRobotRefinesOnlyAuto) {
  const maps::OccupancyGrid grid = planning::test::projectMap("warehouse");
  const maps::Footprint fp = maps::Footprint::paperRobot();
  const planning::PathPlanner planner(grid, fp);
  planning::PlanRequest rq = warehouseRequest(1.0);
  const tracking::TrackerConfig cfg;
  const planning::PlanResult a = planForRobot(planner, rq, cfg);
  ASSERT_TRUE(a.solved()) << a.message;
  EXPECT_GT(a.refine_time, 0.0);
  EXPECT_TRUE(posesFreeBruteForce(grid, fp, a.path));
  rq.heading = planning::HeadingMode::Free;
  const planning::PlanResult f = planForRobot(planner, rq, cfg);
  ASSERT_TRUE(f.solved()) << f.message;
  EXPECT_EQ(f.refine_time, 0.0);
  EXPECT_EQ(f.heading, "free");
  EXPECT_THROW(planForRobot(planner, rq, cfg, {}, 1.5), std::invalid_argument);
}

// planForRobot plans the headings for the reference rules of its TrackerConfig (junction
// stops above resteer_angle, flip_hysteresis), not PlanRequest's defaults: a robot file's
// tracker section reaches the heading search. RRTConnect and no refinement: deterministic.
TEST(PathRefinement, PlanForRobotPlansHeadingsForItsTrackerConfig) {
  const maps::OccupancyGrid grid = planning::test::projectMap("warehouse");
  const planning::PathPlanner planner(grid, maps::Footprint::paperRobot());
  planning::PlanRequest rq = warehouseRequest(10.0);
  rq.planner = planning::PlannerType::RRTConnect;  // stopped by its solution, not by time
  rq.seed = 8;  // a plan where each rule alone changes the search's profile
  const auto sameHeadings = [](const planning::PlanResult& a, const planning::PlanResult& b) {
    if (a.path.size() != b.path.size()) return false;
    for (std::size_t i = 0; i < a.path.size(); ++i)
      if (a.path[i].x != b.path[i].x || a.path[i].yaw != b.path[i].yaw) return false;
    return true;
  };
  // Each rule alone changes the search's profile on this plan.
  const planning::PlanResult defaults = planner.plan(rq);
  planning::PlanRequest q = rq;
  q.resteer_angle = kPi;  // no junction is a stop
  const planning::PlanResult uncharged = planner.plan(q);
  q = rq;
  q.flip_hysteresis = degToRad(8.0);
  const planning::PlanResult hysteresis = planner.plan(q);
  ASSERT_TRUE(defaults.solved() && uncharged.solved() && hysteresis.solved()) << defaults.message;
  ASSERT_EQ(defaults.heading, "auto");
  EXPECT_FALSE(sameHeadings(defaults, uncharged)) << "resteer_angle did not reach the search";
  EXPECT_FALSE(sameHeadings(defaults, hysteresis)) << "flip_hysteresis did not reach the search";
  // planForRobot takes both from its config: as plan() with them, then keepFasterHeadings.
  tracking::TrackerConfig cfg;
  cfg.resteer_angle = kPi;
  cfg.flip_hysteresis = degToRad(8.0);
  q.resteer_angle = cfg.resteer_angle;
  planning::PlanResult direct = planner.plan(q);
  keepFasterHeadings(direct, cfg, &planner.checker());
  const planning::PlanResult viaConfig = planForRobot(planner, rq, cfg, {}, 0.0);
  ASSERT_TRUE(viaConfig.solved() && direct.solved()) << viaConfig.message;
  EXPECT_TRUE(sameHeadings(viaConfig, direct));
  const planning::PlanResult viaDefaults = planForRobot(planner, rq, tracking::TrackerConfig{}, {}, 0.0);
  EXPECT_FALSE(sameHeadings(viaConfig, viaDefaults)) << "the config's rules made no difference";
}

// planForRobot with counted work: the planner, the held plan and the refinement stop by their
// counts, so the default pipeline gives the same path twice, and says so; no refinement
// evaluations without a count for them.
TEST(PathRefinement, PlanForRobotWithCountedWorkIsRepeatable) {
  const maps::OccupancyGrid grid = planning::test::projectMap("warehouse");
  const maps::Footprint fp = maps::Footprint::paperRobot();
  const planning::PathPlanner planner(grid, fp);
  planning::PlanRequest rq = warehouseRequest(60.0);
  rq.work = planning::PlanWork{20000, 200};
  const tracking::TrackerConfig cfg;
  const planning::PlanResult a = planForRobot(planner, rq, cfg), b = planForRobot(planner, rq, cfg);
  ASSERT_TRUE(a.solved() && b.solved()) << a.message;
  EXPECT_TRUE(a.repeatable && b.repeatable);
  EXPECT_GE(a.refine_evaluations, 200);
  EXPECT_EQ(a.refine_evaluations, b.refine_evaluations);
  EXPECT_EQ(a.message, b.message);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x) << i;
    EXPECT_EQ(a.path[i].yaw, b.path[i].yaw) << i;
  }
  EXPECT_TRUE(posesFreeBruteForce(grid, fp, a.path));
  expectWithinLimits(audit(tracking::ReferenceTrajectory::fromPath(a.path, cfg), cfg), "counted");
  rq.work->refine_evaluations = 0;
  const planning::PlanResult unrefined = planForRobot(planner, rq, cfg);
  ASSERT_TRUE(unrefined.solved()) << unrefined.message;
  EXPECT_EQ(unrefined.refine_evaluations, 0);
  EXPECT_TRUE(unrefined.repeatable);
}

// planForRobot (heading auto) also makes heading fixed's plan, the body held at the start's
// heading, and keeps it when its reference arrives sooner than the refined plan's with no more
// re-steering stops. On the yard (start and goal at 45 deg) the held plan has no flip; before, auto
// gave 35.3 s there against 30.5 s held (docs/planning.md, eighth pass).
TEST(PathRefinement, PlanForRobotArrivesNoLaterThanTheHeldHeading) {
  struct Case {
    const char* map;
    Pose2 start, goal;
  };
  const tracking::TrackerConfig cfg;
  for (const Case& c : {Case{"yard", {1.5, 1.5, 0.25 * kPi}, {18.5, 18.5, 0.25 * kPi}},
                        Case{"open_field", {1.5, 1.5, 0.0}, {18.5, 13.5, 0.5 * kPi}}}) {
    const maps::OccupancyGrid grid = planning::test::projectMap(c.map);
    const maps::Footprint fp = maps::Footprint::paperRobot();
    const planning::PathPlanner planner(grid, fp);
    planning::PlanRequest rq;
    rq.start = c.start;
    rq.goal = c.goal;
    rq.time_budget = 1.0;
    const planning::PlanResult a = planForRobot(planner, rq, cfg);
    ASSERT_TRUE(a.solved()) << c.map << ": " << a.message;
    EXPECT_EQ(a.heading, "auto");
    rq.heading = planning::HeadingMode::Fixed;
    const planning::PlanResult held = planner.plan(rq);
    ASSERT_TRUE(held.solved()) << c.map << ": " << held.message;
    // Never later than the held plan unless that one stops more often.
    const auto ra = tracking::ReferenceTrajectory::fromPath(a.path, cfg), rh = tracking::ReferenceTrajectory::fromPath(held.path, cfg);
    if (rh.legs().size() <= ra.legs().size()) {
      EXPECT_LE(ra.duration(), rh.duration() + 1e-9) << c.map;
    }
    // The message says when the held plan won, and only then is it the path.
    const bool won = a.message.find("held at the start's heading instead") != std::string::npos;
    EXPECT_EQ(won, a.planner == "HeldHeading") << c.map << ": " << a.message;
    if (won) {
      ASSERT_EQ(a.path.size(), held.path.size());
      EXPECT_EQ(a.path[a.path.size() / 2].x, held.path[held.path.size() / 2].x);
    }
    EXPECT_TRUE(posesFreeBruteForce(grid, fp, a.path)) << c.map;
    expectWithinLimits(audit(tracking::ReferenceTrajectory::fromPath(a.path, cfg), cfg), c.map);
  }
}

// Of a plan's headings and the planner's own the faster reference is kept, and the message
// says when that is the planner's (on the warehouse the search's profile was slower and
// nothing showed it: the refinement then reported "auto").
TEST(PathRefinement, KeepFasterHeadingsSaysWhenThePlannersWin) {
  std::vector<Pose2> straight, wiggle;
  for (int k = 0; k <= 100; ++k) {
    straight.push_back({0.05 * k, 0.0, 0.0});
    wiggle.push_back({0.05 * k, 0.0, 0.4 * std::sin(0.2 * k)});  // the body swings for nothing
  }
  const tracking::TrackerConfig cfg;
  const auto kept = [&](const std::vector<Pose2>& path, const std::vector<Pose2>& planner_path) {
    planning::PlanResult p;
    p.status = planning::PlanStatus::Exact;
    p.message = "path found";
    p.heading = "auto";
    p.path = path;
    p.planner_path = planner_path;
    keepFasterHeadings(p, cfg);
    return p;
  };
  const planning::PlanResult r = kept(wiggle, straight);
  EXPECT_EQ(r.heading, "free");
  EXPECT_EQ(r.path.size(), straight.size());
  EXPECT_EQ(r.path[50].yaw, 0.0);
  EXPECT_EQ(r.message.rfind("path found; kept the planner's headings (reference ", 0), 0u) << r.message;
  EXPECT_NE(r.message.find("with the auto headings"), std::string::npos) << r.message;
  const planning::PlanResult q = kept(straight, wiggle);  // the plan's own faster: unchanged
  EXPECT_EQ(q.heading, "auto");
  EXPECT_EQ(q.message, "path found");
  EXPECT_EQ(q.path[50].yaw, 0.0);
  // A heading mode asked for is the caller's constraint: kept even when slower.
  for (const char* mode : {"fixed", "tangent"}) {
    planning::PlanResult f;
    f.status = planning::PlanStatus::Exact;
    f.message = "path found";
    f.heading = mode;
    f.path = wiggle;
    f.planner_path = straight;
    keepFasterHeadings(f, cfg);
    EXPECT_EQ(f.heading, mode);
    EXPECT_EQ(f.message, "path found");
    EXPECT_EQ(f.path[50].yaw, wiggle[50].yaw);
  }
}

}  // namespace
}  // namespace fourws
