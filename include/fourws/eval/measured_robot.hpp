#pragma once
/// @file measured_robot.hpp
/// What a tracker is given of a simulated robot each control step: the sensors' readings
/// (sim::Sensors) with the pose estimated from them by the robot's estimator
/// (tracking::PoseEstimator: late fixes brought to now along wheel odometry, each fix used
/// once). The one measurement pipeline of the closed loop (runTracking) and the soak.

#include <cstdint>

#include "fourws/geometry.hpp"
#include "fourws/sim/plant.hpp"
#include "fourws/sim/sensors.hpp"
#include "fourws/tracking/pose_estimator.hpp"
#include "fourws/tracking/tracker.hpp"

namespace fourws::eval {

/// The gain of estimatorFor for noisy fixes (docs/plant.md "Sensors": how it was chosen).
inline constexpr double kNoisyFixGain = 0.1;
/// The estimator's cornering drift model for noisy fixes: its learning time constant, s
/// (docs/plant.md "Sensors", docs/metrics.md "Cornering slip": how it was chosen).
inline constexpr double kNoisySlipTimeConstant = 2.0;

/// The estimator a run uses with `sensors` unless told otherwise: every fix taken as it is
/// (fix_gain 1, no drift model) when the fixes carry no noise, else fix_gain kNoisyFixGain and
/// the drift model learning with kNoisySlipTimeConstant.
tracking::PoseEstimatorOptions estimatorFor(const sim::SensorOptions& sensors);

class MeasuredRobot {
 public:
  /// @throws std::invalid_argument naming the field (sensor or estimator options).
  MeasuredRobot(const RobotGeometry& geom, const sim::SensorOptions& sensors,
                const tracking::PoseEstimatorOptions& estimator, std::uint64_t seed);

  /// The tracker's input at control time t (the plant's own clock accumulates rounding) from
  /// the plant's true state: the estimated pose, the encoder readings; pose_age is t minus the
  /// newest fix's time.
  const tracking::TrackerInput& measure(const sim::PlantState& truth, double t);
  /// The sensors' readings of the last measure().
  const sim::Measurement& readings() const { return sensors_.last(); }
  /// The sensors, for their faults (Sensors::setFaults).
  sim::Sensors& sensors() { return sensors_; }

 private:
  sim::Sensors sensors_;
  tracking::PoseEstimator estimator_;
  double last_fix_t_ = -1.0;
  tracking::TrackerInput in_;
};

}  // namespace fourws::eval
