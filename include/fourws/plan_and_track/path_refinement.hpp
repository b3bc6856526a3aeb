#pragma once
/// @file path_refinement.hpp
/// A planned path improved with the timed reference as the judge: local changes of the
/// headings and rounded corners, each kept only when it is collision-free and the reference
/// arrives sooner (or keeps the wheels farther from the steering range's ends).

#include <cstdint>
#include <limits>
#include <stop_token>
#include <vector>

#include "fourws/angles.hpp"
#include "fourws/maps/footprint_checker.hpp"
#include "fourws/pose.hpp"
#include "fourws/tracking/tracker_config.hpp"

namespace fourws {

struct RefineOptions {
  /// rad >= 0: a wheel closer than this to an end of the steering range it may command
  /// ([commandMin, commandMax]) costs extra time, so the tracker keeps angle to correct with.
  double range_margin = degToRad(10.0);
  /// >= 0: at the range's end a segment costs (1 + weight) times its driving time at v_max
  /// (linear in the depth into the margin).
  double margin_weight = 1.0;
  /// s/rad >= 0: cost of the wheels' mean steering travel within legs, so that the headings
  /// do not wiggle (the reference would allow it, slowing for the steering rate, but the
  /// tracker is left no rate to correct with).
  double travel_weight = 0.2;
  /// s, > 0 (+inf: only max_evaluations limits it).
  double time_limit = std::numeric_limits<double>::infinity();
  int max_evaluations = 4000;  ///< >= 1, timed references built
  std::uint32_t seed = 1;      ///< of the move generator (deterministic for a seed and no time limit)
  /// m, > 0: the motions are re-checked at this step (PathPlanner::motionStep()).
  double step = 0.05;
  /// m, > 0: largest distance between consecutive output positions; a change that rotates
  /// the body by more than spacing / r_c between two poses is not tried.
  double spacing = 0.05;
  std::stop_token cancel;  ///< a stop requested ends the search at once (the best so far kept)
};

struct RefineResult {
  std::vector<Pose2> path;
  /// refineObjective() (duration + margin and travel costs, s) of the input and of `path`.
  double objective_before = 0.0, objective_after = 0.0;
  /// The reference's, s, timed as refineObjective() times it (without the drift flips).
  double duration_before = 0.0, duration_after = 0.0;
  int evaluations = 0, accepted = 0;
  /// Of `accepted`, the shifts of runs near the range's ends (refinePath's last pass): each
  /// lowers the objective of the reference as the tracker follows it (the drift flips
  /// included), which refineObjective() does not see, so objective_after may rise with them.
  int shifts = 0;
  bool changed = false;  ///< `path` is not the input
};

/// The objective refinePath() minimises: the reference's duration plus the range-margin and
/// steering-travel costs (+inf when the path cannot be timed). The reference is timed without
/// config.flip_drift's flips, which the range-margin cost stands for.
double refineObjective(const std::vector<Pose2>& path, const tracking::TrackerConfig& config,
                       const RefineOptions& options, double* duration = nullptr);

/// Local search from `path` (the first pose and the last min(20, n / 5) poses fixed). Moves, each on a window of poses
/// placed at random (half of them at the reference's stops): a smooth bump added to the
/// headings; the corner blended into a quadratic curve, or cut straight; headings or positions
/// averaged; the headings of a stretch with a wheel within range_margin of the range's ends
/// shifted. A move is kept when every pose and motion of the changed window is free for
/// `checker` (posesFree at options.step) and the objective of the path between the second
/// stops before and after it drops (the parts' times add up at stops); the whole path is
/// re-timed at the end and the input kept if that is not better. The search leaves the two
/// passes after it the share of the time their evaluations may take (at most a fifth); they
/// are not counted against max_evaluations (at most 42 per stop and per run). Both judge a
/// change by the objective of the reference as the tracker follows it (flip_drift's flips
/// included, which refineObjective() leaves out) on the whole path: first the headings of each
/// run with a wheel within range_margin of the range's ends and a stop in reach shifted by +-4
/// to +-20 deg (ramps of 4-32 poses), the best shift kept when its window is free and it
/// lowers that objective; then turnInPlaceAtStops(). The input path must be free; the output
/// is then free too.
/// @throws std::invalid_argument naming the option and value, or for fewer than two poses.
RefineResult refinePath(const std::vector<Pose2>& path, const tracking::TrackerConfig& config,
                        const maps::FootprintChecker& checker, const RefineOptions& options = {});

/// refinePath()'s last pass alone. Wheels parted by a rotation while driving pass the range's
/// end one side at a time, a stop each; a robot that turns in place at a stop, where it stands
/// anyway, and keeps that heading while it drives off can change every wheel's branch there.
/// At each stop of the reference in turn: poses inserted that turn the body in place by +-5 to
/// +-30 deg (at most spacing / r_c each), the heading held for 4 to 32 poses and blended back
/// to the path's over as many; the best of these is kept when its window is free for `checker`
/// (posesFree at options.step) and the objective of the whole path's reference drops, timed
/// as the tracker follows it (the drift flips included). Deterministic
/// (no random moves); options.seed is not used. The last min(20, n / 5) poses stay as given.
/// @throws std::invalid_argument as refinePath().
RefineResult turnInPlaceAtStops(const std::vector<Pose2>& path, const tracking::TrackerConfig& config,
                                const maps::FootprintChecker& checker, const RefineOptions& options = {});

}  // namespace fourws
