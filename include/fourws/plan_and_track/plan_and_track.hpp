#pragma once
/// @file plan_and_track.hpp
/// The plan-and-track library call: one robot on one map. Plan a collision-free path with
/// OMPL, time it into a reference the robot can drive, then either drive it in the simulator
/// (trajectory, wheel commands, metrics) or hand the caller a tracker for the real-robot loop.
/// No OMPL or Ipopt types here; outcomes are values, never printed.
///
/// @code
///   auto pt = fourws::PlanAndTrack::fromFiles("robots/paper.yaml", "maps/warehouse.yaml");
///   fourws::PlanAndTrackRequest rq;
///   rq.plan.start = {4.0, 3.35, 0.0};
///   rq.plan.goal = {20.0, 10.95, fourws::kPi};
///   fourws::PlanAndTrackResult r = pt.planAndSimulate(rq);   // plan, time, simulate
///   if (r.ok()) std::printf("%.3f m RMS\n", r.run.metrics.rms_cross_track);
///
///   // The real-robot loop instead of the simulator:
///   fourws::planning::PlanResult plan = pt.plan(rq.plan);
///   fourws::ReferenceResult ref = pt.reference(plan.path);
///   if (!ref.ok()) return;                 // ref.message says why
///   auto tracker = pt.tracker(*ref.reference);
///   fourws::tracking::TrackerInput in;     // fill from the robot's sensors every period
///   fourws::tracking::TrackerOutput out;
///   tracker->step(in, out);                // send out.commands.delta / .V to the wheels
/// @endcode

#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "fourws/maps/footprint_checker.hpp"
#include "fourws/maps/occupancy_grid.hpp"
#include "fourws/planning/path_planner.hpp"
#include "fourws/config/robot_config.hpp"
#include "fourws/config/robot_plant.hpp"
#include "fourws/sim/sensors.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/tracking/reference_trajectory.hpp"
#include "fourws/tracking/tracker.hpp"

namespace fourws {

/// One plan-and-track job: the planning problem and planner options, the tracker, the
/// simulation.
struct PlanAndTrackRequest {
  planning::PlanRequest plan{};  ///< start, goal, planner, budget, seed
  tracking::TrackerKind tracker = tracking::TrackerKind::Ipopt;
  /// The plant the robot is simulated on (the physical one by default) and what the tracker
  /// measures of it (sim/sensors.hpp).
  config::PlantKind plant = config::PlantKind::Mujoco;
  sim::SensorOptions sensors = sim::SensorOptions::defaults();
  /// The actuator model is the robot's unless `actuators` is set.
  std::optional<sim::ActuatorModel> actuators{};
  std::uint64_t sim_seed = 0;  ///< seeds the actuators' and the sensors' noise
  /// Give up tracking after this long (s); 0: twice the reference's duration + 10 s.
  double time_limit = 0.0;
  /// The tracking run's progress in [0, 1] (eval::RunOptions::on_progress); may be empty.
  std::function<void(double)> on_progress{};
};

enum class PlanAndTrackStatus {
  Ok,                  ///< planned, and the tracker drove the robot to the path's end
  PlanningFailed,      ///< no exact path (see plan.status and message)
  ReferenceFailed,     ///< the path could not be timed for this robot (see message)
  TrackingUnfinished,  ///< the run ended (time limit, or the tracker gave up) away from the end
  Cancelled,           ///< the caller's stop token ended the job (see message for the stage)
};

/// "ok", "planning_failed", "reference_failed", "tracking_unfinished", "cancelled".
const char* toString(PlanAndTrackStatus status);

struct PlanAndTrackResult {
  PlanAndTrackStatus status = PlanAndTrackStatus::PlanningFailed;
  std::string message;
  planning::PlanResult plan;
  std::optional<tracking::ReferenceTrajectory> reference;
  eval::TrackingRun run;   ///< samples (trajectory, commands) and metrics
  std::string tracker_name;
  bool ok() const { return status == PlanAndTrackStatus::Ok; }
};

/// A path timed for the robot, or why it cannot be.
struct ReferenceResult {
  std::optional<tracking::ReferenceTrajectory> reference;  ///< empty when it cannot be timed
  std::string message;  ///< why not (too few distinct poses, non-finite values, ...)
  bool ok() const { return reference.has_value(); }
};

/// Of plan.path and plan.planner_path (the planner's own headings, when the plan chose new
/// ones) the one whose timed reference for `config` arrives sooner becomes plan.path
/// (plan.heading "free" when that is the planner's, and plan.message then ends with "; kept
/// the planner's headings (reference A s, with the MODE headings B s)"); the length follows,
/// and the clearance when `body` (the body checker) is given. Unchanged without a planner_path,
/// and unless plan.heading is "auto": a tangent or fixed heading asked for is kept.
void keepFasterHeadings(planning::PlanResult& plan, const tracking::TrackerConfig& config,
                        const maps::FootprintChecker* body = nullptr);

/// How `fourws plan`, the demo and PlanAndTrack::plan plan for a robot. With heading Auto
/// (omnidirectional): `planner` plans the positions within the first 1 - refine_share of the
/// budget and its heading search may use the rest (PlanRequest::heading_time),
/// keepFasterHeadings() picks its profile or the planner's headings, and refinePath()
/// (path_refinement.hpp) improves that one (both, each for half the time, the sooner
/// reference kept, when the other arrives within 1.25 times the kept one's time; the message
/// then says so when the other won) against the timed reference for `config` until the
/// budget ends (or 3000 timed references: then the same path for a seed
/// and a deterministic planner; with PlanRequest::work, by its refine_evaluations, and the
/// held plan below without its tenth of the budget), every change re-checked with planner.planningChecker();
/// PlanResult::refine_time says how long. Before the refinement it also plans with heading
/// Fixed (held_fallback false, at most a tenth of the budget: the body held at the start's
/// heading), and that plan
/// is the result when its reference arrives sooner than the refined one's, with no more
/// re-steering stops (PlanResult::planner
/// "HeldHeading", heading "auto", the message says so). Other modes: plan() and
/// keepFasterHeadings() only.
/// @throws std::invalid_argument for a malformed request or refine_share outside [0, 0.9].
planning::PlanResult planForRobot(const planning::PathPlanner& planner, const planning::PlanRequest& request,
                                  const tracking::TrackerConfig& config, std::stop_token cancel = {},
                                  double refine_share = 0.5);

class PlanAndTrack {
 public:
  /// @throws std::invalid_argument from robot.validate().
  PlanAndTrack(RobotConfig robot, maps::OccupancyGrid map, maps::CollisionOptions collision = {});

  /// Loads both files. @throws std::invalid_argument naming the file and what is wrong.
  static PlanAndTrack fromFiles(const std::string& robot_yaml, const std::string& map_yaml,
                                maps::CollisionOptions collision = {});

  const RobotConfig& robot() const { return robot_; }
  const maps::OccupancyGrid& map() const { return *map_; }
  const planning::PathPlanner& planner() const { return *planner_; }

  /// Plans request.start -> request.goal for the robot's footprint, the headings for its
  /// wheels (PlanRequest::heading; with auto, planForRobot()). Requesting a stop through
  /// `cancel` ends planning promptly with PlanStatus::Cancelled.
  /// @throws std::invalid_argument only for a malformed request (PathPlanner::plan).
  planning::PlanResult plan(const planning::PlanRequest& request,
                            std::stop_token cancel = {}) const;

  /// The timed reference of a path for this robot (the time-optimal bound under its limits),
  /// or the reason it cannot be timed. Never throws for a bad path.
  ReferenceResult reference(const std::vector<Pose2>& path) const;

  /// A tracker for the real-robot loop (or any loop the caller runs).
  std::unique_ptr<tracking::Tracker> tracker(
      const tracking::ReferenceTrajectory& reference,
      tracking::TrackerKind kind = tracking::TrackerKind::Ipopt) const;

  /// Plans, times and drives the path on request.plant (config::makePlant), the tracker seeing
  /// it through request.sensors; `cancel` stops planning (and the job before tracking starts). Never throws for runtime outcomes;
  /// @throws std::invalid_argument for a malformed request.
  PlanAndTrackResult planAndSimulate(const PlanAndTrackRequest& request,
                                     std::stop_token cancel = {}) const;

 private:
  RobotConfig robot_;
  std::shared_ptr<const maps::OccupancyGrid> map_;
  std::shared_ptr<const planning::PathPlanner> planner_;
};

}  // namespace fourws
