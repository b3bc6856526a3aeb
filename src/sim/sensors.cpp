#include "fourws/sim/sensors.hpp"

#include <cmath>

#include "fourws/angles.hpp"
#include "fourws/forward.hpp"
#include "sim_validation.hpp"

namespace fourws::sim {

SensorOptions SensorOptions::ideal() { return {}; }

SensorOptions SensorOptions::defaults() {
  SensorOptions o;
  o.pose_latency = 0.020;
  o.pose_noise_xy = 0.003;
  o.pose_noise_yaw = 0.2 * 3.141592653589793 / 180.0;
  o.steer_resolution = 2.0 * 3.141592653589793 / 4096.0;
  o.steer_noise = 0.5e-3;
  o.wheel_speed_resolution = 0.005;
  o.wheel_speed_noise = 0.005;
  return o;
}

void SensorOptions::validate() const {
  detail::requireFiniteNonNegative("pose_latency", pose_latency);
  detail::requireFiniteNonNegative("pose_noise_xy", pose_noise_xy);
  detail::requireFiniteNonNegative("pose_noise_yaw", pose_noise_yaw);
  detail::requireFiniteNonNegative("steer_resolution", steer_resolution);
  detail::requireFiniteNonNegative("steer_noise", steer_noise);
  detail::requireFiniteNonNegative("wheel_speed_resolution", wheel_speed_resolution);
  detail::requireFiniteNonNegative("wheel_speed_noise", wheel_speed_noise);
}

SensorPreset parseSensorPreset(const std::string& name) {
  if (name == "ideal") return SensorPreset::Ideal;
  if (name == "default") return SensorPreset::Default;
  throw std::invalid_argument("sensors = '" + name + "': must be ideal or default");
}

const char* toString(SensorPreset preset) {
  return preset == SensorPreset::Ideal ? "ideal" : "default";
}

SensorOptions sensorOptions(SensorPreset preset) {
  return preset == SensorPreset::Ideal ? SensorOptions::ideal() : SensorOptions::defaults();
}

Sensors::Sensors(const RobotGeometry& geom, const SensorOptions& options, std::uint64_t seed)
    : geom_(geom), options_(options), seed_(seed), rng_(Random::streamSeed(seed, 7)) {
  options_.validate();
  history_.reserve(16);
}

void Sensors::reset() {
  rng_ = Random(Random::streamSeed(seed_, 7));
  history_.clear();
  m_ = {};
  faults_ = {};
  first_ = true;
}

double Sensors::quantise(double x, double q) const {
  return q > 0.0 ? q * std::round(x / q) : x;
}

const Measurement& Sensors::measure(const PlantState& truth) {
  const SensorOptions& o = options_;
  const double t = truth.t;
  // Encoders.
  PerWheel<double> prev_delta = m_.delta;
  const double prev_t = m_.t;
  for (std::size_t i = 0; i < kWheels; ++i) {
    const double d = quantise(truth.wheels[i].delta, o.steer_resolution);
    m_.delta[i] = o.steer_noise > 0.0 ? d + o.steer_noise * rng_.normal() : d;
    const double v = quantise(truth.wheels[i].V, o.wheel_speed_resolution);
    m_.V[i] = o.wheel_speed_noise > 0.0 ? v + o.wheel_speed_noise * rng_.normal() : v;
  }
  // The rate: exact for exact encoders, else from consecutive readings (0 at the first, the
  // previous one when no time passed).
  const bool exact_rate = o.steer_resolution == 0.0 && o.steer_noise == 0.0;
  for (std::size_t i = 0; i < kWheels; ++i) {
    if (exact_rate)
      m_.delta_rate[i] = truth.wheels[i].delta_rate;
    else if (first_)
      m_.delta_rate[i] = 0.0;
    else if (t > prev_t)
      m_.delta_rate[i] = (m_.delta[i] - prev_delta[i]) / (t - prev_t);
  }
  m_.drive_torque = truth.drive_torque;
  const TwistEstimate odo = twistFromWheels(geom_, m_.delta, m_.V);
  m_.odometry = odo.twist;
  m_.odometry_residual = odo.residual;

  // Localisation: a noisy fix of the true pose now, kept in the history.
  Pose2 fix = truth.pose;
  if (o.pose_noise_xy > 0.0) {
    fix.x += o.pose_noise_xy * rng_.normal();
    fix.y += o.pose_noise_xy * rng_.normal();
  }
  if (o.pose_noise_yaw > 0.0) fix.yaw = wrapToPi(fix.yaw + o.pose_noise_yaw * rng_.normal());
  fix = {fix.x + faults_.pose_offset.x, fix.y + faults_.pose_offset.y,
         wrapToPi(fix.yaw + faults_.pose_offset.yaw)};
  if (!faults_.pose_dropout || history_.empty()) history_.push_back({t, fix});
  // The newest fix at least pose_latency old (the oldest one until the history is that long).
  std::size_t j = 0;
  for (std::size_t k = history_.size(); k-- > 0;) {
    if (history_[k].t <= t - o.pose_latency + 1e-9) {
      j = k;
      break;
    }
  }
  // Drop what no later step can need.
  if (j > 0) history_.erase(history_.begin(), history_.begin() + static_cast<std::ptrdiff_t>(j));
  m_.pose_fix = history_.front().fix;
  m_.pose_fix_t = history_.front().t;
  m_.t = t;
  first_ = false;
  return m_;
}

}  // namespace fourws::sim
