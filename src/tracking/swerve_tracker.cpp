#include <algorithm>
#include <cmath>

#include "fourws/angles.hpp"
#include "fourws/tracking/baseline_trackers.hpp"
#include "fourws/tracking/command_limits.hpp"
#include "tracker_common.hpp"

namespace fourws::tracking {

SwerveTracker::SwerveTracker(const TrackerConfig& config, const ReferenceTrajectory& reference,
                             const SwerveSettings& settings)
    : config_(config), ref_(reference), settings_(settings) {
  config_.validate();
  detail::checkSameGeometry(config_, ref_);
  monitorPath(config_, ref_);
}

void SwerveTracker::setReference(const ReferenceTrajectory& reference) {
  detail::checkSameGeometry(config_, reference);
  ReferenceTrajectory ref = reference;
  ref_ = std::move(ref);
  monitorPath(config_, ref_);
  first_ = true;
  clock_.restart();
}

void SwerveTracker::restart() {
  ix_ = iy_ = iyaw_ = 0.0;
  ex_prev_ = ey_prev_ = eyaw_prev_ = 0.0;
  first_ = true;
  clock_.restart();
}

TrackerStatus SwerveTracker::update(const TrackerInput& in, TrackerOutput& out) {
  ++stats_.steps;
  if (const auto done = detail::baselineStepStart(config_, ref_, clock_, in, out)) return *done;
  const RobotGeometry& geom = config_.geometry;
  const double dt = config_.dt;
  const double cmin = config_.limits.commandMin(), cmax = config_.limits.commandMax();
  const ReferenceSample r = ref_.sample(out.reference_time);
  // Pose error in the robot's body frame.
  const double cy = std::cos(in.pose.yaw), sy = std::sin(in.pose.yaw);
  const double wx = r.pose.x - in.pose.x, wy = r.pose.y - in.pose.y;
  const double ex = cy * wx + sy * wy, ey = -sy * wx + cy * wy;
  const double eyaw = angleDiff(r.pose.yaw, in.pose.yaw);
  ix_ += ex * dt;
  iy_ += ey * dt;
  iyaw_ += eyaw * dt;
  const double dex = first_ ? 0.0 : (ex - ex_prev_) / dt;
  const double dey = first_ ? 0.0 : (ey - ey_prev_) / dt;
  const double deyaw = first_ ? 0.0 : (eyaw - eyaw_prev_) / dt;
  first_ = false;
  ex_prev_ = ex;
  ey_prev_ = ey;
  eyaw_prev_ = eyaw;
  // Feed-forward: the reference twist turned into the robot's frame.
  const double ce = std::cos(eyaw), se = std::sin(eyaw);
  const SwerveSettings& g = settings_;
  Twist t;
  t.vx = ce * r.twist.vx - se * r.twist.vy + g.kp * ex + g.ki * ix_ + g.kd * dex;
  t.vy = se * r.twist.vx + ce * r.twist.vy + g.kp * ey + g.ki * iy_ + g.kd * dey;
  t.omega = r.twist.omega + g.kp_yaw * eyaw + g.ki_yaw * iyaw_ + g.kd_yaw * deyaw;

  // Per-wheel inverse kinematics and the nearer-angle flip within the steering range.
  WheelCommands cmd;
  double vmax = 0.0;
  for (int i = 0; i < kWheels; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Vector2d& P = geom.wheel(i);
    const double vxi = t.vx - t.omega * P.y(), vyi = t.vy + t.omega * P.x();
    const double speed = std::hypot(vxi, vyi);
    cmd.r[k] = t.omega != 0.0 ? speed / std::abs(t.omega) : kInf;
    cmd.singular[k] = false;
    if (speed < 1e-6) {
      cmd.delta[k] = std::clamp(in.delta[k], cmin, cmax);
      cmd.V[k] = 0.0;
      continue;
    }
    // Of the wanted setpoint and its turn by pi, the one nearest the actual angle, allowing a
    // little travel past the range's edge (clamped) before flipping: a hysteresis at +-90 deg.
    const WheelSetpoint want{std::atan2(vyi, vxi), speed};
    double best = kInf;
    for (const WheelSetpoint& cand : {want, want.turnedByPi()}) {
      const double c = std::clamp(cand.delta, cmin, cmax);
      const double miss = std::abs(c - cand.delta) * 10.0 + std::abs(c - in.delta[k]);
      if (miss < best) {
        best = miss;
        cmd.set(i, WheelSetpoint{c, cand.V});
      }
    }
    vmax = std::max(vmax, speed);
  }
  cmd.omega = t.omega;
  if (vmax > config_.limits.v_max) {  // desaturate
    const double s = config_.limits.v_max / vmax;
    for (auto& v : cmd.V) v *= s;
    cmd.omega *= s;
    t = {t.vx * s, t.vy * s, t.omega * s};
  }
  out.commands = cmd;
  out.icr = IcrMotion::fromTwist(t).icr;
  out.twist = t;
  return TrackerStatus::Working;
}

}  // namespace fourws::tracking
