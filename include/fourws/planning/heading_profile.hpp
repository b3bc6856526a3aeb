#pragma once
/// @file heading_profile.hpp
/// Headings for planned body-origin positions: a 4WS robot chooses where it goes and where it
/// faces separately.

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fourws/angles.hpp"
#include "fourws/geometry.hpp"
#include "fourws/limits.hpp"
#include "fourws/maps/footprint_checker.hpp"
#include "fourws/pose.hpp"

namespace fourws::planning {

enum class HeadingMode {
  Auto,     ///< chosen for the fewest flips and least time (chooseHeadings)
  Tangent,  ///< facing the travel direction, turning in place at the ends (car-like)
  Fixed,    ///< the start heading throughout, turning in place at the end (crab)
  Free,     ///< the planner's own headings (the SE(2) planner samples them freely)
};

/// "auto", "tangent", "fixed", "free".
const char* toString(HeadingMode mode);
/// @throws std::invalid_argument naming the bad name and the valid ones.
HeadingMode parseHeadingMode(const std::string& name);

/// How deep `angle` (rad) lies in the margin of width `margin` (> 0) inside the steering range
/// [lo, hi]: 0 up to the margin's inner edge, 1 at the range's ends, at most 1.5 beyond them.
/// The range-margin cost of chooseHeadings() and of fourws::refinePath().
inline double rangeMarginDepth(double angle, double lo, double hi, double margin) {
  return std::min(1.5, std::max({angle - (hi - margin), lo + margin - angle, 0.0}) / margin);
}

struct HeadingProblem {
  std::vector<Eigen::Vector2d> positions;  ///< body origin, consecutive points <= spacing apart
  double start_yaw = 0.0, goal_yaw = 0.0;
  HeadingMode mode = HeadingMode::Auto;    ///< Auto, Tangent or Fixed
  RobotGeometry geometry = RobotGeometry::paper();
  RobotLimits limits{};
  /// A wheel keeps its drive branch until it is this far outside the steering range (the
  /// reference's rule, tracking::TrackerConfig::flip_hysteresis), rad >= 0.
  double flip_hysteresis = degToRad(3.0);
  /// Auto: where a wheel's travel direction jumps by more than this between consecutive
  /// motions the reference stops to re-steer (tracking::TrackerConfig::resteer_angle); the
  /// search charges such a junction a stop and the re-steer, and a smaller jump the time the
  /// steering rate needs beyond the motion's own. rad > 0; +inf turns the charge off.
  double resteer_angle = degToRad(30.0);
  /// Auto: a motion with a wheel within this margin of the steering range's ends costs
  /// margin_weight times its time at v_max times the wheel's depth into the margin (0 at its
  /// inner edge, 1 at the range's end): the tracker needs angle left to correct with (the
  /// objective of fourws::refinePath, the same defaults). rad >= 0, and >= 0; 0 turns it off.
  double range_margin = degToRad(10.0);
  double margin_weight = 1.0;
  double spacing = 0.05;  ///< m, > 0: position spacing of the output; rotation <= spacing / r_c
  /// s, > 0: past it the search gives up (ok false, "time limit"); +inf: no limit.
  double time_limit = std::numeric_limits<double>::infinity();
};

struct HeadingProfile {
  bool ok = false;
  std::string message;       ///< why not, when !ok
  std::vector<Pose2> poses;  ///< from (positions[0], start_yaw) to (positions.back(), goal_yaw)
  int flips = 0;             ///< drive-branch changes the profile needs (Auto: predicted)
  int turns_in_place = 0;    ///< at the ends and at corners
  /// Auto without a profile: the first position no free state of the search reaches (the
  /// last position when no state there can turn onto the goal; positions.size() when the
  /// search got through and the final check failed).
  std::size_t failed_at = 0;
};

/// Headings along the positions. Auto: a shortest path over (position index, heading on a grid
/// of 2.5 deg or finer anchored at start_yaw, each wheel's drive branch), the heading changing by
/// at most three grid steps per position step (2.6 rad/m at 5 cm); cost = the time at v_max of the largest wheel
/// travel (rotation makes the outer wheels travel farther), plus per branch change (a flip: the
/// whole robot stops, its wheels turn by pi) the time to stop, re-steer and speed up again,
/// plus turning in place (stop, re-steer twice, rotate at v_max of the wheels): at the start,
/// at the end where the heading grid misses the goal (a goal within half a grid step is met by
/// a ramp over the last steps), and at corners (positions where the direction turns by more
/// than 10 deg), plus the range-margin cost (range_margin), plus the junction cost (resteer_angle) of the motion
/// into a state and the one out of it (charged for the state's cheapest arrival: the search is
/// then exact only without it). Paths of more than about 1000 positions are searched on every 2nd (3rd, ...)
/// position, the headings between interpolated. Positions farther than r_c + 1.5 cells + spacing from every blocked cell skip
/// the collision checks (any heading is free there). The chosen headings are then smoothed (moving average) where that stays free.
/// Every state and every motion between consecutive poses is checked with `checker` at
/// motionPieces(step) (posesFree); a profile that is not free is never returned (ok false).
/// Deterministic. @throws std::invalid_argument for an empty position list, mode Free,
/// non-finite values or a non-positive spacing or step.
HeadingProfile chooseHeadings(const HeadingProblem& problem, const maps::FootprintChecker& checker,
                              double step);

}  // namespace fourws::planning
