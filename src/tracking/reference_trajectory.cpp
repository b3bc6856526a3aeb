#include "fourws/tracking/reference_trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "fourws/angles.hpp"
#include "chart.hpp"
#include "tracking_validation.hpp"

namespace fourws::tracking {
using detail::chartWheelVelocity;
using detail::twistToChart;

namespace {

// SE(2) logarithm: the unit-time body twist that carries `a` to `b` along an arc.
Twist relativeTwist(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  const double dx = c * (b.x - a.x) + s * (b.y - a.y);
  const double dy = -s * (b.x - a.x) + c * (b.y - a.y);
  const double th = angleDiff(b.yaw, a.yaw);
  double S, C;  // integrate(): (dx, dy) = (vx S - vy C, vx C + vy S)
  if (std::abs(th) < 1e-4) {
    S = 1.0 - th * th / 6.0;
    C = th * (0.5 - th * th / 24.0);
  } else {
    S = std::sin(th) / th;
    C = (1.0 - std::cos(th)) / th;
  }
  const double det = S * S + C * C;
  return {(S * dx + C * dy) / det, (-C * dx + S * dy) / det, th};
}

// Time to turn a steering motor by `angle` from rest to rest with a rate and acceleration limit.
double steerTime(double angle, double rate, double accel) {
  angle = std::abs(angle);
  if (angle <= 0.0) return 0.0;
  if (angle >= rate * rate / accel) return angle / rate + rate / accel;
  return 2.0 * std::sqrt(angle / accel);
}

}  // namespace

void ReferenceTrajectory::Segment::progress(double tau, double& s, double& v) const {
  tau = std::clamp(tau, 0.0, duration());
  const double d_acc = v0 * t_acc + 0.5 * a * t_acc * t_acc;
  if (tau <= t_acc) {
    s = v0 * tau + 0.5 * a * tau * tau;
    v = v0 + a * tau;
  } else if (tau <= t_acc + t_cruise) {
    s = d_acc + vp * (tau - t_acc);
    v = vp;
  } else {
    const double u = tau - t_acc - t_cruise;
    s = d_acc + vp * t_cruise + vp * u - 0.5 * a * u * u;
    v = vp - a * u;
  }
  s = std::clamp(s, 0.0, ell);
  v = std::max(v, 0.0);
}

ReferenceTrajectory ReferenceTrajectory::fromPath(const std::vector<Pose2>& poses,
                                                  const TrackerConfig& config,
                                                  const PerWheel<double>& start_delta) {
  return build(poses, nullptr, config, start_delta);
}

ReferenceTrajectory ReferenceTrajectory::fromTimedPath(const std::vector<Pose2>& poses,
                                                       const std::vector<double>& times,
                                                       const TrackerConfig& config,
                                                       const PerWheel<double>& start_delta) {
  if (times.size() != poses.size())
    detail::invalid("times.size", static_cast<double>(times.size()), "equal to poses.size");
  for (std::size_t k = 0; k < times.size(); ++k) {
    detail::requireFinite(detail::indexed("times", k), times[k]);
    if (k > 0 && !(times[k] > times[k - 1]))
      detail::invalid(detail::indexed("times", k), times[k], "greater than the previous time");
  }
  return build(poses, &times, config, start_delta);
}

ReferenceTrajectory ReferenceTrajectory::build(const std::vector<Pose2>& poses,
                                               const std::vector<double>* times,
                                               const TrackerConfig& config,
                                               const PerWheel<double>& start_delta) {
  config.validate();
  const RobotGeometry& geom = config.geometry;
  const RobotLimits& lim = config.limits;
  const double margin = config.reference_margin;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    std::ostringstream base;
    base << "poses[" << k << "]";
    detail::requireFinite(base.str() + ".x", poses[k].x);
    detail::requireFinite(base.str() + ".y", poses[k].y);
    detail::requireFinite(base.str() + ".yaw", poses[k].yaw);
  }
  for (int i = 0; i < kWheels; ++i)
    detail::requireRange("start_delta", start_delta[static_cast<std::size_t>(i)], lim.steer_min,
                         lim.steer_max, "within the steering range [limits.steer_min, steer_max]");

  ReferenceTrajectory ref(geom);
  std::vector<double> node_time;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    Pose2 q{poses[k].x, poses[k].y, wrapToPi(poses[k].yaw)};
    if (!ref.nodes_.empty()) {
      const Pose2& b = ref.nodes_.back();
      if (std::hypot(q.x - b.x, q.y - b.y) < 1e-9 && std::abs(angleDiff(q.yaw, b.yaw)) < 1e-9)
        continue;  // duplicate pose
    }
    ref.nodes_.push_back(q);
    if (times) node_time.push_back((*times)[k]);
  }
  if (ref.nodes_.size() < 2)
    throw std::invalid_argument("poses: the path needs at least two distinct poses");

  const std::size_t M = ref.nodes_.size() - 1;
  ref.segments_.resize(M);
  // Per segment: twist, chart, largest wheel travel, wheel directions.
  std::vector<PerWheel<Eigen::Vector2d>> wdir(M);
  for (std::size_t j = 0; j < M; ++j) {
    Segment& s = ref.segments_[j];
    s.xi = relativeTwist(ref.nodes_[j], ref.nodes_[j + 1]);
    const Eigen::Vector3d c = twistToChart(geom, s.xi);
    s.chart = c.normalized();
    s.ell = 0.0;
    for (int i = 0; i < kWheels; ++i) {
      wdir[j][static_cast<std::size_t>(i)] = chartWheelVelocity(geom, i, c);
      s.ell = std::max(s.ell, wdir[j][static_cast<std::size_t>(i)].norm());
    }
    ref.length_ += std::hypot(s.xi.vx, s.xi.vy);
  }

  // Legs: walk the segments keeping each wheel's branch (hysteresis), start a new leg where a
  // wheel would need an angle more than flip_hysteresis outside the steering range a command
  // may use (or has been held at its end for flip_drift of drift), [lo, hi] = [commandMin(),
  // commandMax()] ([-pi/2, pi/2] for the constrained algorithm, narrower for a robot with a
  // narrower range), and the other branch is nearer to
  // the range; or where the angles jump. Where neither branch fits (a range narrower than pi),
  // the angle is clamped into [lo, hi] and the wheel slips.
  const double lo = lim.commandMin(), hi = lim.commandMax();
  const double hyst = config.flip_hysteresis;
  const auto outside = [&](double a) { return std::max({lo - a, a - hi, 0.0}); };
  // Whether a wheel at angle `a` on its branch should flip (its other branch is at `a_flip`).
  const auto wantsFlip = [&](double a, double a_flip) {
    const double out = outside(a), out_flip = outside(a_flip);
    return (a > hi + hyst || a < lo - hyst) && (out_flip == 0.0 || out_flip + hyst < out);
  };
  const double singular = 1e-9;
  // Each wheel's angle on either branch, per segment: [0] rolling along its velocity, [1] against.
  std::vector<PerWheel<std::array<double, 2>>> branch_angle(M);
  for (std::size_t j = 0; j < M; ++j)
    for (std::size_t k = 0; k < kWheels; ++k) {
      const Eigen::Vector2d& v = wdir[j][k];
      branch_angle[j][k] = {std::atan2(v.y(), v.x()), std::atan2(-v.y(), -v.x())};
    }
  const auto angleOn = [&](std::size_t j, std::size_t k, double b) { return branch_angle[j][k][b < 0.0 ? 1 : 0]; };
  // Segments from j on (at most 400) that wheel k drives on branch b without wanting a flip.
  const auto branchRun = [&](const std::vector<PerWheel<Eigen::Vector2d>>& dirs, std::size_t j, std::size_t k,
                             double b) {
    std::size_t n = 0;
    for (std::size_t q = j; q < M && n < 400; ++q, ++n) {
      if (dirs[q][k].norm() <= singular * ref.segments_[q].ell) continue;
      if (wantsFlip(angleOn(q, k, b), angleOn(q, k, -b))) break;
    }
    return n;
  };
  // Path drift of each wheel held at the range's end on its branch since it left the range:
  // its travel times the sine of the angle it lacks, summed (a flip once it passes flip_drift).
  PerWheel<double> drift{};
  const double drift_budget = config.flip_drift;
  const auto driftOf = [&](std::size_t j, std::size_t k, double b) {
    return wdir[j][k].norm() * std::sin(std::min(outside(angleOn(j, k, b)), 0.5 * kPi));
  };
  const auto flipNow = [&](std::size_t j, std::size_t k, double b) {
    const double a = angleOn(j, k, b), af = angleOn(j, k, -b);
    if (wantsFlip(a, af)) return true;
    const double out = outside(a);
    return out > 0.0 && outside(af) < out && drift[k] + driftOf(j, k, b) > drift_budget;
  };
  std::vector<PerWheel<double>> seg_delta(M);
  std::vector<double> junction(M + 1, 0.0);  // largest angle change at node j within a leg
  std::vector<bool> stop(M + 1, false);
  stop[0] = stop[M] = true;
  PerWheel<double> branch{};
  PerWheel<double> prev_delta = start_delta;
  std::vector<ReferenceLeg> legs;
  for (std::size_t j = 0; j < M; ++j) {
    const double scale = ref.segments_[j].ell;
    auto angleIn = [&](int i, double b) { return angleOn(j, static_cast<std::size_t>(i), b); };
    bool new_leg = (j == 0);
    if (!new_leg) {
      double jump = 0.0;
      for (int i = 0; i < kWheels; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (wdir[j][k].norm() <= singular * scale) continue;
        const double a = angleIn(i, branch[k]);
        if (flipNow(j, k, branch[k])) new_leg = true;
        jump = std::max(jump, std::abs(std::clamp(a, lo, hi) - prev_delta[k]));
      }
      if (jump > config.resteer_angle) new_leg = true;
      if (!new_leg) junction[j] = jump;
    }
    if (new_leg) {
      bool forced = false;  // some wheel must flip here: the robot stops for pi anyway
      for (int i = 0; i < kWheels && j > 0; ++i) {
        const auto k = static_cast<std::size_t>(i);
        forced = forced || (branch[k] != 0.0 && wdir[j][k].norm() > singular * scale && flipNow(j, k, branch[k]));
      }
      for (int i = 0; i < kWheels; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Eigen::Vector2d& v = wdir[j][k];
        if (forced && branch[k] != 0.0 && v.norm() > singular * scale && !flipNow(j, k, branch[k]) &&
            outside(angleIn(i, -branch[k])) == 0.0 &&
            (outside(angleIn(i, branch[k])) > 0.0 ||
             branchRun(wdir, j, k, -branch[k]) > branchRun(wdir, j, k, branch[k]))) {
          // Look-ahead: a wheel that would flip a little later flips in this stop instead; so
          // does one within the hysteresis outside the range, whose clamped angle would start
          // the leg at angles no ICR gives all four wheels (the tracker could not leave them).
          branch[k] = -branch[k];
        } else if (j == 0 || branch[k] == 0.0) {
          // The constrained algorithm's choice (kinematics.md): cos >= 0 keeps the heading;
          // the other branch where that one is nearer to a narrower range.
          branch[k] = v.x() >= 0.0 ? 1.0 : -1.0;
          if (outside(angleIn(i, -branch[k])) < outside(angleIn(i, branch[k])))
            branch[k] = -branch[k];
        } else if (v.norm() > singular * scale && flipNow(j, k, branch[k])) {
          branch[k] = -branch[k];
        }
      }
      drift = {};
      if (j > 0) {
        stop[j] = true;
        legs.back().last_segment = static_cast<int>(j) - 1;
      }
      ReferenceLeg leg;
      leg.first_segment = static_cast<int>(j);
      leg.branch = branch;
      legs.push_back(leg);
    }
    for (int i = 0; i < kWheels; ++i) {
      const auto k = static_cast<std::size_t>(i);
      seg_delta[j][k] = wdir[j][k].norm() <= singular * scale
                            ? prev_delta[k]  // singular wheel: holds its angle
                            : std::clamp(angleIn(i, branch[k]), lo, hi);
    }
    for (std::size_t k = 0; k < kWheels; ++k)
      drift[k] = outside(angleOn(j, k, branch[k])) > 0.0 && wdir[j][k].norm() > singular * scale
                     ? drift[k] + driftOf(j, k, branch[k])
                     : 0.0;
    if (new_leg) legs.back().start_delta = seg_delta[j];
    prev_delta = seg_delta[j];
    ref.segments_[j].leg = static_cast<int>(legs.size()) - 1;
  }
  legs.back().last_segment = static_cast<int>(M) - 1;

  const double rate = margin * lim.steer_rate_max;
  const double accel_steer = margin * lim.steer_accel_max;
  if (times) {
    for (std::size_t j = 0; j < M; ++j) {
      Segment& s = ref.segments_[j];
      s.t0 = node_time[j] - node_time[0];
      s.vp = s.v0 = s.v1 = s.ell / (node_time[j + 1] - node_time[j]);
      s.a = 0.0;
      s.t_cruise = node_time[j + 1] - node_time[j];
    }
    for (ReferenceLeg& leg : legs) {
      leg.t_dwell = leg.t_begin = ref.segments_[static_cast<std::size_t>(leg.first_segment)].t0;
      const Segment& last = ref.segments_[static_cast<std::size_t>(leg.last_segment)];
      leg.t_end = last.t0 + last.duration();
    }
    ref.legs_ = std::move(legs);
    return ref;
  }

  // Speed caps per segment, in the largest wheel speed.
  const double mug = lim.mu * lim.g;
  std::vector<double> cap(M);
  for (std::size_t j = 0; j < M; ++j) {
    const Segment& s = ref.segments_[j];
    double c = lim.v_max;
    if (s.xi.omega != 0.0) c = std::min(c, std::sqrt(mug * s.ell / std::abs(s.xi.omega)));
    c *= margin;
    // Steering rate at either end: the segment lasts at least junction / rate.
    const double turn = std::max(junction[j], j + 1 < M ? junction[j + 1] : 0.0);
    if (turn > 0.0) c = std::min(c, s.ell * rate / turn);
    cap[j] = c;
  }
  // Forward-backward pass on node speeds.
  const double acc = margin * lim.drive_accel_max;
  std::vector<double> v(M + 1, 0.0);
  for (std::size_t j = 0; j <= M; ++j) {
    if (stop[j]) { v[j] = 0.0; continue; }
    v[j] = std::min(cap[j - 1], cap[j]);
  }
  for (std::size_t j = 0; j < M; ++j)
    v[j + 1] = std::min(v[j + 1], std::sqrt(v[j] * v[j] + 2.0 * acc * ref.segments_[j].ell));
  for (std::size_t j = M; j-- > 0;)
    v[j] = std::min(v[j], std::sqrt(v[j + 1] * v[j + 1] + 2.0 * acc * ref.segments_[j].ell));

  double T = 0.0;
  std::size_t leg_index = 0;
  PerWheel<double> last_delta = start_delta;
  for (std::size_t j = 0; j < M; ++j) {
    Segment& s = ref.segments_[j];
    if (leg_index < legs.size() && legs[leg_index].first_segment == static_cast<int>(j)) {
      ReferenceLeg& leg = legs[leg_index];
      double turn = 0.0;
      for (std::size_t k = 0; k < kWheels; ++k)
        turn = std::max(turn, std::abs(leg.start_delta[k] - last_delta[k]));
      leg.t_dwell = T;
      T += steerTime(turn, rate, accel_steer);
      leg.t_begin = T;
      ++leg_index;
    }
    s.t0 = T;
    s.v0 = v[j];
    s.v1 = v[j + 1];
    s.a = acc;
    s.vp = std::min(cap[j], std::sqrt(0.5 * (2.0 * acc * s.ell + s.v0 * s.v0 + s.v1 * s.v1)));
    s.vp = std::max({s.vp, s.v0, s.v1});
    const double d_acc = (s.vp * s.vp - s.v0 * s.v0) / (2.0 * acc);
    const double d_dec = (s.vp * s.vp - s.v1 * s.v1) / (2.0 * acc);
    s.t_acc = (s.vp - s.v0) / acc;
    s.t_dec = (s.vp - s.v1) / acc;
    s.t_cruise = std::max(0.0, s.ell - d_acc - d_dec) / s.vp;
    T += s.duration();
    last_delta = seg_delta[j];
    legs[static_cast<std::size_t>(s.leg)].t_end = T;
  }
  ref.legs_ = std::move(legs);
  return ref;
}

int ReferenceTrajectory::legAt(double t) const {
  // The last leg whose dwell has begun.
  int l = 0;
  for (std::size_t k = 1; k < legs_.size(); ++k)
    if (t >= legs_[k].t_dwell) l = static_cast<int>(k);
  return l;
}

ReferenceSample ReferenceTrajectory::sampleSegment(int j, double t) const {
  const Segment& s = segments_[static_cast<std::size_t>(j)];
  double dist, speed;
  s.progress(t - s.t0, dist, speed);
  const double u = dist / s.ell;
  const double rate = speed / s.ell;
  ReferenceSample out;
  out.pose = integrate(nodes_[static_cast<std::size_t>(j)], s.xi, u);
  out.twist = {s.xi.vx * rate, s.xi.vy * rate, s.xi.omega * rate};
  out.chart = s.chart;
  out.segment = j;
  out.leg = s.leg;
  out.stationary = false;
  return out;
}

ReferenceSample ReferenceTrajectory::sample(double t) const {
  const int l = legAt(t);
  const ReferenceLeg& leg = legs_[static_cast<std::size_t>(l)];
  ReferenceSample out;
  if (t < leg.t_begin) {  // re-steering dwell before the leg
    const auto j = static_cast<std::size_t>(leg.first_segment);
    out.pose = nodes_[j];
    out.chart = segments_[j].chart;
    out.segment = leg.first_segment;
    out.leg = l;
    out.stationary = true;
    return out;
  }
  if (t >= leg.t_end) {  // after the leg (the next dwell has not begun: only after the end)
    const auto j = static_cast<std::size_t>(leg.last_segment);
    out.pose = nodes_[j + 1];
    out.chart = segments_[j].chart;
    out.segment = leg.last_segment;
    out.leg = l;
    out.stationary = true;
    return out;
  }
  // Binary search of the segment within the leg.
  int lo = leg.first_segment, hi = leg.last_segment;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (segments_[static_cast<std::size_t>(mid)].t0 <= t) lo = mid; else hi = mid - 1;
  }
  return sampleSegment(lo, t);
}

ReferenceSample ReferenceTrajectory::sampleWithinLeg(double t, int leg) const {
  const ReferenceLeg& l = legs_[static_cast<std::size_t>(std::clamp(leg, 0, static_cast<int>(legs_.size()) - 1))];
  if (t >= l.t_end) {
    ReferenceSample out;
    const auto j = static_cast<std::size_t>(l.last_segment);
    out.pose = nodes_[j + 1];
    out.chart = segments_[j].chart;
    out.segment = l.last_segment;
    out.leg = leg;
    out.stationary = true;
    return out;
  }
  return sample(std::max(t, l.t_dwell));
}

double ReferenceTrajectory::segmentWheelSpeed(int j, double t) const {
  const Segment& s = segments_[static_cast<std::size_t>(j)];
  if (t < s.t0 || t > s.t0 + s.duration()) return 0.0;
  double dist, speed;
  s.progress(t - s.t0, dist, speed);
  return speed;
}

}  // namespace fourws::tracking
