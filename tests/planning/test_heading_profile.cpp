// Headings chosen after the positions (heading_profile.hpp) and rounded corners
// (corner_smoothing.hpp): every output re-checked by a brute-force rectangle test that shares
// no code with maps::FootprintChecker or OMPL.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "fourws/maps/path_lower_bound.hpp"
#include "fourws/planning/corner_smoothing.hpp"
#include "fourws/planning/heading_profile.hpp"
#include "fourws/planning/pose_path_check.hpp"
#include "planning_test_util.hpp"

namespace fourws::planning {
namespace {

using test::posesFreeBruteForce;
using Vec = Eigen::Vector2d;

// w x h m at 0.05 m, walls where `wall(x, y)` (cell centres).
template <class F>
maps::OccupancyGrid gridOf(double w, double h, F wall) {
  const int W = static_cast<int>(std::lround(w / 0.05)), H = static_cast<int>(std::lround(h / 0.05));
  std::vector<std::int8_t> v(static_cast<std::size_t>(W * H), 0);
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i)
      if (wall((i + 0.5) * 0.05, (j + 0.5) * 0.05)) v[static_cast<std::size_t>(j * W + i)] = 100;
  return maps::OccupancyGrid(W, H, 0.05, {0.0, 0.0}, v);
}

// An L-shaped corridor 1.5 m wide: east along y in [1, 2.5], then north along x in [6, 7.5].
maps::OccupancyGrid lCorridor() {
  return gridOf(9.0, 9.0, [](double x, double y) {
    const bool east = x > 0.5 && x < 7.5 && y > 1.0 && y < 2.5;
    const bool north = x > 6.0 && x < 7.5 && y > 1.0 && y < 8.5;
    return !(east || north);
  });
}

std::vector<Vec> polyline(std::initializer_list<Vec> pts, double spacing) {
  std::vector<Vec> out{*pts.begin()};
  for (auto it = pts.begin() + 1; it != pts.end(); ++it) {
    const Vec a = out.back(), b = *it;
    const int n = static_cast<int>(std::ceil((b - a).norm() / spacing));
    for (int k = 1; k <= n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

double length(const std::vector<Vec>& p) {
  double l = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) l += (p[k] - p[k - 1]).norm();
  return l;
}

TEST(HeadingMode, NamesRoundTripAndBadNamesThrow) {
  for (HeadingMode m : {HeadingMode::Auto, HeadingMode::Tangent, HeadingMode::Fixed, HeadingMode::Free})
    EXPECT_EQ(parseHeadingMode(toString(m)), m);
  EXPECT_THROW(parseHeadingMode("Auto"), std::invalid_argument);
}

TEST(ChooseHeadings, RejectsBadProblems) {
  const maps::OccupancyGrid g = lCorridor();
  const maps::FootprintChecker c(g, maps::Footprint::paperRobot());
  HeadingProblem p;
  EXPECT_THROW(chooseHeadings(p, c, 0.05), std::invalid_argument);  // no positions
  p.positions = {{1.5, 1.75}, {1.55, 1.75}};
  p.mode = HeadingMode::Free;
  EXPECT_THROW(chooseHeadings(p, c, 0.05), std::invalid_argument);
  p.mode = HeadingMode::Auto;
  p.spacing = 0.0;
  EXPECT_THROW(chooseHeadings(p, c, 0.05), std::invalid_argument);
  p.spacing = 0.05;
  EXPECT_THROW(chooseHeadings(p, c, -1.0), std::invalid_argument);
  p.positions[1].x() = NAN;
  EXPECT_THROW(chooseHeadings(p, c, 0.05), std::invalid_argument);
}

// Round the L corridor's corner and face south-east at the start, north at the goal: auto's
// profile (and fixed's or tangent's where they fit) is free by the brute-force check, begins
// and ends at the given poses, keeps the spacing, and needs no flip.
TEST(ChooseHeadings, AutoThroughAnLCorridorIsFreeWithoutFlips) {
  const maps::OccupancyGrid g = lCorridor();
  const maps::Footprint fp = maps::Footprint::paperRobot();
  const maps::FootprintChecker planning(g, fp.inflated(0.025));
  const std::vector<Vec> corner = polyline({{1.5, 1.75}, {6.75, 1.75}, {6.75, 7.5}}, 0.05);
  const std::vector<Vec> round = smoothCorners(corner, planning);
  EXPECT_LT(length(round), length(corner) - 0.1);
  for (std::size_t k = 1; k < round.size(); ++k) EXPECT_LE((round[k] - round[k - 1]).norm(), 0.05 + 1e-9);
  EXPECT_EQ(round.front(), corner.front());
  EXPECT_EQ(round.back(), corner.back());
  for (HeadingMode mode : {HeadingMode::Auto, HeadingMode::Fixed, HeadingMode::Tangent}) {
    HeadingProblem p;
    p.positions = round;
    p.start_yaw = -0.3;
    p.goal_yaw = 1.4;
    p.mode = mode;
    const HeadingProfile h = chooseHeadings(p, planning, 0.05);
    if (mode != HeadingMode::Auto && !h.ok) continue;  // fixed or tangent may not fit the arc
    ASSERT_TRUE(h.ok) << toString(mode) << ": " << h.message;
    EXPECT_TRUE(posesFreeBruteForce(g, fp, h.poses)) << toString(mode);
    EXPECT_NEAR(h.poses.front().yaw, -0.3, 1e-12);
    EXPECT_NEAR(angleDiff(h.poses.back().yaw, 1.4), 0.0, 1e-12);
    EXPECT_NEAR(h.poses.back().x, 6.75, 1e-12);
    const double rc = fp.inflated(0.025).circumscribedRadius();
    for (std::size_t k = 1; k < h.poses.size(); ++k) {
      const Pose2 &a = h.poses[k - 1], &b = h.poses[k];
      EXPECT_LE(std::hypot(b.x - a.x, b.y - a.y), 0.05 + 1e-9);
      EXPECT_LE(rc * std::abs(angleDiff(b.yaw, a.yaw)), 0.05 + 1e-9);
    }
    if (mode == HeadingMode::Auto) {
      EXPECT_EQ(h.flips, 0);
    }
  }
}

// A body that fits the corridor only lengthwise: 1.3 m long, 0.6 m wide in a 0.9 m corridor.
// Fixed and tangent collide somewhere (reported, never returned); auto finds the way or says so.
TEST(ChooseHeadings, NeverReturnsACollidingProfile) {
  const maps::OccupancyGrid g = gridOf(8.0, 8.0, [](double x, double y) {
    const bool east = x > 0.3 && x < 7.7 && y > 1.0 && y < 1.9;
    const bool open = x > 4.0 && x < 7.7 && y > 1.0 && y < 7.7;
    return !(east || open);
  });
  const maps::Footprint fp(1.3, 0.6, 0.0);
  const maps::FootprintChecker c(g, fp.inflated(0.025));
  HeadingProblem p;
  p.positions = polyline({{1.0, 1.45}, {5.5, 1.45}, {5.5, 6.0}}, 0.05);
  p.start_yaw = 0.0;
  p.goal_yaw = 0.0;
  p.mode = HeadingMode::Fixed;
  const HeadingProfile fixed = chooseHeadings(p, c, 0.05);
  EXPECT_TRUE(fixed.ok) << fixed.message;  // lengthwise all the way, in the open at the corner
  if (fixed.ok) {
    EXPECT_TRUE(posesFreeBruteForce(g, fp, fixed.poses));
  }
  p.start_yaw = kPi / 2;  // sideways in the narrow corridor: no profile can start there
  for (HeadingMode mode : {HeadingMode::Auto, HeadingMode::Fixed, HeadingMode::Tangent}) {
    p.mode = mode;
    const HeadingProfile h = chooseHeadings(p, c, 0.05);
    EXPECT_FALSE(h.ok) << toString(mode);
    EXPECT_TRUE(h.poses.empty());
    EXPECT_FALSE(h.message.empty());
  }
}

// Seeded random boxes in a 12 m x 12 m field, random polyline of free points: whatever auto
// returns is free by the brute-force check and exactly spans the given poses.
TEST(ChooseHeadings, RandomFieldsGiveFreeProfilesOrNone) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int solved = 0;
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<std::array<double, 4>> boxes;
    for (int b = 0; b < 6; ++b) {
      const double x = 1.5 + 9.0 * U(rng), y = 1.5 + 9.0 * U(rng);
      boxes.push_back({x, y, x + 0.3 + 1.2 * U(rng), y + 0.3 + 1.2 * U(rng)});
    }
    const maps::OccupancyGrid g = gridOf(12.0, 12.0, [&](double x, double y) {
      for (const auto& b : boxes)
        if (x > b[0] && x < b[2] && y > b[1] && y < b[3]) return true;
      return false;
    });
    const maps::Footprint fp = maps::Footprint::paperRobot();
    const maps::FootprintChecker c(g, fp.inflated(0.025));
    std::vector<Vec> corners{{0.9, 0.9}};
    for (int k = 0; k < 3; ++k) corners.push_back({1.0 + 10.0 * U(rng), 1.0 + 10.0 * U(rng)});
    std::vector<Vec> pts{corners[0]};
    for (std::size_t k = 1; k < corners.size(); ++k) {
      const auto piece = polyline({corners[k - 1], corners[k]}, 0.05);
      pts.insert(pts.end(), piece.begin() + 1, piece.end());
    }
    HeadingProblem p;
    p.positions = smoothCorners(pts, c);
    p.start_yaw = 2.0 * kPi * U(rng) - kPi;
    p.goal_yaw = 2.0 * kPi * U(rng) - kPi;
    const HeadingProfile h = chooseHeadings(p, c, 0.05);
    if (!h.ok) continue;
    ++solved;
    EXPECT_TRUE(posesFreeBruteForce(g, fp, h.poses)) << "trial " << trial;
    EXPECT_TRUE(posesFree(c, h.poses, 0.05));
    EXPECT_NEAR(h.poses.front().x, 0.9, 1e-12);
    EXPECT_NEAR(angleDiff(h.poses.back().yaw, p.goal_yaw), 0.0, 1e-12);
  }
  EXPECT_GT(solved, 0);
}

TEST(SmoothCorners, RejectsBadOptionsAndKeepsCornersWithoutRoom) {
  const maps::OccupancyGrid g = lCorridor();
  const maps::FootprintChecker c(g, maps::Footprint::paperRobot());
  CornerSmoothingOptions o;
  o.spacing = 0.0;
  EXPECT_THROW(smoothCorners({{1, 1}, {2, 2}}, c, o), std::invalid_argument);
  o.spacing = 0.05;
  for (const double bad : {-0.1, std::nan("")}) {
    CornerSmoothingOptions w = o;
    w.wide_radius = bad;
    EXPECT_THROW(smoothCorners({{1, 1}, {2, 2}}, c, w), std::invalid_argument);
    CornerSmoothingOptions h = o;
    h.held_heading = bad == -0.1 ? std::numeric_limits<double>::infinity() : bad;
    EXPECT_THROW(smoothCorners({{1, 1}, {2, 2}}, c, h), std::invalid_argument);
  }
  o.max_radius = 0.5 * o.min_radius;  // no arcs: the polyline as given, resampled
  const std::vector<Vec> sharp = smoothCorners({{1.5, 1.75}, {6.75, 1.75}, {6.75, 7.5}}, c, o);
  EXPECT_NEAR(length(sharp), 5.25 + 5.75, 1e-9);
}

// A crab across the open, start and goal facing north, travelling east: at the start heading
// every wheel sits at -90 deg, the steering range's end, for the whole way (nothing left to
// correct with). With the range-margin cost the search turns the body off it; without it
// (range_margin 0) it stays there. Depth measured on the output poses (body-frame travel
// direction of the origin), both free by the brute-force check.
TEST(ChooseHeadings, AutoKeepsTheWheelsOffTheRangeEnds) {
  const maps::OccupancyGrid g = gridOf(12.0, 6.0, [](double, double) { return false; });
  const maps::Footprint fp = maps::Footprint::paperRobot();
  const maps::FootprintChecker c(g, fp.inflated(0.025));
  HeadingProblem p;
  p.positions = polyline({{1.5, 3.0}, {10.5, 3.0}}, 0.05);
  p.start_yaw = kPi / 2;
  p.goal_yaw = kPi / 2;
  const auto shareInMargin = [](const std::vector<Pose2>& poses) {
    double in = 0.0, all = 0.0;
    for (std::size_t k = 1; k < poses.size(); ++k) {
      const double dx = poses[k].x - poses[k - 1].x, dy = poses[k].y - poses[k - 1].y, l = std::hypot(dx, dy);
      if (l < 1e-9) continue;
      const double a = std::abs(angleDiff(std::atan2(dy, dx), poses[k - 1].yaw));  // body-frame direction
      const double off_end = std::min(std::abs(a - kPi / 2), kPi - std::abs(a - kPi / 2));
      all += l;
      if (off_end < degToRad(10.0) - 1e-9) in += l;
    }
    return in / all;
  };
  const HeadingProfile with = chooseHeadings(p, c, 0.05);
  ASSERT_TRUE(with.ok) << with.message;
  EXPECT_TRUE(posesFreeBruteForce(g, fp, with.poses));
  EXPECT_LT(shareInMargin(with.poses), 0.25);
  EXPECT_EQ(with.flips, 0);
  p.range_margin = 0.0;
  const HeadingProfile without = chooseHeadings(p, c, 0.05);
  ASSERT_TRUE(without.ok) << without.message;
  EXPECT_TRUE(posesFreeBruteForce(g, fp, without.poses));
  EXPECT_GT(shareInMargin(without.poses), 0.9);
  p.range_margin = -0.1;
  EXPECT_THROW(chooseHeadings(p, c, 0.05), std::invalid_argument);
  p.range_margin = 0.1;
  p.margin_weight = NAN;
  EXPECT_THROW(chooseHeadings(p, c, 0.05), std::invalid_argument);
}

// The heading problem on RRTConnect's first path (deterministic for its seed) from start to
// goal, its corners rounded; empty positions when planning failed.
HeadingProblem firstPathProblem(const PathPlanner& planner, const Pose2& start, const Pose2& goal,
                                std::uint32_t seed) {
  PlanRequest rq;
  rq.start = start;
  rq.goal = goal;
  rq.planner = PlannerType::RRTConnect;
  rq.stop_at_first_solution = true;
  rq.heading = HeadingMode::Free;
  rq.time_budget = 30.0;
  rq.seed = seed;
  const PlanResult r = planner.plan(rq);
  HeadingProblem p;
  if (r.status != PlanStatus::Exact) return p;
  std::vector<Vec> poly;
  for (const Pose2& w : r.waypoints) poly.emplace_back(w.x, w.y);
  p.positions = smoothCorners(poly, planner.planningChecker());
  p.start_yaw = start.yaw;
  p.goal_yaw = goal.yaw;
  return p;
}

// The maze's planned positions (RRTConnect's first path, deterministic for its seed) are long
// enough (over 1000) to be searched on every other position. The profile must hold at the
// positions between the searched ones too: the motion between two searched ones runs through
// them, not along the chord, which cuts the polyline's corners (8 of seeds 1-12 failed the
// final check that way before). Found without a time limit, free by the brute-force check,
// with few flips (the planner's own headings need about a hundred).
TEST(ChooseHeadings, LongMazePathsSearchedOnEveryOtherPositionAreFree) {
  const maps::OccupancyGrid grid = test::projectMap("maze");
  const maps::Footprint fp = maps::Footprint::paperRobot();
  const PathPlanner planner(grid, fp);
  const Pose2 start{0.825, 0.825, 0.0}, goal{14.325, 14.325, kPi / 2};
  for (std::uint32_t seed : {3u, 5u, 7u}) {
    const HeadingProblem p = firstPathProblem(planner, start, goal, seed);
    ASSERT_GT(p.positions.size(), 1100u) << "seed " << seed;  // searched with a stride of 2 or more
    const HeadingProfile h = chooseHeadings(p, planner.planningChecker(), planner.motionStep());
    ASSERT_TRUE(h.ok) << "seed " << seed << ": " << h.message;
    EXPECT_TRUE(posesFreeBruteForce(grid, fp, h.poses)) << "seed " << seed;
    EXPECT_LE(h.flips, 20) << "seed " << seed;
    EXPECT_NEAR(h.poses.front().x, start.x, 1e-12);
    EXPECT_NEAR(angleDiff(h.poses.back().yaw, goal.yaw), 0.0, 1e-12);
  }
}

// Where a step of the profile rotates by more than spacing / r_c, the output gets a pose in
// between, which the final check tests exactly, and it tests each step's interior at the
// motion step; the search's motion checks sampled other states, and on the warehouse its
// profile failed its own final check (every default plan of the demo fell back to the
// planner's headings). The search now checks the states the final check tests: a profile it
// finds passes (the others end with "no collision-free heading profile reaches", where the
// 2.5 deg grid has no free headings near the planner's path), free by the brute-force check.
TEST(ChooseHeadings, FoundProfilesPassTheFinalCheck) {
  const maps::OccupancyGrid grid = test::projectMap("warehouse");
  const maps::Footprint fp = maps::Footprint::paperRobot();
  const PathPlanner planner(grid, fp);
  int found = 0;
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const HeadingProblem p = firstPathProblem(planner, {4.0, 3.35, 0.0}, {20.0, 10.95, kPi}, seed);
    ASSERT_GT(p.positions.size(), 1u) << "seed " << seed;
    const HeadingProfile h = chooseHeadings(p, planner.planningChecker(), planner.motionStep());
    if (!h.ok) {
      EXPECT_EQ(h.message.rfind("no collision-free heading profile reaches", 0), 0u) << "seed " << seed << ": " << h.message;
      continue;
    }
    ++found;
    EXPECT_TRUE(posesFreeBruteForce(grid, fp, h.poses)) << "seed " << seed;
  }
  EXPECT_GE(found, 3);  // seeds 1, 2 and 4
}

// Planning with each heading mode on the warehouse demo problem: paths free by brute force.
TEST(PlanHeadings, EveryModeOnTheWarehouseIsFreeByBruteForce) {
  const maps::OccupancyGrid grid = test::projectMap("warehouse");
  const PathPlanner planner(grid, maps::Footprint::paperRobot());
  for (HeadingMode mode : {HeadingMode::Auto, HeadingMode::Tangent, HeadingMode::Fixed, HeadingMode::Free}) {
    PlanRequest rq;
    rq.start = {4.0, 3.35, 0.0};
    rq.goal = {20.0, 10.95, kPi};
    rq.time_budget = 0.5;
    rq.heading = mode;
    const PlanResult r = planner.plan(rq);
    if (mode == HeadingMode::Auto || mode == HeadingMode::Free) {
      ASSERT_EQ(r.status, PlanStatus::Exact) << toString(mode) << ": " << r.message;
      // Auto falls back to the planner's headings only saying so.
      if (r.heading != toString(mode)) {
        EXPECT_EQ(mode, HeadingMode::Auto);
        EXPECT_EQ(r.heading, "free");
        EXPECT_NE(r.message.find("fell back"), std::string::npos) << r.message;
      }
    }
    if (mode == HeadingMode::Auto && r.heading == "auto") {
      EXPECT_FALSE(r.planner_path.empty());
    }
    if (r.status != PlanStatus::Exact) {
      EXPECT_EQ(r.status, PlanStatus::Failed);
      EXPECT_TRUE(r.path.empty());
      continue;
    }
    EXPECT_TRUE(posesFreeBruteForce(grid, planner.checker().footprint(), r.path)) << toString(mode);
    EXPECT_TRUE(test::pathIsFree(planner.checker(), r, rq.start, rq.goal, rq.interpolation_spacing));
  }
}

// Heading fixed plans its positions in the start heading's slice: on the maze and the yard the
// SE(2) planner's positions did not fit a held heading ("the footprint collides at ..."); now
// the body is held at the start's heading all the way, turns in place only at the goal, is free
// by brute force, and the path is no shorter than the inscribed-disk bound.
TEST(PlanHeadings, FixedHoldsTheStartHeadingOnTheMazeAndTheYard) {
  struct Case {
    const char* map;
    Pose2 start, goal;
  };
  for (const Case& c : {Case{"maze", {0.825, 0.825, 0.0}, {14.325, 14.325, 0.5 * kPi}},
                        Case{"yard", {1.5, 1.5, 0.25 * kPi}, {18.5, 18.5, 0.25 * kPi}}}) {
    const maps::OccupancyGrid grid = test::projectMap(c.map);
    const PathPlanner planner(grid, maps::Footprint::paperRobot());
    PlanRequest rq;
    rq.start = c.start;
    rq.goal = c.goal;
    rq.heading = HeadingMode::Fixed;
    const PlanResult r = planner.plan(rq);
    ASSERT_EQ(r.status, PlanStatus::Exact) << c.map << ": " << r.message;
    EXPECT_EQ(r.planner, "HeldHeading");
    EXPECT_EQ(r.heading, "fixed");
    EXPECT_TRUE(r.planner_path.empty());
    EXPECT_LE(r.total_time, rq.time_budget);
    ASSERT_GE(r.path.size(), 2u);
    // The start heading until the goal's position, then the turn in place there.
    std::size_t k = 0;
    while (k < r.path.size() && (r.path[k].x != c.goal.x || r.path[k].y != c.goal.y)) {
      EXPECT_NEAR(angleDiff(r.path[k].yaw, c.start.yaw), 0.0, 1e-9) << c.map << " pose " << k;
      ++k;
    }
    ASSERT_LT(k, r.path.size()) << c.map;
    for (; k < r.path.size(); ++k) {
      EXPECT_EQ(r.path[k].x, c.goal.x);
      EXPECT_EQ(r.path[k].y, c.goal.y);
    }
    EXPECT_NEAR(angleDiff(r.path.back().yaw, c.goal.yaw), 0.0, 1e-9);
    EXPECT_TRUE(posesFreeBruteForce(grid, planner.checker().footprint(), r.path)) << c.map;
    EXPECT_TRUE(test::pathIsFree(planner.checker(), r, rq.start, rq.goal, rq.interpolation_spacing)) << c.map;
    const maps::PathLowerBound lb = maps::pathLowerBound(planner.checker(), {c.start.x, c.start.y}, {c.goal.x, c.goal.y});
    EXPECT_GE(r.length, lb.length) << c.map;
    EXPECT_LE(r.length, 1.15 * lb.length) << c.map;  // measured 1.11 (maze) and 1.00 (yard)
  }
}

// A gap 0.85 m wide in a wall: the body (0.75 m long, 0.80 m wide with its margin, 0.85 m with
// the planner's motion inflation) passes it held across the wall (heading 90 deg), not held
// along it. Fixed at 90 deg is planned through the gap; fixed at 0 deg fails, saying why for
// both position sources (the held-heading search, then the SE(2) planner), with no path.
TEST(PlanHeadings, FixedPassesAGapOnlyAtTheHeadingThatFits) {
  const int n = 200;  // 10 m x 10 m at 5 cm; a wall along x = 5 m with the gap at y 4.6..5.45 m
  std::vector<std::int8_t> cells(static_cast<std::size_t>(n * n), 0);
  for (int j = 0; j < n; ++j) {
    if (j >= 92 && j < 109) continue;
    for (int i = 98; i < 102; ++i) cells[static_cast<std::size_t>(j * n + i)] = 100;
  }
  const maps::OccupancyGrid grid(n, n, 0.05, {0.0, 0.0}, cells);
  const PathPlanner planner(grid, maps::Footprint::paperRobot());
  PlanRequest rq;
  rq.heading = HeadingMode::Fixed;
  rq.time_budget = 0.3;
  rq.start = {2.0, 5.0, 0.5 * kPi};
  rq.goal = {8.0, 5.0, 0.5 * kPi};
  const PlanResult across = planner.plan(rq);
  ASSERT_EQ(across.status, PlanStatus::Exact) << across.message;
  EXPECT_EQ(across.planner, "HeldHeading");
  EXPECT_TRUE(posesFreeBruteForce(grid, planner.checker().footprint(), across.path));
  for (const Pose2& p : across.path) EXPECT_NEAR(angleDiff(p.yaw, 0.5 * kPi), 0.0, 1e-9);
  rq.start.yaw = rq.goal.yaw = 0.0;
  const PlanResult along = planner.plan(rq);
  EXPECT_FALSE(along.solved());  // the SE(2) planner finds no way either
  EXPECT_TRUE(along.path.empty());
  EXPECT_NE(along.message.find("held-heading search: no way with the body held at the start's heading"), std::string::npos)
      << along.message;
  EXPECT_NE(along.message.find("; the planner: "), std::string::npos) << along.message;
  // Without the planner's fallback: failed at once, saying so, the planner not run.
  rq.held_fallback = false;
  const PlanResult alone = planner.plan(rq);
  EXPECT_EQ(alone.status, PlanStatus::Failed);
  EXPECT_TRUE(alone.path.empty());
  EXPECT_NE(alone.message.find("no planner fallback"), std::string::npos) << alone.message;
  EXPECT_TRUE(std::isnan(alone.first_solution_time));
}

}  // namespace
}  // namespace fourws::planning
