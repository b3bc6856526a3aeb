#include "ompl_setup.hpp"

#include "grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

#include "fourws/angles.hpp"

namespace fourws::planning::detail {
namespace {

class DiscardHandler : public ompl::msg::OutputHandler {
 public:
  void log(const std::string&, ompl::msg::LogLevel, const char*, int) override {}
};

// Cost of a state: 1 / (clearance + 0.1 m), integrated along the path.
class ClearanceCost : public ob::StateCostIntegralObjective {
 public:
  explicit ClearanceCost(const ob::SpaceInformationPtr& si) : ob::StateCostIntegralObjective(si, true) {}
  ob::Cost stateCost(const ob::State* s) const override {
    return ob::Cost(1.0 / (si_->getStateValidityChecker()->clearance(s) + 0.1));
  }
};

// Informed sampling for path length that works on SE(2) and never loops unboundedly.
// OMPL 1.5.2's direct sampler (PathLengthDirectInfSampler) alone made BIT* time out on SE(2)
// whenever start and goal headings differed much (measured on the yard map: 4 of 6 start/goal
// yaw pairs unsolved in 1 s, with k-NN or r-disc, with or without pruning); OMPL's pure
// rejection sampler fixes BIT* but loops forever in AIT* once the informed set is tiny (AIT*
// asks for unlimited tries). This one samples uniformly while there is no solution, then tries
// 64 rejection samples against the objective's admissible heuristic, and only then falls back to
// the direct sampler.
class BoundedInformedSampler : public ob::InformedSampler {
 public:
  BoundedInformedSampler(const ob::ProblemDefinitionPtr& pdef, unsigned int max_calls)
      : ob::InformedSampler(pdef, max_calls),
        base_(pdef->getSpaceInformation()->getStateSpace()->allocDefaultStateSampler()),
        direct_(std::make_shared<ob::PathLengthDirectInfSampler>(pdef, max_calls)) {}

  bool sampleUniform(ob::State* state, const ob::Cost& max_cost) override {
    return sampleUniform(state, opt_->identityCost(), max_cost);
  }
  bool sampleUniform(ob::State* state, const ob::Cost& min_cost, const ob::Cost& max_cost) override {
    if (!opt_->isFinite(max_cost)) {
      base_->sampleUniform(state);
      if (!opt_->isCostBetterThan(heuristicSolnCost(state), min_cost)) return true;
    }
    for (int k = 0; k < 64; ++k) {
      base_->sampleUniform(state);
      const ob::Cost c = heuristicSolnCost(state);
      if (opt_->isCostBetterThan(c, max_cost) && !opt_->isCostBetterThan(c, min_cost)) return true;
    }
    return direct_->sampleUniform(state, min_cost, max_cost);
  }
  bool hasInformedMeasure() const override { return direct_->hasInformedMeasure(); }
  double getInformedMeasure(const ob::Cost& current) const override { return direct_->getInformedMeasure(current); }

 private:
  ob::StateSamplerPtr base_;
  ob::InformedSamplerPtr direct_;
};

class PathLengthObjective : public ob::PathLengthOptimizationObjective {
 public:
  using ob::PathLengthOptimizationObjective::PathLengthOptimizationObjective;
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                   unsigned int max_calls) const override {
    return std::make_shared<BoundedInformedSampler>(pdef, max_calls);
  }
};

// Share of uniform samples of the guided sampler. RRTConnect's first solution on the maze, 9
// seeds, median (load 9 on 2 cores): 518 ms uniform only, 313 ms at 1/2, 192 ms at 1/4; the
// other scenarios of maps/scenarios.yaml unchanged.
constexpr double kUniformShare = 0.25;

// Samples from a tube around the guide, and kUniformShare of them uniform over the space (so
// every region keeps a positive density: the planners stay complete). Headings are uniform.
class GuidedSampler : public ob::StateSampler {
 public:
  GuidedSampler(const ob::StateSpace* space, std::shared_ptr<const Guide> guide)
      : ob::StateSampler(space), base_(space->allocDefaultStateSampler()), guide_(std::move(guide)) {}
  void sampleUniform(ob::State* state) override {
    if (rng_.uniform01() < kUniformShare) {
      base_->sampleUniform(state);
      return;
    }
    const std::size_t k = static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(guide_->cells.size()) - 1));
    const std::uint32_t c = guide_->cells[k];
    const double x = guide_->origin.x() + guide_->resolution * ((c % guide_->width) + rng_.uniform01());
    const double y = guide_->origin.y() + guide_->resolution * ((c / guide_->width) + rng_.uniform01());
    setPose(state, {x, y, rng_.uniformReal(-kPi, kPi)});
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    base_->sampleUniformNear(state, near, distance);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    base_->sampleGaussian(state, mean, std_dev);
  }

 private:
  ob::StateSamplerPtr base_;
  std::shared_ptr<const Guide> guide_;
};

}  // namespace

std::shared_ptr<const Guide> makeGuide(const maps::FootprintChecker& checker, const Pose2& start, const Pose2& goal,
                                       double tube) {
  const int w = checker.width(), h = checker.height();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (n > kMaxGuideCells) return nullptr;
  const double res = checker.resolution();
  // Relaxed free cells: a valid pose's origin lies in one (see maps::pathLowerBound).
  const double keep = checker.footprint().inscribedRadius() - res * std::sqrt(0.5);
  std::vector<std::uint8_t> free(n);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      free[static_cast<std::size_t>(j) * w + i] =
          checker.centreDistance(checker.origin().x() + res * (i + 0.5), checker.origin().y() + res * (j + 0.5)) > keep;
    }
  }
  const auto cellOf = [&](const Pose2& p) -> long long {
    const long long i = static_cast<long long>(std::floor((p.x - checker.origin().x()) / res));
    const long long j = static_cast<long long>(std::floor((p.y - checker.origin().y()) / res));
    if (i < 0 || j < 0 || i >= w || j >= h || !free[static_cast<std::size_t>(j * w + i)]) return -1;
    return j * w + i;
  };
  const long long s = cellOf(start), g = cellOf(goal);
  if (s < 0 || g < 0) return nullptr;
  const std::vector<std::uint32_t> chain =
      gridShortestChain(free, w, h, static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(g), false);
  if (chain.empty()) return nullptr;
  // The path's cells, grown by `tube` (square dilation) within the relaxed free space.
  const int k = static_cast<int>(std::ceil(tube / res));
  std::vector<std::uint8_t> in_tube(n, 0);
  auto guide = std::make_shared<Guide>();
  guide->width = static_cast<std::uint32_t>(w);
  guide->resolution = res;
  guide->origin = checker.origin();
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {  // from the goal, as the sampler's cells always were
    const std::uint32_t c = *it;
    const int ci = static_cast<int>(c % w), cj = static_cast<int>(c / w);
    for (int j = std::max(0, cj - k); j <= std::min(h - 1, cj + k); ++j) {
      for (int i = std::max(0, ci - k); i <= std::min(w - 1, ci + k); ++i) {
        const std::size_t v = static_cast<std::size_t>(j) * w + i;
        if (free[v] && !in_tube[v]) {
          in_tube[v] = 1;
          guide->cells.push_back(static_cast<std::uint32_t>(v));
        }
      }
    }
  }
  return guide;
}

std::mutex& omplMutex() {
  static std::mutex m;
  return m;
}

void silenceOmplLog() {
  static std::once_flag once;
  std::call_once(once, [] {
    static DiscardHandler handler;
    ompl::msg::useOutputHandler(&handler);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  });
}

Pose2 toPose(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return {s->getX(), s->getY(), s->getYaw()};
}

void setPose(ob::State* state, const Pose2& pose) {
  auto* s = state->as<ob::SE2StateSpace::StateType>();
  s->setXY(pose.x, pose.y);
  // OMPL's SO(2) interval is [-pi, pi): yaw = pi (our (-pi, pi] convention) is out of its
  // bounds and made a goal turned exactly round unreachable. Same angle, OMPL's end.
  s->setYaw(pose.yaw >= kPi ? pose.yaw - 2.0 * kPi : pose.yaw);
}

FootprintValidityChecker::FootprintValidityChecker(const ob::SpaceInformationPtr& si,
                                                   std::shared_ptr<const maps::FootprintChecker> checker)
    : ob::StateValidityChecker(si), checker_(std::move(checker)) {
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::APPROXIMATE;
}

bool FootprintValidityChecker::isValid(const ob::State* state) const {
  return checker_->isFree(toPose(state));
}

double FootprintValidityChecker::clearance(const ob::State* state) const {
  const Pose2 p = toPose(state);
  const double c = checker_->centreDistance(p.x, p.y) - checker_->footprint().circumscribedRadius() -
                   std::sqrt(2.0) * checker_->resolution();
  return std::max(0.0, c);
}

FootprintMotionValidator::FootprintMotionValidator(const ob::SpaceInformationPtr& si, double step,
                                                   double circumradius, double turning_radius)
    : ob::MotionValidator(si), step_(step), circumradius_(circumradius), turning_radius_(turning_radius) {}

unsigned FootprintMotionValidator::pieces(const ob::State* s1, const ob::State* s2) const {
  double travel = 0.0;
  if (turning_radius_ > 0.0) {
    // Reeds-Shepp: unit speed of the origin, |dtheta/ds| <= 1 / rho.
    travel = si_->distance(s1, s2) * (1.0 + circumradius_ / turning_radius_);
  } else {
    const Pose2 a = toPose(s1), b = toPose(s2);
    travel = std::hypot(b.x - a.x, b.y - a.y) + circumradius_ * std::abs(angleDiff(b.yaw, a.yaw));
  }
  if (!std::isfinite(travel)) return std::numeric_limits<unsigned>::max();
  return std::max(1u, static_cast<unsigned>(std::ceil(travel / step_)));
}

bool FootprintMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  std::pair<ob::State*, double> unused{nullptr, 0.0};
  return checkMotion(s1, s2, unused);
}

bool FootprintMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                           std::pair<ob::State*, double>& last_valid) const {
  const unsigned n = pieces(s1, s2);
  bool ok = n != std::numeric_limits<unsigned>::max() && si_->isValid(s2);
  unsigned failed_at = ok ? 0 : 1;
  if (ok) {
    ob::State* test = si_->allocState();
    for (unsigned i = 1; i < n; ++i) {
      si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(i) / n, test);
      if (!si_->isValid(test)) {
        ok = false;
        failed_at = i;
        break;
      }
    }
    si_->freeState(test);
  } else if (n != std::numeric_limits<unsigned>::max()) {
    // s2 is invalid: find the first invalid piece so that last_valid is meaningful.
    ob::State* test = si_->allocState();
    failed_at = n;
    for (unsigned i = 1; i < n; ++i) {
      si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(i) / n, test);
      if (!si_->isValid(test)) {
        failed_at = i;
        break;
      }
    }
    si_->freeState(test);
  }
  if (ok) {
    ++valid_;
    return true;
  }
  ++invalid_;
  last_valid.second = n == std::numeric_limits<unsigned>::max() ? 0.0 : static_cast<double>(failed_at - 1) / n;
  if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
  return false;
}

std::shared_ptr<og::SimpleSetup> makeSetup(std::shared_ptr<const maps::FootprintChecker> checker,
                                           double motion_step, const PlanRequest& request,
                                           std::shared_ptr<const Guide> guide) {
  ob::StateSpacePtr space;
  const bool rs = request.motion == MotionModel::ReedsShepp;
  if (rs) {
    space = std::make_shared<ob::ReedsSheppStateSpace>(request.min_turning_radius);
  } else {
    space = std::make_shared<ob::SE2StateSpace>();
  }
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, checker->origin().x());
  bounds.setHigh(0, checker->origin().x() + checker->width() * checker->resolution());
  bounds.setLow(1, checker->origin().y());
  bounds.setHigh(1, checker->origin().y() + checker->height() * checker->resolution());
  space->as<ob::SE2StateSpace>()->setBounds(bounds);

  auto ss = std::make_shared<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
  ss->setStateValidityChecker(std::make_shared<FootprintValidityChecker>(si, checker));
  si->setMotionValidator(std::make_shared<FootprintMotionValidator>(
      si, motion_step, checker->footprint().circumscribedRadius(), rs ? request.min_turning_radius : 0.0));
  // Not used by our motion validator, but keeps OMPL's own resolution-based steps (e.g.
  // PathGeometric::check, interpolation counts) at the map scale.
  si->setStateValidityCheckingResolution(
      std::min(1.0, motion_step / std::max(1e-9, space->getMaximumExtent())));

  ob::ScopedState<> start(space), goal(space);
  // OMPL's SO(2) bounds are [-pi, pi] (and it asserts on states outside them).
  setPose(start.get(), {request.start.x, request.start.y, wrapToPi(request.start.yaw)});
  setPose(goal.get(), {request.goal.x, request.goal.y, wrapToPi(request.goal.yaw)});
  ss->setStartAndGoalStates(start, goal);
  if (guide) {
    space->setStateSamplerAllocator(
        [guide](const ob::StateSpace* sp) { return std::make_shared<GuidedSampler>(sp, guide); });
  }

  auto length = std::make_shared<PathLengthObjective>(si);
  ob::OptimizationObjectivePtr objective = length;
  if (request.clearance_weight > 0.0) {
    auto multi = std::make_shared<ob::MultiOptimizationObjective>(si);
    multi->addObjective(length, 1.0);
    multi->addObjective(std::make_shared<ClearanceCost>(si), request.clearance_weight);
    objective = multi;
  }
  if (request.stop_at_first_solution) {
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  }
  ss->setOptimizationObjective(objective);
  return ss;
}

void shorten(og::PathSimplifier& simplifier, og::PathGeometric& path, const ob::PlannerTerminationCondition& stop) {
  unsigned idle = 0;
  while (!stop && idle < 4) {
    const bool fewer = simplifier.reduceVertices(path, 8, 8);
    const bool shorter = simplifier.shortcutPath(path, 8, 8);
    const bool collapsed = simplifier.collapseCloseVertices(path, 8, 8);
    idle = fewer || shorter || collapsed ? 0 : idle + 1;
  }
}

bool pathValid(const og::PathGeometric& path) {
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  const std::size_t n = path.getStateCount();
  for (std::size_t i = 0; i < n; ++i) {
    if (!si->isValid(path.getState(i))) return false;
    if (i > 0 && !si->checkMotion(path.getState(i - 1), path.getState(i))) return false;
  }
  return n > 0;
}

std::vector<Pose2> interpolate(const og::PathGeometric& path, double spacing, double circumradius,
                               double turning_radius) {
  const ob::SpaceInformationPtr& si = path.getSpaceInformation();
  const std::size_t count = path.getStateCount();
  std::vector<Pose2> out;
  if (count == 0) return out;
  out.push_back(toPose(path.getState(0)));
  ob::State* tmp = si->allocState();
  for (std::size_t i = 1; i < count; ++i) {
    const ob::State* s0 = path.getState(i - 1);
    const ob::State* s1 = path.getState(i);
    // Equal parameter steps: SE(2) interpolates position and heading linearly; a Reeds-Shepp
    // curve is followed at unit speed, turning at most 1 / rho per metre.
    double travel = 0.0;
    if (turning_radius > 0.0) {
      travel = si->distance(s0, s1) * std::max(1.0, circumradius / turning_radius);
    } else {
      const Pose2 a = toPose(s0), b = toPose(s1);
      travel = std::max(std::hypot(b.x - a.x, b.y - a.y), circumradius * std::abs(angleDiff(b.yaw, a.yaw)));
    }
    const unsigned n = std::max(1u, static_cast<unsigned>(std::ceil(travel / spacing - 1e-9)));
    for (unsigned k = 1; k <= n; ++k) {
      si->getStateSpace()->interpolate(s0, s1, static_cast<double>(k) / n, tmp);
      out.push_back(toPose(tmp));
    }
  }
  si->freeState(tmp);
  return out;
}

double translationLength(const std::vector<Pose2>& poses) {
  double len = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) len += std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
  return len;
}

}  // namespace fourws::planning::detail
