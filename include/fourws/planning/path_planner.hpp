#pragma once
/// @file path_planner.hpp
/// OMPL planning of the footprint on an occupancy grid (no OMPL types here).

#include <cstdint>
#include <optional>
#include <memory>
#include <stop_token>

#include "fourws/maps/footprint_checker.hpp"
#include "fourws/planning/heading_profile.hpp"
#include "fourws/planning/plan_result.hpp"
#include "fourws/planning/planner_type.hpp"

namespace fourws::planning {

/// How the robot may move between states.
enum class MotionModel {
  Omnidirectional,  ///< SE(2): crab and turn in place, position and heading free (default)
  ReedsShepp,       ///< Ackermann-only: Reeds-Shepp curves of min_turning_radius
};

/// Work counts that replace the clock (PlanRequest::work). The defaults are about what the
/// default 1 s budget buys on the warehouse demo's problem on a busy 2-core machine (about 60 %
/// of what it buys on a quiet one; docs/planning.md, "Repeatable planning").
struct PlanWork {
  /// >= 1: the planner (and the shortcutting inside RRTConnectRestarts) stops after this many
  /// polls of its termination condition; a first-solution planner stops at its solution sooner.
  long planner_polls = 50000;
  /// >= 0: fourws::planForRobot's refinement search builds at most this many timed references
  /// (split between its two starts when it refines both; the passes after the search add at
  /// most 42 per stop and per run near the range's ends); 0: no refinement.
  int refine_evaluations = 1000;
};

struct PlanRequest {
  Pose2 start;
  Pose2 goal;
  /// Default chosen by measurement (docs/planning.md): near-shortest paths within the budget.
  PlannerType planner = PlannerType::RRTConnectRestarts;
  double time_budget = 1.0;      ///< s, finite and > 0
  std::uint32_t seed = 1;        ///< >= 1 (OMPL cannot take 0)
  MotionModel motion = MotionModel::Omnidirectional;
  double min_turning_radius = 0.0;  ///< m, > 0 for ReedsShepp (see minTurningRadius())
  /// >= 0. Zero: minimise path length. Positive: length + weight * integral of 1 / (c + 0.1 m)
  /// along the path, c the clearance lower bound of each state (m).
  double clearance_weight = 0.0;
  bool simplify = true;          ///< shortcut and smooth with OMPL's PathSimplifier
  /// Anytime planners stop at their first exact solution instead of using the whole budget.
  bool stop_at_first_solution = false;
  /// Steering range (m) of RRTConnect and RRTConnectRestarts (the others keep OMPL's defaults); 0 keeps OMPL's default
  /// (20 % of the space extent, about 3 m on a 15 m maze). Measured with RRTConnect (9 seeds):
  /// first-solution median on the maze 464 ms at OMPL's default, 167 ms at 1 m; on the doorway
  /// 90 ms -> 13 ms.
  double range = 1.0;
  double interpolation_spacing = 0.05;  ///< m between output poses (also bounds rotation), > 0
  bool compute_clearance = true;        ///< fill PlanResult::min_clearance (exact, slower)
  /// Omnidirectional only: how the output's headings are chosen after the positions are
  /// planned (heading_profile.hpp). Auto (default): the heading search, falling back to the
  /// planner's own where no free profile is found (fourws::planForRobot then refines the
  /// result against the timed reference, keeping the wheels off the steering range's ends);
  /// Free: the planner's own; Tangent fails the plan where it does not fit. Fixed searches the
  /// positions itself, for the body held at the start's heading (an A* over the grid cells
  /// where that heading is free, pulled taut; PlanResult::planner "HeldHeading", no planner_path,
  /// the seed unused), turns in place at the goal, and falls back to the planner's positions
  /// where that finds no way; the plan fails, naming both reasons, where neither fits.
  HeadingMode heading = HeadingMode::Auto;
  /// Heading Fixed: where the held-heading search's positions do not do, try the planner's
  /// (false: the plan fails there at once; fourws::planForRobot, whose held alternative is
  /// worth only the search's few ms).
  bool held_fallback = true;
  /// With a heading mode other than Free: the time (s) kept for the heading stage at the end
  /// of time_budget. The planner and its shortcutting stop that long before the budget ends
  /// (longer, once the first path shows that the search needs more: about 0.4 ms per output
  /// pose, at most 80 % of the budget; never before the first path nor before half of the
  /// planner's own time); the heading search may run until the budget ends. Unset: min(0.1 time_budget, 0.15 s).
  /// fourws::planForRobot sets it to its refinement's share (the refinement gets what the
  /// heading search leaves). Finite, >= 0 and < time_budget.
  std::optional<double> heading_time;
  /// With a heading mode other than Free: round the position path's corners into arcs first
  /// (smoothCorners), falling back to the corners where no free heading profile fits the arcs.
  bool smooth_corners = true;
  /// The robot whose wheels the heading profile is chosen for (its cost model and branches).
  RobotGeometry geometry = RobotGeometry::paper();
  RobotLimits limits{};
  /// The timed reference's rules the heading search plans for (HeadingProblem's fields of the
  /// same names; tracking::TrackerConfig's defaults): a wheel keeps its drive branch until it
  /// is flip_hysteresis outside the steering range (rad, finite, >= 0), and a junction where a
  /// wheel's travel direction jumps by more than resteer_angle is a re-steering stop (rad,
  /// > 0; +inf: no junction cost). fourws::planForRobot sets both from its TrackerConfig.
  double flip_hysteresis = degToRad(3.0);
  double resteer_angle = degToRad(30.0);
  /// Unset (default): every stage stops by the clock within time_budget, so the result varies
  /// with the machine and its load for all but first-solution planners. Set: repeatable
  /// planning: the planner stops by work.planner_polls, the shortcutting and the heading stage
  /// run to their own ends, planForRobot's refinement stops by work.refine_evaluations, and
  /// time_budget is only the guard (PlanResult::repeatable false when it ended a stage).
  std::optional<PlanWork> work;
};

/// Plans collision-free paths for a footprint on one map.
///
/// Validity: a state is valid when the footprint, grown by motionInflation() = res / 2, is free
/// (FootprintChecker). A motion is checked at states no footprint point moves more than
/// res between (SE(2): |dp| + r_c |dtheta|; Reeds-Shepp: ds (1 + r_c / rho), r_c the
/// circumscribed radius); each point of the swept body lies within res / 2 of its place in a
/// checked state, so the grown footprints cover the whole swept area: no cell can be skipped.
/// Sampling is guided: three quarters of the samples fall within the circumscribed radius of the
/// shortest grid path of the inscribed disk (maps up to 4 M cells), the rest are uniform.
/// Simplified paths are re-validated segment by segment (falling back to the raw path). With
/// heading Free the output poses are interpolated along the validated motions; otherwise the
/// positions of the validated path have their corners rounded (smoothCorners) and get new
/// headings (chooseHeadings), every pose and motion re-checked with planningChecker() at
/// motionStep() (posesFree). The planner and shortcutting stop early enough to leave
/// min(10 % of the budget, 0.15 s) for that stage, which gives up (auto: keeps the planner's
/// headings) at the end of the budget.
///
/// OMPL's seed and log are process-wide: plan() holds one process-wide mutex while it seeds
/// (ompl::RNG::setSeed(seed) before creating the planner; OMPL 1.5.2 logs a complaint when
/// reseeding, which is routed away, and does reseed), so equal seeds give equal results for
/// planners stopped by solution (RRTConnect; anytime planners depend on timing unless
/// PlanRequest::work counts their work instead).
/// OMPL's log output is discarded. The planner stops 10 % of the budget (clamped to
/// [0.01 s, 0.5 s]) before its end; anytime runs are then shortcut in small chunks until the
/// budget ends (plan() keeps to it), first-solution runs (RRTConnect, stop_at_first_solution)
/// get one full PathSimplifier pass at least, which can take longer on long raw paths. With
/// PlanRequest::work the planner stops by its polls and every later stage runs to its end,
/// the budget only their guard (PlanResult::repeatable).
/// @code
///   fourws::planning::PathPlanner planner(grid, fourws::maps::Footprint::paperRobot());
///   fourws::planning::PlanRequest rq;
///   rq.start = {1, 1, 0}; rq.goal = {8, 5, 1.57};
///   auto result = planner.plan(rq);
///   if (result.solved()) use(result.path);
/// @endcode
class PathPlanner {
 public:
  PathPlanner(const maps::OccupancyGrid& grid, const maps::Footprint& footprint,
              maps::CollisionOptions options = {});

  /// @throws std::invalid_argument for a malformed request (budget, seed, radius, weight,
  /// spacing, a non-finite pose); every planning outcome is a PlanResult.
  PlanResult plan(const PlanRequest& request) const { return plan(request, std::stop_token{}); }

  /// As above, and a stop requested on `cancel` (a std::stop_source or std::jthread the caller
  /// owns, set from any thread) ends planning or simplification at the planner's next poll of
  /// its termination condition, with PlanStatus::Cancelled and no path.
  PlanResult plan(const PlanRequest& request, std::stop_token cancel) const;

  /// The checker of the body footprint as given (no motion inflation).
  const maps::FootprintChecker& checker() const { return *checker_; }
  /// The checker OMPL plans with (footprint grown by motionInflation()).
  const maps::FootprintChecker& planningChecker() const { return *planning_checker_; }
  double motionInflation() const { return 0.5 * resolution_; }
  /// Largest displacement of any footprint point between two checked states of a motion (m).
  double motionStep() const { return resolution_; }

 private:
  std::shared_ptr<const maps::FootprintChecker> checker_, planning_checker_;
  double resolution_;
};

}  // namespace fourws::planning
