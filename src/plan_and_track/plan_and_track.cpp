#include "fourws/plan_and_track/plan_and_track.hpp"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <optional>
#include <sstream>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "fourws/maps/map_loader.hpp"
#include "fourws/plan_and_track/path_refinement.hpp"

namespace fourws {

const char* toString(PlanAndTrackStatus status) {
  switch (status) {
    case PlanAndTrackStatus::Ok: return "ok";
    case PlanAndTrackStatus::PlanningFailed: return "planning_failed";
    case PlanAndTrackStatus::ReferenceFailed: return "reference_failed";
    case PlanAndTrackStatus::TrackingUnfinished: return "tracking_unfinished";
    case PlanAndTrackStatus::Cancelled: return "cancelled";
  }
  return "unknown";
}

namespace {

// The duration of the path's timed reference and its re-steering stops (legs after the first);
// +inf and 0 when it cannot be timed.
struct Timing {
  double seconds = std::numeric_limits<double>::infinity();
  std::size_t stops = 0;
};

Timing timing(const std::vector<Pose2>& path, const tracking::TrackerConfig& config) {
  if (path.size() < 2) return {};
  try {
    const auto ref = tracking::ReferenceTrajectory::fromPath(path, config);
    return {ref.duration(), ref.legs().empty() ? 0 : ref.legs().size() - 1};
  } catch (const std::invalid_argument&) {
    return {};
  }
}

// planForRobot refines both headings when the other arrives within this factor of the kept.
constexpr double kBothStarts = 1.25;

double referenceSeconds(const std::vector<Pose2>& path, const tracking::TrackerConfig& config) {
  return timing(path, config).seconds;
}

}  // namespace

void keepFasterHeadings(planning::PlanResult& plan, const tracking::TrackerConfig& config,
                        const maps::FootprintChecker* body) {
  // Tangent and fixed are the caller's constraint (a camera facing ahead, a crab-only body):
  // only auto's choice is open to the planner's headings.
  if (plan.planner_path.empty() || plan.path.empty() || plan.heading != planning::toString(planning::HeadingMode::Auto)) return;
  const double chosen = referenceSeconds(plan.path, config), planner = referenceSeconds(plan.planner_path, config);
  if (planner < chosen) {
    std::swap(plan.path, plan.planner_path);
    std::ostringstream os;
    os << std::fixed << std::setprecision(2) << "; kept the planner's headings (reference " << planner
       << " s, with the " << plan.heading << " headings " << chosen << " s)";
    plan.message += os.str();
    plan.heading = planning::toString(planning::HeadingMode::Free);
    plan.corners_smoothed = false;
    double length = 0.0;
    for (std::size_t k = 1; k < plan.path.size(); ++k)
      length += std::hypot(plan.path[k].x - plan.path[k - 1].x, plan.path[k].y - plan.path[k - 1].y);
    plan.length = length;
    if (body && std::isfinite(plan.min_clearance)) {
      double c = std::numeric_limits<double>::infinity();
      for (const Pose2& p : plan.path) c = std::min(c, body->clearance(p));
      plan.min_clearance = c;
    }
  }
}

planning::PlanResult planForRobot(const planning::PathPlanner& planner, const planning::PlanRequest& request,
                                  const tracking::TrackerConfig& config, std::stop_token cancel,
                                  double refine_share) {
  if (!(refine_share >= 0.0 && refine_share <= 0.9)) {
    std::ostringstream os;
    os << "refine_share = " << refine_share << ": must be within [0, 0.9]";
    throw std::invalid_argument(os.str());
  }
  const bool refine = request.heading == planning::HeadingMode::Auto &&
                      request.motion == planning::MotionModel::Omnidirectional && refine_share > 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  // The heading search plans for the reference's rules of this robot (junction stops, flips).
  planning::PlanRequest for_config = request;
  for_config.flip_hysteresis = config.flip_hysteresis;
  for_config.resteer_angle = config.resteer_angle;
  planning::PlanRequest rq = for_config;
  // The planner plans for the first 1 - refine_share of the budget; the heading search may
  // use the rest, and the refinement gets what the search leaves (the search matters more:
  // without its profile the planner's headings keep their flips).
  if (refine) rq.heading_time = refine_share * request.time_budget;
  planning::PlanResult r = planner.plan(rq, cancel);
  const bool search_rounded = r.corners_smoothed;  // the search's profile's, before any swap
  keepFasterHeadings(r, config, &planner.checker());
  if (!refine || !r.solved() || r.path.size() < 3 || cancel.stop_requested()) return r;
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  // Heading fixed's own plan (the body held at the start's heading; its search takes tens of
  // ms) is made now and kept at the end instead of the refined plan when its reference arrives
  // sooner with no more re-steering stops: where the start's heading suits the whole way (the
  // yard, start and goal at 45 deg) it has no flip at all. Judged after the refinement, which shortens the plan's reference
  // more than the held path's (maze_corners: judged before it, 3 of 6 seeds arrived 14-16 s
  // later).
  std::optional<planning::PlanResult> held;
  double held_time = 0.0;
  {
    planning::PlanRequest hq = for_config;
    hq.heading = planning::HeadingMode::Fixed;
    hq.held_fallback = false;  // the planner's positions were planned above already
    hq.heading_time.reset();
    // Counted work: the held plan's grid search runs to its end, the budget left its guard.
    hq.time_budget = request.work ? request.time_budget - elapsed()
                                  : std::min(0.1 * request.time_budget, request.time_budget - elapsed());
    if (hq.time_budget > 0.0) {
      held = planner.plan(hq, cancel);
      held_time = held->total_time;
      if (cancel.stop_requested()) return r;
      if (!held->solved() || held->path.size() < 3) held.reset();
    }
  }
  const double left = request.time_budget - elapsed();
  if (left > 0.0) {
    RefineOptions ro;
    ro.time_limit = left;
    // On short paths the cap ends it first: the same path for a seed. Counted work: its count.
    ro.max_evaluations = request.work ? request.work->refine_evaluations : 3000;
    ro.seed = request.seed;
    ro.step = planner.motionStep();
    ro.spacing = request.interpolation_spacing;
    ro.cancel = cancel;
    const double t_refine = elapsed();
    // Where the other headings (the planner's, or the search's when keepFasterHeadings kept
    // the planner's) arrive within kBothStarts of the kept ones, both are refined, each for
    // half the time, and the better kept: the refinement's local moves rarely change a
    // profile's structure, and the slower start can hold the better one (the warehouse: the
    // search turns in place at the cross aisle's corner, the planner's headings turn the
    // body while driving and flip once; on the same positions, seeds 1-6, 700 timed
    // references in all: 176.4 s, against 180.0 s refining the search's profile alone;
    // docs/planning.md, ninth pass).
    const Timing kept = timing(r.path, config), other = timing(r.planner_path, config);
    const bool both = std::isfinite(kept.seconds) && other.seconds <= kBothStarts * kept.seconds;
    const int evaluations = ro.max_evaluations;
    if (both) {
      if (!request.work) ro.time_limit = 0.5 * left;
      ro.max_evaluations = evaluations / 2;
    }
    RefineResult rr;
    if (ro.max_evaluations > 0)
      rr = refinePath(r.path, config, planner.planningChecker(), ro);
    else
      rr.path = r.path;  // no evaluations to spend on this start: kept as it is
    r.refine_evaluations = rr.evaluations;
    if (both && !cancel.stop_requested()) {
      ro.time_limit = request.time_budget - elapsed();
      ro.max_evaluations = evaluations - evaluations / 2;
      RefineResult alt = ro.time_limit > 0.0 && ro.max_evaluations > 0
                             ? refinePath(r.planner_path, config, planner.planningChecker(), ro)
                             : RefineResult{};
      r.refine_evaluations += alt.evaluations;
      // Judged as keepFasterHeadings judges: the sooner reference.
      if (!alt.path.empty() && timing(alt.path, config).seconds < timing(rr.path, config).seconds) {
        const bool to_search = r.heading == planning::toString(planning::HeadingMode::Free);
        std::swap(r.path, r.planner_path);
        r.corners_smoothed = to_search && search_rounded;
        r.message += to_search ? "; refined from the heading search's profile too, and kept that"
                               : "; refined from the planner's headings too, and kept that";
        rr = std::move(alt);
        rr.changed = true;  // the path is now the other start's, refined or not
      }
    }
    r.refine_time = elapsed() - t_refine;
    if (rr.changed) {
      r.path = std::move(rr.path);
      r.heading = planning::toString(planning::HeadingMode::Auto);
      double length = 0.0;
      for (std::size_t k = 1; k < r.path.size(); ++k)
        length += std::hypot(r.path[k].x - r.path[k - 1].x, r.path[k].y - r.path[k - 1].y);
      r.length = length;
      if (std::isfinite(r.min_clearance)) {
        double c = std::numeric_limits<double>::infinity();
        for (const Pose2& p : r.path) c = std::min(c, planner.checker().clearance(p));
        r.min_clearance = c;
      }
    }
  }
  r.total_time += held_time + r.refine_time;
  // The held plan and the refinement also stop at the guard, checked as time since t0.
  r.repeatable = r.repeatable && elapsed() < request.time_budget;
  if (held && !cancel.stop_requested()) {
    // Sooner and with no more re-steering stops: on the maze, held along the walls, it arrived
    // sooner with 10 stops and 34 wheel flips against the plan's 6-7 stops and 12-20 flips.
    const Timing h = timing(held->path, config), p = timing(r.path, config);
    if (h.seconds < p.seconds && h.stops <= p.stops) {
      std::ostringstream os;
      os << std::fixed << std::setprecision(2) << r.message << "; held at the start's heading instead (reference "
         << h.seconds << " s, " << h.stops << " re-steering stops; the plan's " << p.seconds << " s, " << p.stops
         << ")";
      held->message = os.str();
      held->heading = planning::toString(planning::HeadingMode::Auto);
      held->total_time = r.total_time;
      held->refine_time = r.refine_time;
      held->planner_polls = r.planner_polls;  // the work of the whole call
      held->refine_evaluations = r.refine_evaluations;
      held->repeatable = r.repeatable;
      r = std::move(*held);
    }
  }
  return r;
}

PlanAndTrack::PlanAndTrack(RobotConfig robot, maps::OccupancyGrid map,
                           maps::CollisionOptions collision)
    : robot_(std::move(robot)),
      map_(std::make_shared<const maps::OccupancyGrid>(std::move(map))) {
  robot_.validate();
  planner_ = std::make_shared<const planning::PathPlanner>(*map_, robot_.footprint, collision);
}

PlanAndTrack PlanAndTrack::fromFiles(const std::string& robot_yaml, const std::string& map_yaml,
                                     maps::CollisionOptions collision) {
  return PlanAndTrack(loadRobotConfig(robot_yaml), maps::loadMap(map_yaml), collision);
}

planning::PlanResult PlanAndTrack::plan(const planning::PlanRequest& request,
                                        std::stop_token cancel) const {
  planning::PlanRequest rq = request;  // headings are chosen for this robot's wheels
  rq.geometry = robot_.geometry;
  rq.limits = robot_.limits;
  return planForRobot(*planner_, rq, robot_.trackerConfig(), std::move(cancel));
}

ReferenceResult PlanAndTrack::reference(const std::vector<Pose2>& path) const {
  ReferenceResult r;
  try {
    r.reference = tracking::ReferenceTrajectory::fromPath(path, robot_.trackerConfig());
  } catch (const std::invalid_argument& e) {
    r.message = e.what();
  }
  return r;
}

std::unique_ptr<tracking::Tracker> PlanAndTrack::tracker(
    const tracking::ReferenceTrajectory& reference, tracking::TrackerKind kind) const {
  return tracking::makeTracker(kind, robot_.trackerConfig(), reference);
}

PlanAndTrackResult PlanAndTrack::planAndSimulate(const PlanAndTrackRequest& request,
                                                 std::stop_token cancel) const {
  PlanAndTrackResult result;
  result.plan = plan(request.plan, cancel);
  if (result.plan.status == planning::PlanStatus::Cancelled || cancel.stop_requested()) {
    result.status = PlanAndTrackStatus::Cancelled;
    result.message = "cancelled while planning";
    return result;
  }
  if (!result.plan.solved()) {
    result.status = PlanAndTrackStatus::PlanningFailed;
    result.message = std::string("planning: ") + planning::toString(result.plan.status) +
                     (result.plan.message.empty() ? "" : ": " + result.plan.message);
    return result;
  }
  ReferenceResult ref = reference(result.plan.path);
  if (!ref.ok()) {
    result.status = PlanAndTrackStatus::ReferenceFailed;
    result.message = "reference: " + ref.message;
    return result;
  }
  result.reference = std::move(ref.reference);
  auto trk = tracker(*result.reference, request.tracker);
  result.tracker_name = trk->name();
  eval::RunOptions opt;
  opt.actuators = request.actuators.value_or(robot_.actuators());
  opt.seed = request.sim_seed;
  opt.sensors = request.sensors;
  opt.time_limit = request.time_limit;
  opt.on_progress = request.on_progress;
  const std::unique_ptr<sim::Plant> plant =
      config::makePlant(request.plant, robot_, opt.actuators, request.sim_seed);
  result.run = eval::runTracking(*trk, *result.reference, robot_.trackerConfig(), *plant, opt);
  if (result.run.metrics.finished) {
    result.status = PlanAndTrackStatus::Ok;
  } else {
    result.status = PlanAndTrackStatus::TrackingUnfinished;
    result.message = result.run.metrics.tracker_finished
                         ? "tracking: the tracker gave up away from the end of the path"
                         : "tracking: the time limit ended the run before the end of the path";
  }
  return result;
}

}  // namespace fourws
