#pragma once
/// @file pose_path_check.hpp
/// Collision check of a sequence of poses and the straight SE(2) motions between them.

#include <cstddef>
#include <vector>

#include "fourws/maps/footprint_checker.hpp"
#include "fourws/pose.hpp"

namespace fourws::planning {

/// Number of equal pieces the linear SE(2) motion a -> b is checked in so that no point of a
/// body of circumscribed radius `rc` moves more than `step` between two checked states
/// (|dp| + rc |dyaw| <= step per piece).
int motionPieces(const Pose2& a, const Pose2& b, double rc, double step);

/// Whether every pose and every motion between consecutive poses is free for `checker`, the
/// motions checked at motionPieces() of checker.footprint().circumscribedRadius(). With the
/// footprint grown by step / 2 (PathPlanner::planningChecker()), every swept point lies within
/// step / 2 of a checked state's point, so the swept area is covered. `first_bad` (optional)
/// receives the index of the first pose whose motion from the previous one (or itself) fails.
bool posesFree(const maps::FootprintChecker& checker, const std::vector<Pose2>& poses, double step,
               std::size_t* first_bad = nullptr);

}  // namespace fourws::planning
