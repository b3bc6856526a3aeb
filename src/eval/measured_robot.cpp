#include "fourws/eval/measured_robot.hpp"

#include <algorithm>

namespace fourws::eval {

tracking::PoseEstimatorOptions estimatorFor(const sim::SensorOptions& sensors) {
  tracking::PoseEstimatorOptions o;
  const bool noisy = sensors.pose_noise_xy > 0.0 || sensors.pose_noise_yaw > 0.0;
  o.fix_gain = noisy ? kNoisyFixGain : 1.0;
  o.history_steps = 32;  // enough odometry for the latency (fixes come every control step)
  // Learning the cornering drift needs fixes that differ from odometry; exact fixes need none.
  o.slip_time_constant = noisy ? kNoisySlipTimeConstant : 0.0;
  return o;
}

MeasuredRobot::MeasuredRobot(const RobotGeometry& geom, const sim::SensorOptions& sensors,
                             const tracking::PoseEstimatorOptions& estimator, std::uint64_t seed)
    : sensors_(geom, sensors, seed), estimator_(geom, estimator) {}

const tracking::TrackerInput& MeasuredRobot::measure(const sim::PlantState& truth, double t) {
  const sim::Measurement& m = sensors_.measure(truth);
  const bool new_fix = m.pose_fix_t > last_fix_t_;
  last_fix_t_ = std::max(last_fix_t_, m.pose_fix_t);
  const double fix_t = t - (m.t - m.pose_fix_t);  // the fix's time on the control clock
  in_.t = t;
  in_.pose = estimator_.update(t, m.delta, m.V, new_fix ? &m.pose_fix : nullptr, fix_t);
  in_.delta = m.delta;
  in_.delta_rate = m.delta_rate;
  in_.V = m.V;
  in_.drive_torque = m.drive_torque;
  in_.pose_age = std::max(0.0, m.t - last_fix_t_);
  return in_;
}

}  // namespace fourws::eval
