#include "fourws/planning/path_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <limits>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include "fourws/angles.hpp"
#include "fixed_heading_path.hpp"
#include "fourws/planning/corner_smoothing.hpp"
#include "ompl_setup.hpp"

namespace fourws::planning {
namespace {
// Heading search time per output pose on long paths: the maze's 1750 poses took 0.5-0.6 s of
// CPU (fourws-motion-breakdown maze_corners --planner RRTConnect --direct), plus a margin.
constexpr double kHeadingSecondsPerPose = 4e-4;

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void requireFinitePose(const Pose2& p, const char* what) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) {
    std::ostringstream os;
    os << what << " = (" << p.x << ", " << p.y << ", " << p.yaw << "): must be finite";
    throw std::invalid_argument(os.str());
  }
}

void validate(const PlanRequest& r) {
  requireFinitePose(r.start, "start");
  requireFinitePose(r.goal, "goal");
  std::ostringstream os;
  if (!std::isfinite(r.time_budget) || !(r.time_budget > 0.0)) {
    os << "time_budget = " << r.time_budget << ": must be finite and > 0 (s)";
  } else if (r.seed == 0) {
    os << "seed = 0: must be >= 1 (OMPL cannot be seeded with 0)";
  } else if (r.motion == MotionModel::ReedsShepp &&
             (!std::isfinite(r.min_turning_radius) || !(r.min_turning_radius > 0.0))) {
    os << "min_turning_radius = " << r.min_turning_radius << ": must be finite and > 0 for Reeds-Shepp";
  } else if (!std::isfinite(r.clearance_weight) || r.clearance_weight < 0.0) {
    os << "clearance_weight = " << r.clearance_weight << ": must be finite and >= 0";
  } else if (!std::isfinite(r.range) || r.range < 0.0) {
    os << "range = " << r.range << ": must be finite and >= 0 (m; 0 = OMPL's default)";
  } else if (!std::isfinite(r.interpolation_spacing) || !(r.interpolation_spacing > 0.0)) {
    os << "interpolation_spacing = " << r.interpolation_spacing << ": must be finite and > 0 (m)";
  } else if (r.heading_time && !(std::isfinite(*r.heading_time) && *r.heading_time >= 0.0 && *r.heading_time < r.time_budget)) {
    os << "heading_time = " << *r.heading_time << ": must be finite, >= 0 and < time_budget = " << r.time_budget << " (s)";
  } else if (!std::isfinite(r.flip_hysteresis) || r.flip_hysteresis < 0.0) {
    os << "flip_hysteresis = " << r.flip_hysteresis << ": must be finite and >= 0 (rad)";
  } else if (!(r.resteer_angle > 0.0)) {
    os << "resteer_angle = " << r.resteer_angle << ": must be > 0 (rad; +inf: no junction cost)";
  } else if (r.work && r.work->planner_polls < 1) {
    os << "work.planner_polls = " << r.work->planner_polls << ": must be >= 1";
  } else if (r.work && r.work->refine_evaluations < 0) {
    os << "work.refine_evaluations = " << r.work->refine_evaluations << ": must be >= 0";
  }
  if (!os.str().empty()) throw std::invalid_argument(os.str());
}

std::string poseText(const Pose2& p) {
  std::ostringstream os;
  os << "(" << p.x << ", " << p.y << ", " << p.yaw << ")";
  return os.str();
}

// Why a pose is unusable, or "" when it is fine for both checkers.
std::string poseProblem(const maps::FootprintChecker& body, const maps::FootprintChecker& planning,
                        const Pose2& p, double inflation) {
  const double x0 = body.origin().x(), y0 = body.origin().y();
  const double x1 = x0 + body.width() * body.resolution(), y1 = y0 + body.height() * body.resolution();
  std::ostringstream os;
  if (!(p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1)) {
    os << "is off the map (map spans x " << x0 << ".." << x1 << ", y " << y0 << ".." << y1 << ")";
    return os.str();
  }
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  const double a = body.footprint().halfLength(), b = body.footprint().halfWidth();
  const double ex = std::abs(c) * a + std::abs(s) * b, ey = std::abs(s) * a + std::abs(c) * b;
  if (p.x - ex <= x0 || p.x + ex >= x1 || p.y - ey <= y0 || p.y + ey >= y1) {
    return "puts the footprint over the map edge";
  }
  if (!body.isFree(p)) return "puts the footprint on an occupied (or unknown) cell";
  if (!planning.isFree(p)) {
    os << "is closer to an obstacle than the motion-check inflation of " << inflation << " m";
    return os.str();
  }
  return "";
}

// The planned positions with rounded corners (or, failing that, as planned) and new headings
// (chooseHeadings); false with the reason when no free profile is found.
bool applyHeadings(const PlanRequest& rq, const maps::FootprintChecker& planning, double step, double time_limit,
                   PlanResult& result, std::string& why) {
  const Clock::time_point t0 = Clock::now();
  std::vector<Eigen::Vector2d> poly;
  for (const Pose2& p : result.waypoints) poly.emplace_back(p.x, p.y);
  HeadingProblem hp;
  hp.start_yaw = rq.start.yaw;
  hp.goal_yaw = rq.goal.yaw;
  hp.mode = rq.heading;
  hp.geometry = rq.geometry;
  hp.limits = rq.limits;
  hp.flip_hysteresis = rq.flip_hysteresis;
  hp.resteer_angle = rq.resteer_angle;
  hp.spacing = rq.interpolation_spacing;
  CornerSmoothingOptions corners;
  corners.spacing = rq.interpolation_spacing;
  // The arc at which the steering rate lets the robot pass a corner at v_max.
  corners.wide_radius = rq.limits.v_max / rq.limits.steer_rate_max;
  if (rq.heading == HeadingMode::Fixed) corners.held_heading = rq.start.yaw;
  const auto use = [&](HeadingProfile& profile, bool round) {
    result.planner_path = std::move(result.path);
    result.path = std::move(profile.poses);
    result.heading = toString(rq.heading);
    result.corners_smoothed = round;
  };
  if (rq.smooth_corners) {
    // Where the headings cannot follow the arcs, halve them and try again; at most 3 tries.
    std::vector<double> caps;
    for (int attempt = 0; attempt < 3 && secondsSince(t0) < time_limit; ++attempt) {
      const RoundedPath rp = roundCorners(poly, planning, corners, caps);
      hp.positions = rp.points;
      hp.time_limit = time_limit - secondsSince(t0);
      if (!(hp.time_limit > 0.0)) break;
      HeadingProfile profile = chooseHeadings(hp, planning, step);
      bool any_arc = false;
      for (double r : rp.radius) any_arc = any_arc || r > 0.0;
      if (profile.ok) {
        use(profile, any_arc);
        return true;
      }
      why = profile.message;
      if (!any_arc || profile.failed_at >= rp.points.size()) break;
      if (caps.empty()) caps = rp.radius;
      // Halve the arcs within 3 m of k, or every arc when the search died at its first step
      // (the ways from the start and to the goal part somewhere unknown).
      bool shrunk = false;
      const bool everywhere = profile.failed_at <= 1;
      for (std::size_t k = 0; k < rp.points.size(); ++k) {
        const int c = rp.corner[k];
        if (c < 0 || rp.radius[static_cast<std::size_t>(c)] <= 0.0) continue;
        const double gap = (rp.points[k] - rp.points[std::min(profile.failed_at, rp.points.size() - 1)]).norm();
        if ((everywhere || gap < 3.0) && caps[static_cast<std::size_t>(c)] >= rp.radius[static_cast<std::size_t>(c)]) {
          caps[static_cast<std::size_t>(c)] = 0.5 * rp.radius[static_cast<std::size_t>(c)];
          shrunk = true;
        }
      }
      if (!shrunk) break;
    }
  }
  corners.max_radius = 0.5 * corners.min_radius;  // no arcs: the corners as planned
  hp.positions = smoothCorners(poly, planning, corners);
  hp.time_limit = time_limit - secondsSince(t0);
  if (!(hp.time_limit > 0.0)) {
    why = "heading search: time limit";
    return false;
  }
  HeadingProfile profile = chooseHeadings(hp, planning, step);
  if (profile.ok) {
    use(profile, false);
    return true;
  }
  why = profile.message;
  return false;
}

}  // namespace

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Exact: return "exact";
    case PlanStatus::Approximate: return "approximate";
    case PlanStatus::NoPath: return "no_path";
    case PlanStatus::InvalidStart: return "invalid_start";
    case PlanStatus::InvalidGoal: return "invalid_goal";
    case PlanStatus::Failed: return "failed";
    case PlanStatus::Cancelled: return "cancelled";
  }
  return "failed";
}

PathPlanner::PathPlanner(const maps::OccupancyGrid& grid, const maps::Footprint& footprint,
                         maps::CollisionOptions options)
    : checker_(std::make_shared<maps::FootprintChecker>(grid, footprint, options)),
      planning_checker_(std::make_shared<maps::FootprintChecker>(*checker_, footprint.inflated(0.5 * grid.resolution()))),
      resolution_(grid.resolution()) {}

PlanResult PathPlanner::plan(const PlanRequest& original, std::stop_token cancel) const {
  validate(original);
  // OMPL's SO(2) bounds are [-pi, pi]: a yaw outside (e.g. 3.1416) would be an unreachable goal.
  PlanRequest request = original;
  request.start.yaw = wrapToPi(request.start.yaw);
  request.goal.yaw = wrapToPi(request.goal.yaw);
  const Clock::time_point t_start = Clock::now();
  PlanResult result;
  result.planner = toString(request.planner);
  std::string held_failure;  // heading fixed: why the held-heading positions did not do
  const auto finish = [&](PlanStatus st, std::string msg) {
    if (!held_failure.empty() && st != PlanStatus::Exact && st != PlanStatus::Approximate && st != PlanStatus::Cancelled)
      msg = "held-heading search: " + held_failure + "; the planner: " + msg;
    result.status = st;
    result.message = std::move(msg);
    result.total_time = secondsSince(t_start);
    // Every stage checks the guard as time since t_start >= time_budget: none tripped it when
    // the call ended before that. PRM* grows its roadmap in a second thread while the first
    // looks for a solution: its polls interleave as the threads run, so its counts do not repeat.
    result.repeatable = request.work.has_value() && result.total_time < request.time_budget &&
                        request.planner != PlannerType::PRMstar;
    return result;
  };
  const auto cancelled = [&] {
    result.path.clear();
    result.waypoints.clear();
    std::ostringstream os;
    os << "cancelled by the caller after " << secondsSince(t_start) << " s";
    return finish(PlanStatus::Cancelled, os.str());
  };
  const std::string start_problem = poseProblem(*checker_, *planning_checker_, request.start, motionInflation());
  if (!start_problem.empty()) return finish(PlanStatus::InvalidStart, "start " + poseText(request.start) + " " + start_problem);
  const std::string goal_problem = poseProblem(*checker_, *planning_checker_, request.goal, motionInflation());
  if (!goal_problem.empty()) return finish(PlanStatus::InvalidGoal, "goal " + poseText(request.goal) + " " + goal_problem);

  const auto measure = [&] {
    result.length = detail::translationLength(result.path);
    if (request.compute_clearance) {
      double c = std::numeric_limits<double>::infinity();
      for (const Pose2& p : result.path) c = std::min(c, checker_->clearance(p));
      result.min_clearance = c;
    }
  };

  // Heading fixed: every path the mode can take lies in the start heading's slice of the
  // configuration space, so the positions are searched there (fixedHeadingWaypoints). The SE(2)
  // planner's positions, planned for any heading, seldom fit one (maze, warehouse and yard all
  // failed so). Where the grid search finds no way (a gap its cells do not resolve), or the
  // headings do not fit its positions, the planner runs as before.
  if (request.heading == HeadingMode::Fixed && request.motion == MotionModel::Omnidirectional) {
    const Clock::time_point t_held = Clock::now();
    const std::function<bool()> stop = [&] {
      return cancel.stop_requested() || secondsSince(t_start) >= request.time_budget;
    };
    // Like the planner's errors below, an error here (memory) is a result, not an escape: it
    // becomes the held search's failure, and the planner runs.
    try {
      const std::vector<Eigen::Vector2d> points =
          detail::fixedHeadingWaypoints(*planning_checker_, {request.start.x, request.start.y}, {request.goal.x, request.goal.y},
                                        request.start.yaw, motionStep(), detail::kMaxGuideCells, stop);
      if (cancel.stop_requested()) return cancelled();
      if (points.size() >= 2) {
        PlanResult held = result;
        held.planner = "HeldHeading";
        held.first_solution_time = held.solve_time = secondsSince(t_held);
        for (std::size_t i = 0; i < points.size(); ++i)
          held.waypoints.push_back({points[i].x(), points[i].y(), i + 1 < points.size() ? request.start.yaw : request.goal.yaw});
        const Clock::time_point t_heading = Clock::now();
        const double limit = std::max(0.01, request.time_budget - secondsSince(t_start));
        if (applyHeadings(request, *planning_checker_, motionStep(), limit, held, held_failure)) {
          held.heading_time = secondsSince(t_heading);
          held.planner_path.clear();  // no other headings to compare: the planner's are these
          result = std::move(held);
          measure();
          return finish(PlanStatus::Exact, "path found (positions by the held-heading grid search)");
        }
      } else {
        held_failure = stop() ? "the budget ended during it"
                              : "no way with the body held at the start's heading at the grid's resolution";
      }
    } catch (const std::exception& e) {
      held_failure = std::string("error: ") + e.what();
    }
    if (!request.held_fallback) return finish(PlanStatus::Failed, "no planner fallback (held_fallback false)");
  }

  detail::silenceOmplLog();
  try {
    // Outside the OMPL lock: deterministic, no OMPL state.
    const auto guide = detail::makeGuide(*planning_checker_, request.start, request.goal,
                                         planning_checker_->footprint().circumscribedRadius());
    std::lock_guard<std::mutex> lock(detail::omplMutex());
    ompl::RNG::setSeed(request.seed);  // before the planner and its samplers exist
    auto ss = detail::makeSetup(planning_checker_, motionStep(), request, guide);
    ss->setPlanner(detail::makePlanner(request.planner, ss->getSpaceInformation(), request.range, true));
    ss->setup();
    const ompl::base::ProblemDefinitionPtr pdef = ss->getProblemDefinition();

    // The whole call keeps to the budget: the planner stops `reserve` before its end, leaving
    // that for simplification (which runs at least one pass). Polled by the planner, the
    // condition also notes the first exact solution and honours the caller's cancel.
    const bool new_headings = request.motion == MotionModel::Omnidirectional && request.heading != HeadingMode::Free;
    const double heading_reserve =
        new_headings ? request.heading_time.value_or(std::min(0.1 * request.time_budget, 0.15)) : 0.0;
    const bool counted = request.work.has_value();
    // Counted work: the budget is the guard of every stage, and the heading stage's share is
    // not reserved.
    double budget = counted ? request.time_budget : request.time_budget - heading_reserve;
    const double reserve = request.simplify ? std::clamp(0.1 * budget, 0.01, 0.5) : 0.0;
    const Clock::time_point t_solve = Clock::now();
    const double t_setup = secondsSince(t_start);
    double plan_until = counted ? request.time_budget - t_setup : budget - reserve - t_setup;
    double& first = result.first_solution_time;
    // The heading search takes about kHeadingSecondsPerPose per output pose: once the first
    // exact path is known, the planner stops early enough to leave that much (at most 80 % of
    // the budget) when it is more than heading_reserve, but not before its first path nor
    // before half of its own time (the rest keeps shortening the path).
    bool sized = !new_headings || counted;
    const auto sizeHeadingStage = [&] {
      sized = true;
      const auto* path = pdef->getSolutionPath() ? pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>() : nullptr;
      if (!path) return;
      std::vector<Pose2> poses;
      for (std::size_t i = 0; i < path->getStateCount(); ++i) poses.push_back(detail::toPose(path->getState(i)));
      const double length = detail::translationLength(poses);
      const double need = std::min(0.8 * request.time_budget, kHeadingSecondsPerPose * length / request.interpolation_spacing);
      if (need > heading_reserve) {
        const double half = t_setup + 0.5 * plan_until;
        budget = std::max({request.time_budget - need, secondsSince(t_start), half + reserve});
        budget = std::min(budget, request.time_budget - heading_reserve);
        plan_until = std::max(0.0, budget - reserve - t_setup);
      }
    };
    // Anytime planners hand their path to the problem definition only when they stop: their
    // first solution shows in the intermediate-solution callback or the "best cost" progress
    // property instead.
    std::function<std::string()> best_cost;
    for (const auto& [name, fn] : ss->getPlanner()->getPlannerProgressProperties()) {
      if (name.rfind("best cost", 0) == 0) best_cost = fn;
    }
    pdef->setIntermediateSolutionCallback(
        [&](const ompl::base::Planner*, const std::vector<const ompl::base::State*>&, const ompl::base::Cost&) {
          if (std::isnan(first)) first = secondsSince(t_solve);
        });
    long& polls = result.planner_polls;
    const ompl::base::PlannerTerminationCondition ptc([&]() {
      ++polls;
      if (counted && polls > request.work->planner_polls) return true;
      const double t = secondsSince(t_solve);
      if (std::isnan(first)) {
        if (pdef->hasExactSolution() || (best_cost && std::isfinite(std::strtod(best_cost().c_str(), nullptr)))) first = t;
      }
      if (!sized && pdef->hasExactSolution()) sizeHeadingStage();
      return t >= plan_until || cancel.stop_requested();
    });
    const ompl::base::PlannerStatus status = ss->solve(ptc);
    result.solve_time = secondsSince(t_solve);
    if (cancel.stop_requested()) return cancelled();
    if (status == ompl::base::PlannerStatus::EXACT_SOLUTION && std::isnan(first)) first = result.solve_time;

    if (status != ompl::base::PlannerStatus::EXACT_SOLUTION && status != ompl::base::PlannerStatus::APPROXIMATE_SOLUTION) {
      std::ostringstream os;
      if (status == ompl::base::PlannerStatus::TIMEOUT || status == ompl::base::PlannerStatus::UNKNOWN) {
        os << "no path found by " << result.planner << " within ";
        if (counted && polls > request.work->planner_polls)
          os << request.work->planner_polls << " polls (work.planner_polls)";
        else
          os << request.time_budget << " s";
        return finish(PlanStatus::NoPath, os.str());
      }
      os << result.planner << " failed: " << status.asString();
      return finish(PlanStatus::Failed, os.str());
    }
    const bool exact = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
    result.goal_distance = exact ? 0.0 : pdef->getSolutionDifference();

    const Clock::time_point t_simplify = Clock::now();
    ompl::geometric::PathGeometric raw = ss->getSolutionPath();
    ompl::geometric::PathGeometric path = raw;
    if (request.simplify) {
      ompl::geometric::PathSimplifier simplifier(ss->getSpaceInformation(), pdef->getGoal());
      const ompl::base::PlannerTerminationCondition until_budget(
          [&]() { return secondsSince(t_start) >= budget || cancel.stop_requested(); });
      if (isAnytime(request.planner) && !request.stop_at_first_solution) {
        // Chunked shortcutting first: OMPL's pass alone overran the budget on long raw paths.
        detail::shorten(simplifier, path, until_budget);
      } else {
        simplifier.simplify(path, until_budget);
      }
      if (cancel.stop_requested()) return cancelled();
      // Re-validate every segment of the shortcut and smoothed path; keep it only if it passes.
      result.simplified = detail::pathValid(path);
      if (!result.simplified) path = raw;
    }
    if (!detail::pathValid(path)) {
      return finish(PlanStatus::Failed, "the planner's path failed re-validation (not used)");
    }
    const double rc = checker_->footprint().circumscribedRadius();
    const double rho = request.motion == MotionModel::ReedsShepp ? request.min_turning_radius : 0.0;
    result.path = detail::interpolate(path, request.interpolation_spacing, rc, rho);
    for (std::size_t i = 0; i < path.getStateCount(); ++i) result.waypoints.push_back(detail::toPose(path.getState(i)));
    result.simplify_time = secondsSince(t_simplify);
    result.heading = toString(HeadingMode::Free);
    std::string note;
    if (new_headings && exact) {
      const Clock::time_point t_heading = Clock::now();
      std::string why;
      // The heading stage ends by the budget (the planner left it heading_reserve).
      const double limit = std::max(0.01, request.time_budget - secondsSince(t_start));
      if (!applyHeadings(request, *planning_checker_, motionStep(), limit, result, why)) {
        if (request.heading != HeadingMode::Auto) {
          result.path.clear();
          result.heading_time = secondsSince(t_heading);
          return finish(PlanStatus::Failed, why);
        }
        note = "; heading auto fell back to the planner's headings: " + why;
      }
      result.heading_time = secondsSince(t_heading);
    }
    measure();
    if (exact) return finish(PlanStatus::Exact, "path found" + note);
    std::ostringstream os;
    os << "approximate path only: it ends " << result.goal_distance << " (state-space distance) from the goal";
    return finish(PlanStatus::Approximate, os.str());
  } catch (const ompl::Exception& e) {
    result.path.clear();
    return finish(PlanStatus::Failed, std::string("OMPL error: ") + e.what());
  } catch (const std::exception& e) {
    result.path.clear();
    return finish(PlanStatus::Failed, std::string("planning error: ") + e.what());
  }
}

}  // namespace fourws::planning
