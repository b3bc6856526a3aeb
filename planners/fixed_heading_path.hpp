#pragma once
// Internal: a path of the footprint with the body held at one heading (a 4WS robot can crab),
// from a grid search in that heading's configuration-space slice. Only planners/*.cpp include it.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "fourws/maps/footprint_checker.hpp"

namespace fourws::planning::detail {

/// Body-origin waypoints from `start` to `goal` (both included) such that the footprint held at
/// `heading` is free at every point of every segment sampled `step` apart (isFree of
/// `checker`); empty when the two are not connected in that slice, when the map has more than
/// `max_cells` cells, or when `stop` returns true (polled during the search).
///
/// The slice is the set of grid cells whose centre is a free origin at `heading`; A* over it,
/// 16-connected (knight moves too, so that the chain bends by 26.6 deg, not only 45), finds the
/// shortest chain of cell centres; it is then pulled taut greedily: from each kept waypoint the
/// farthest later chain point in straight free sight (doubling, then bisection) is the next.
std::vector<Eigen::Vector2d> fixedHeadingWaypoints(const maps::FootprintChecker& checker, const Eigen::Vector2d& start,
                                                   const Eigen::Vector2d& goal, double heading, double step,
                                                   std::size_t max_cells, const std::function<bool()>& stop);

}  // namespace fourws::planning::detail
