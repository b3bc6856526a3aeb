#include "fourws/tracking/pose_estimator.hpp"

#include <cmath>

#include "fourws/angles.hpp"
#include "fourws/forward.hpp"
#include "tracking_validation.hpp"

namespace fourws::tracking {

void PoseEstimatorOptions::validate() const {
  if (!(fix_gain > 0.0 && fix_gain <= 1.0)) detail::invalid("fix_gain", fix_gain, "in (0, 1]");
  if (history_steps < 2) detail::invalid("history_steps", history_steps, ">= 2");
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
}

namespace {

bool finitePose(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw);
}

}  // namespace

const Pose2& PoseEstimator::update(double t, const PerWheel<double>& delta,
                                   const PerWheel<double>& V, const Pose2* fix, double fix_t) {
  // Odometry of the readings (the previous step's when a reading is not finite).
  bool finite = std::isfinite(t);
  for (std::size_t i = 0; i < kWheels; ++i)
    finite = finite && std::isfinite(delta[i]) && std::isfinite(V[i]);
  Twist twist = history_.empty() ? Twist{} : history_.back().twist;
  if (finite) twist = twistFromWheels(geom_, delta, V).twist;
  // Dead reckoning to t along the previous step's odometry.
  if (!history_.empty() && finite) {
    const Entry& last = history_.back();
    pose_ = integrate(last.pose, last.twist, std::max(0.0, t - last.t));
  }
  if (finite) {
    if (history_.size() == static_cast<std::size_t>(options_.history_steps))
      history_.erase(history_.begin());
    history_.push_back({t, pose_, twist});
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
  if (!initialised_ || options_.fix_gain == 1.0) {
    e.pose = {fix.x, fix.y, wrapToPi(fix.yaw)};
  } else {
    const double a = options_.fix_gain;
    e.pose = {e.pose.x + a * (fix.x - e.pose.x), e.pose.y + a * (fix.y - e.pose.y),
              wrapToPi(e.pose.yaw + a * angleDiff(fix.yaw, e.pose.yaw))};
  }
  initialised_ = true;
  // Carry the corrected estimate to now along the recorded odometry.
  for (std::size_t k = j + 1; k < history_.size(); ++k)
    history_[k].pose =
        integrate(history_[k - 1].pose, history_[k - 1].twist, history_[k].t - history_[k - 1].t);
  pose_ = history_.back().pose;
}

}  // namespace fourws::tracking
