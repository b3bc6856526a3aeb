#include <algorithm>
#include <cmath>

#include "fourws/angles.hpp"
#include "fourws/saturation.hpp"
#include "fourws/tracking/baseline_trackers.hpp"
#include "fourws/tracking/command_limits.hpp"
#include "chart.hpp"
#include "tracker_common.hpp"

namespace fourws::tracking {

DirectTracker::DirectTracker(const TrackerConfig& config, const ReferenceTrajectory& reference,
                             const DirectSettings& settings)
    : config_(config),
      ref_(reference),
      settings_(settings),
      progress_(reference.nodes(), config.geometry.p()) {
  config_.validate();
  detail::checkSameGeometry(config_, ref_);
  monitorPath(config_, ref_);
}

void DirectTracker::setReference(const ReferenceTrajectory& reference) {
  detail::checkSameGeometry(config_, reference);
  ReferenceTrajectory ref = reference;
  PathProgress progress(ref.nodes(), config_.geometry.p());
  ref_ = std::move(ref);
  monitorPath(config_, ref_);
  progress_ = std::move(progress);
  clock_.restart();
}

void DirectTracker::restart() {
  progress_ = PathProgress(ref_.nodes(), config_.geometry.p());
  clock_.restart();
}

TrackerStatus DirectTracker::update(const TrackerInput& in, TrackerOutput& out) {
  ++stats_.steps;
  if (const auto done = detail::baselineStepStart(config_, ref_, clock_, in, out)) return *done;
  const RobotGeometry& geom = config_.geometry;
  const PathProgress::Projection pr = progress_.update(in.pose);
  // The reference's own motion at the nearest point, at the schedule's speed.
  const Eigen::Vector3d& chart = ref_.segmentChart(pr.segment);
  const ReferenceSample now = ref_.sample(out.reference_time);
  const double speed = detail::twistToChart(geom, now.twist).norm();
  const double v_ref = speed * std::hypot(chart.x(), chart.y());
  double omega = speed * chart.z() / geom.p();

  // Pure pursuit: aim the travel direction at the path point `lookahead` ahead.
  const double cy = std::cos(in.pose.yaw), sy = std::sin(in.pose.yaw);
  auto toBody = [&](double wx, double wy) {
    return Eigen::Vector2d(cy * wx + sy * wy, -sy * wx + cy * wy);
  };
  Eigen::Vector2d v_body;
  if (v_ref > 1e-3) {
    const double look = std::max(settings_.lookahead_min, v_ref * settings_.lookahead_time);
    const auto& nodes = ref_.nodes();
    Eigen::Vector2d target(pr.point.x, pr.point.y);
    double left = look;
    for (std::size_t j = static_cast<std::size_t>(pr.segment) + 1; j < nodes.size(); ++j) {
      const Eigen::Vector2d next(nodes[j].x, nodes[j].y);
      const double seg = (next - target).norm();
      if (seg >= left) {
        target += (next - target) * (left / seg);
        left = 0.0;
        break;
      }
      left -= seg;
      target = next;
    }
    const Eigen::Vector2d aim = toBody(target.x() - in.pose.x, target.y() - in.pose.y);
    v_body = aim.norm() > 1e-9 ? Eigen::Vector2d(v_ref * aim.normalized())
                               : Eigen::Vector2d(v_ref * chart.x(), v_ref * chart.y()) /
                                     std::max(1e-12, std::hypot(chart.x(), chart.y()));
  } else {
    v_body = settings_.position_gain * toBody(pr.point.x - in.pose.x, pr.point.y - in.pose.y);
  }
  omega += settings_.heading_gain * angleDiff(pr.point.yaw, in.pose.yaw);

  const Twist twist{v_body.x(), v_body.y(), omega};
  const IcrMotion motion = IcrMotion::fromTwist(twist);
  WheelCommands cmd = constrainedManeuver(geom, motion);
  for (double& d : cmd.delta) d = std::clamp(d, config_.limits.commandMin(), config_.limits.commandMax());
  cmd = saturate(cmd, config_.limits);
  out.commands = cmd;
  out.icr = motion.icr;
  out.twist = twist;
  return TrackerStatus::Working;
}

}  // namespace fourws::tracking
