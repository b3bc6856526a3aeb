#pragma once
/// @file plan_result.hpp
/// What a planning call returns: an outcome value, never an exception.

#include <limits>
#include <string>
#include <vector>

#include "fourws/pose.hpp"

namespace fourws::planning {

enum class PlanStatus {
  Exact,         ///< the path reaches the goal
  Approximate,   ///< the path ends goal_distance short of the goal
  NoPath,        ///< nothing found within the time budget
  InvalidStart,  ///< the start pose is off the map or in collision (see message)
  InvalidGoal,   ///< the goal pose is off the map or in collision (see message)
  Failed,        ///< OMPL reported an error (see message)
  Cancelled,     ///< the caller's stop token ended planning (no path is returned)
};

/// "exact", "approximate", "no_path", "invalid_start", "invalid_goal", "failed", "cancelled".
const char* toString(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::Failed;
  std::string message;
  /// The planner's name (toString(PlannerType)), or "HeldHeading" when heading Fixed's own
  /// search gave the positions (PlanRequest::heading).
  std::string planner;
  /// The path in driving order, interpolated to the requested spacing (empty without a path).
  std::vector<Pose2> path;
  /// The simplified waypoints the path interpolates.
  std::vector<Pose2> waypoints;
  /// State-space distance from the path's end to the goal (0 when exact).
  double goal_distance = std::numeric_limits<double>::quiet_NaN();
  /// Seconds from the start of the solve to the first exact solution (NaN if none).
  double first_solution_time = std::numeric_limits<double>::quiet_NaN();
  double solve_time = 0.0;     ///< seconds in the planner
  double simplify_time = 0.0;  ///< seconds in PathSimplifier and re-validation
  double total_time = 0.0;     ///< seconds in plan(), all included
  double length = 0.0;         ///< m travelled by the body origin along `path`
  double min_clearance = std::numeric_limits<double>::quiet_NaN();  ///< m, footprint to obstacles
  bool simplified = false;     ///< the simplified path passed re-validation and is used
  /// The heading mode of `path` ("free" when auto found no free profile, see message).
  std::string heading;
  bool corners_smoothed = false;  ///< the path's corners were rounded into arcs
  /// With new headings: the path as heading Free gives it (the planner's own headings), for a
  /// caller that times both (PlanAndTrack keeps whichever arrives sooner); else empty.
  std::vector<Pose2> planner_path;
  double heading_time = 0.0;   ///< seconds in corner smoothing and the heading profile
  /// Seconds in fourws::planForRobot's refinement against the timed reference (0 without).
  double refine_time = 0.0;
  /// The work done, whatever stopped it: polls of the planner's termination condition (about
  /// one sample and extension each, the shortcutting's chunks included, and the one to three
  /// polls that said stop) and timed references the refinement built. A clock-limited run's
  /// figures, passed as PlanRequest::work, repeat about as much work on any machine.
  long planner_polls = 0;
  int refine_evaluations = 0;
  /// PlanRequest::work was set and every stage stopped by its count before time_budget (the
  /// guard) ended: the result depends only on the request and its seed, not on the machine.
  /// Never for PRMstar, whose roadmap thread makes its polls interleave differently each run.
  bool repeatable = false;

  bool solved() const { return status == PlanStatus::Exact; }
};

}  // namespace fourws::planning
