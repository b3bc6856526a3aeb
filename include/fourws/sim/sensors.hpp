#pragma once
/// @file sensors.hpp
/// What a tracker sees of a plant: a seeded sensor model between the true state (PlantState) and
/// the measurements. Trackers see measurements, never the truth.
///
/// The model, per control step (measure() once per step, at the plant's time):
/// - localisation: a fix of the true pose taken `pose_latency` ago (the newest fix at least
///   that old), with white noise (pose_noise_xy per axis, pose_noise_yaw). Bringing it to now
///   is the robot's business (tracking::PoseEstimator: wheel odometry since the fix);
/// - steering encoders: the true angle quantised to `steer_resolution` plus white noise
///   `steer_noise`; the rate is the difference of consecutive readings over the step;
/// - drive encoders: the true wheel speed quantised to `wheel_speed_resolution` plus white noise
///   `wheel_speed_noise`.

#include <cstdint>
#include <string>
#include <vector>

#include "fourws/geometry.hpp"
#include "fourws/icr.hpp"
#include "fourws/pose.hpp"
#include "fourws/sim/faults.hpp"
#include "fourws/sim/plant.hpp"
#include "fourws/sim/random.hpp"

namespace fourws::sim {

struct SensorOptions {
  double pose_latency = 0.0;            ///< s, >= 0: age of the pose fix
  double pose_noise_xy = 0.0;           ///< m, >= 0: standard deviation per axis of a fix
  double pose_noise_yaw = 0.0;          ///< rad, >= 0
  double steer_resolution = 0.0;        ///< rad, >= 0: encoder step (0: continuous)
  double steer_noise = 0.0;             ///< rad, >= 0
  double wheel_speed_resolution = 0.0;  ///< m/s, >= 0: speed quantum (0: continuous)
  double wheel_speed_noise = 0.0;       ///< m/s, >= 0

  /// Every field 0: the measurements are the true state.
  static SensorOptions ideal();
  /// The documented assumptions of docs/plant.md ("Sensors"): pose at the control rate, 20 ms
  /// old, 3 mm / 0.2 deg noise; a 4096-count steering encoder (1.53 mrad) with 0.5 mrad noise;
  /// wheel speed in 5 mm/s steps with 5 mm/s noise.
  static SensorOptions defaults();
  /// @throws std::invalid_argument naming the field and value (negative or not finite).
  void validate() const;
};

/// The CLI's `--sensors ideal|default`.
enum class SensorPreset { Ideal, Default };
/// "ideal" -> Ideal, "default" -> Default. @throws std::invalid_argument naming the value.
SensorPreset parseSensorPreset(const std::string& name);
const char* toString(SensorPreset preset);
SensorOptions sensorOptions(SensorPreset preset);

/// One step's measurements.
struct Measurement {
  double t = 0.0;           ///< s, the plant's time
  Pose2 pose_fix;           ///< the newest pose fix available at t (noisy)
  double pose_fix_t = 0.0;  ///< s, the time it was taken (t - pose_latency, or 0 at the start)
  PerWheel<double> delta{};       ///< steering encoder readings, rad
  PerWheel<double> delta_rate{};  ///< rad/s, from consecutive readings
  PerWheel<double> V{};           ///< wheel speed readings, m/s
  /// Drive torque readings (the motor drivers' current), N m: the plant's, exact; NaN where
  /// the plant has none.
  PerWheel<double> drive_torque{};
  Twist odometry;                 ///< least-squares twist of the readings
  double odometry_residual = 0.0; ///< its residual, m/s (twistFromWheels)
};

/// The sensor model of one robot. Deterministic for a seed; measure() allocates nothing once
/// the fix history has reached its length (latency / control period + 2 entries).
/// The measured twist `odometry` is a convenience for logs; estimators compute their own.
class Sensors {
 public:
  /// @throws std::invalid_argument from options.validate() or an invalid geometry.
  Sensors(const RobotGeometry& geom, const SensorOptions& options, std::uint64_t seed = 0);

  /// Forgets the history and restarts the noise stream (call with the plant's reset()).
  void reset();
  /// The measurements of `truth` (one call per control step, truth.t non-decreasing).
  const Measurement& measure(const PlantState& truth);

  const SensorOptions& options() const { return options_; }
  const Measurement& last() const { return m_; }

  /// Localisation faults from the next measure() on (faults.hpp), replacing the previous ones;
  /// reset() clears them. During a dropout no fix is taken, so the newest fix stays the last
  /// one before it (a dropout before the first fix still lets that one through).
  void setFaults(const SensorFaults& faults) { faults_ = faults; }
  const SensorFaults& faults() const { return faults_; }

 private:
  struct Entry {
    double t;
    Pose2 fix;  ///< noisy fix of the true pose at t
  };
  double quantise(double x, double q) const;

  RobotGeometry geom_;
  SensorOptions options_;
  std::uint64_t seed_;
  Random rng_;
  std::vector<Entry> history_;
  Measurement m_;
  SensorFaults faults_;
  bool first_ = true;
};

}  // namespace fourws::sim
