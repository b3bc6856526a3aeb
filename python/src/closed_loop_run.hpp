#pragma once
// The closed loop behind track() and replay(): the one call of eval::runTracking in the
// bindings, so that a change of its options (plant kind, sensors) is adapted here only.

#include <cstdint>
#include <string>

#include "fourws/config/robot_config.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/tracking/reference_trajectory.hpp"
#include "fourws/tracking/tracker.hpp"

namespace fourws::python {

struct TrackSettings {
  std::string plant = "mujoco";        ///< "kinematic" or "mujoco"
  std::string sensors = "default";     ///< "ideal" or "default" (sim::SensorPreset)
  std::string actuators = "robot";     ///< robot, default or ideal (actuatorsArg)
  std::uint64_t seed = 0;
  double time_limit = 0.0;             ///< s; 0: 2 x duration + 10 s
};

/// Runs `tracker` on the plant of `settings` along `reference`, from its first pose at rest.
/// The tracker sees the plant through the sensors of `settings` (seeded with its seed).
/// @throws std::invalid_argument naming the setting (plant, sensors, actuators, time_limit).
eval::TrackingRun runTrack(tracking::Tracker& tracker, const tracking::ReferenceTrajectory& reference,
                           const RobotConfig& robot, const tracking::TrackerConfig& config,
                           const TrackSettings& settings);

}  // namespace fourws::python
