#include "fourws/tracking/pose_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "fourws/angles.hpp"
#include "fourws/forward.hpp"
#include "tracking_validation.hpp"

namespace fourws::tracking {

void PoseEstimatorOptions::validate() const {
  if (!(fix_gain > 0.0 && fix_gain <= 1.0)) detail::invalid("fix_gain", fix_gain, "in (0, 1]");
  if (history_steps < 2) detail::invalid("history_steps", history_steps, ">= 2");
  if (!(std::isfinite(slip_time_constant) && slip_time_constant >= 0.0))
    detail::invalid("slip_time_constant", slip_time_constant, "finite and >= 0 (s)");
}

PoseEstimator::PoseEstimator(const RobotGeometry& geom, const PoseEstimatorOptions& options)
    : geom_(geom), options_(options) {
  options_.validate();
  history_.reserve(static_cast<std::size_t>(options_.history_steps));
}

void PoseEstimator::reset() {
  history_.clear();
  pose_ = {};
  initialised_ = false;
  ignored_ = 0;
  slip_gain_ = 0.0;
  last_learn_t_ = 0.0;
  phi_mean_ = 0.0;
}

namespace {

bool finitePose(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

// The drift model: a speed k v^2 |omega| outwards of the travel direction v = (vx, vy), i.e.
// k omega |v| (vy, -vx) in the body frame; k is learnt from the fixes (normalised gradient).
constexpr double kMaxSlipGain = 0.02;  ///< s^2/m: 2 cm/s of drift at v^2 omega = 1 m^2/s^3
constexpr double kRegressorScale = 0.02;  ///< m: regressors below this learn slowly
constexpr double kMaxInnovation = 0.01;   ///< m: the largest fix difference one fix learns from
constexpr double kSteadyWindow = 0.3;     ///< s: the time constant of v^2 omega's mean
constexpr double kSteadyShare = 0.1;      ///< learn where v^2 omega is this near its mean

}  // namespace

void PoseEstimator::carry(std::size_t k) {
  Entry& prev = history_[k - 1];
  Entry& e = history_[k];
  const double dt = e.t - prev.t;
  e.pose = integrate(prev.pose, prev.twist, dt);
  // The drift per unit gain, turned to the world at the interval's mean heading.
  const double yaw = prev.pose.yaw + 0.5 * prev.twist.omega * dt;
  const double c = std::cos(yaw), s = std::sin(yaw);
  e.sx = prev.sx + dt * (c * prev.ux - s * prev.uy);
  e.sy = prev.sy + dt * (s * prev.ux + c * prev.uy);
}

const Pose2& PoseEstimator::update(double t, const PerWheel<double>& delta,
                                   const PerWheel<double>& V, const Pose2* fix, double fix_t) {
  // Odometry of the readings (the previous step's when a reading is not finite).
  bool finite = std::isfinite(t);
  for (std::size_t i = 0; i < kWheels; ++i)
    finite = finite && std::isfinite(delta[i]) && std::isfinite(V[i]);
  Twist twist = history_.empty() ? Twist{} : history_.back().twist;
  double ux = history_.empty() ? 0.0 : history_.back().ux;
  double uy = history_.empty() ? 0.0 : history_.back().uy;
  bool steady = false;
  if (finite) {
    twist = twistFromWheels(geom_, delta, V).twist;
    const double speed = std::hypot(twist.vx, twist.vy), w = twist.omega * speed;
    ux = w * twist.vy;
    uy = -w * twist.vx;
    // A turn is steady where v^2 omega is near its recent mean: at a turn's entry and exit
    // the fixes' difference comes from the steering's motion as much as from slip.
    const double phi = w * speed;
    const double dt = history_.empty() ? 0.0 : std::max(0.0, t - history_.back().t);
    phi_mean_ += (phi - phi_mean_) * (1.0 - std::exp(-dt / kSteadyWindow));
    steady = phi != 0.0 && std::abs(phi - phi_mean_) <= kSteadyShare * std::abs(phi);
    if (options_.slip_time_constant > 0.0) {
      twist.vx += slip_gain_ * ux;
      twist.vy += slip_gain_ * uy;
    }
  }
  if (finite) {
    if (history_.size() == static_cast<std::size_t>(options_.history_steps))
      history_.erase(history_.begin());
    // Dead reckoning to t along the previous step's odometry.
    if (history_.empty()) {
      history_.push_back({t, pose_, twist, ux, uy, 0.0, 0.0, steady});
    } else {
      history_.push_back({std::max(t, history_.back().t), {}, twist, ux, uy, 0.0, 0.0, steady});
      carry(history_.size() - 1);
      pose_ = history_.back().pose;
    }
  }
  if (fix) applyFix(*fix, fix_t);
  return pose_;
}

void PoseEstimator::applyFix(const Pose2& fix, double fix_t) {
  if (!finitePose(fix) || !std::isfinite(fix_t) || history_.empty()) {
    ++ignored_;
    return;
  }
  // The entry at the fix's time: the newest at or before it (fixes come at control instants).
  std::size_t j = history_.size();
  for (std::size_t k = history_.size(); k-- > 0;)
    if (history_[k].t <= fix_t + 1e-9) {
      j = k;
      break;
    }
  if (j == history_.size()) {
    ++ignored_;  // older than the history
    return;
  }
  Entry& e = history_[j];
  if (initialised_ && options_.slip_time_constant > 0.0 && e.steady) {
    // A normalised gradient step of the drift gain on the fix's difference from the estimate.
    const double mu =
        std::min(1.0, std::max(0.0, fix_t - last_learn_t_) / options_.slip_time_constant);
    const double ex = std::clamp(fix.x - e.pose.x, -kMaxInnovation, kMaxInnovation);
    const double ey = std::clamp(fix.y - e.pose.y, -kMaxInnovation, kMaxInnovation);
    const double ss = e.sx * e.sx + e.sy * e.sy;
    slip_gain_ += mu * (ex * e.sx + ey * e.sy) / (ss + kRegressorScale * kRegressorScale);
    slip_gain_ = std::clamp(slip_gain_, -kMaxSlipGain, kMaxSlipGain);
  }
  last_learn_t_ = fix_t;
  if (!initialised_ || options_.fix_gain == 1.0) {
    e.pose = {fix.x, fix.y, wrapToPi(fix.yaw)};
  } else {
    const double a = options_.fix_gain;
    e.pose = {e.pose.x + a * (fix.x - e.pose.x), e.pose.y + a * (fix.y - e.pose.y),
              wrapToPi(e.pose.yaw + a * angleDiff(fix.yaw, e.pose.yaw))};
  }
  initialised_ = true;
  // The corrected estimate keeps (1 - fix_gain) of its dependence on the drift gain.
  const double keep = 1.0 - options_.fix_gain;
  e.sx *= keep;
  e.sy *= keep;
  // Carry the corrected estimate to now along the recorded odometry.
  for (std::size_t k = j + 1; k < history_.size(); ++k) carry(k);
  pose_ = history_.back().pose;
}

}  // namespace fourws::tracking
