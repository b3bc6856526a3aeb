#pragma once
/// @file corner_smoothing.hpp
/// Rounds the corners of a body-origin polyline into circular arcs where the map allows.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "fourws/maps/footprint_checker.hpp"

namespace fourws::planning {

struct CornerSmoothingOptions {
  double spacing = 0.05;     ///< m between output points, > 0
  double max_radius = 3.0;   ///< m, the largest arc tried at a corner, > 0
  /// m, arcs are halved down to this; below it the corner stays (max_radius < min_radius: no arcs)
  double min_radius = 0.1;
  double heading_step = 0.1745;  ///< rad between the headings tried at each arc point, > 0
  /// m, >= 0: a corner whose arc would be smaller than this (a taut path touches the obstacle
  /// at its vertex, leaving no room inside) is first tried wider: its vertex moved outward
  /// along the bisector just so far that an arc of this radius (halved while still larger
  /// than the arc it had) passes through the old vertex, when the moved legs and the arc admit some
  /// free heading at every point. 0: never. The arc at which the steering rate allows v_max
  /// is v_max / steer_rate_max (PathPlanner sets that).
  double wide_radius = 0.0;
  /// Set: every point is checked at this heading only (heading fixed: the body held at it)
  /// instead of some heading_step-spaced one.
  std::optional<double> held_heading;
};

/// The polyline (consecutive duplicates and collinear points dropped; corners moved outward
/// first where options.wide_radius asks) with each corner replaced by the arc tangent to both
/// legs, of the largest radius (max_radius, halved down to
/// min_radius) that uses at most half of each inner leg (all of an end leg) and whose every
/// point admits some free heading of `checker` (tried every heading_step). The arc is shorter
/// than the corner it replaces (a moved corner's is longer than the old corner by at most
/// a few cm). The check is only necessary for a collision-free path: the
/// caller chooses the headings and validates them (chooseHeadings()). Output points are at
/// most `spacing` apart and begin and end at the polyline's ends.
/// @throws std::invalid_argument naming the option and value.
std::vector<Eigen::Vector2d> smoothCorners(const std::vector<Eigen::Vector2d>& polyline,
                                           const maps::FootprintChecker& checker,
                                           const CornerSmoothingOptions& options = {});

/// smoothCorners() with what it did: `corner[k]` is the corner (vertex of the cleaned
/// polyline, 1-based inner vertices) whose arc or vertex point k belongs to, -1 on a straight
/// leg; `radius[c]` the arc radius of corner c (0: kept sharp).
struct RoundedPath {
  std::vector<Eigen::Vector2d> points;
  std::vector<int> corner;
  std::vector<double> radius;
};

/// As smoothCorners(), each corner c's radius also capped by `caps[c]` where caps is long
/// enough (a caller shrinking arcs that later proved too wide, see PathPlanner).
RoundedPath roundCorners(const std::vector<Eigen::Vector2d>& polyline, const maps::FootprintChecker& checker,
                         const CornerSmoothingOptions& options, const std::vector<double>& caps);

}  // namespace fourws::planning
