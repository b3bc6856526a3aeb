#pragma once
/// @file faults.hpp
/// Faults of the robot for test rigs: hardware that stops doing what it is told. Plant faults
/// act on the actuators and the ground (Plant::setFaults), sensor faults on the localisation
/// (Sensors::setFaults); a Fault names one of them and when it starts, as the command line's
/// `--fault KIND@T[:WHEEL]` does.
///
/// | kind          | from t on                                                         |
/// |---------------|-------------------------------------------------------------------|
/// | steer-stuck   | the wheel's steering motor holds the angle it has at t            |
/// | drive-lost    | the wheel's drive gives no torque: the wheel rolls freely         |
/// | pose-dropout  | no new pose fix for kPoseDropoutSeconds                           |
/// | pose-jump     | every later fix is offset by kPoseJumpMetres to the robot's left  |
/// |               | (at t) and kPoseJumpRadians, and stays offset                     |
/// | slippery      | the ground's friction drops to kSlipperyFrictionScale (MuJoCo only)|

#include <string>

#include "fourws/geometry.hpp"
#include "fourws/pose.hpp"

namespace fourws::sim {

enum class FaultKind { SteerStuck, DriveLost, PoseDropout, PoseJump, Slippery };

inline constexpr double kPoseDropoutSeconds = 1.0;
inline constexpr double kPoseJumpMetres = 0.3;
inline constexpr double kPoseJumpRadians = 0.17453292519943295;  // 10 deg
inline constexpr double kSlipperyFrictionScale = 1.0 / 3.0;

/// "steer-stuck", "drive-lost", "pose-dropout", "pose-jump", "slippery".
const char* toString(FaultKind kind);
/// @throws std::invalid_argument naming the value and the kinds.
FaultKind parseFaultKind(const std::string& name);
/// The kinds that act on one wheel (steer-stuck, drive-lost).
bool isWheelFault(FaultKind kind);
/// The kinds that act on the sensors (pose-dropout, pose-jump); the others act on the plant.
bool isSensorFault(FaultKind kind);

struct Fault {
  FaultKind kind = FaultKind::SteerStuck;
  double t = 0.0;  ///< s of run time (the plant's clock), >= 0
  int wheel = 0;   ///< 0..3 (wheels 1..4) for wheel faults; 0 otherwise
  /// @throws std::invalid_argument naming fault.t or fault.wheel.
  void validate() const;
};

/// `KIND@T[:WHEEL]`, T in seconds, WHEEL 1..4 (default 1; only for steer-stuck and
/// drive-lost), e.g. "steer-stuck@2.5:3", "pose-jump@4". @throws std::invalid_argument naming
/// the text and what is wrong.
Fault parseFault(const std::string& spec);
/// The spec parseFault reads back ("steer-stuck@2.5:3"; the wheel only for wheel faults).
std::string toString(const Fault& fault);

/// The actuator and ground faults a plant carries.
struct PlantFaults {
  PerWheel<bool> steer_stuck{};  ///< the steering holds the angle it had when the fault came
  PerWheel<bool> drive_lost{};   ///< no drive torque: the wheel rolls freely
  double friction_scale = 1.0;   ///< (0, 1]: of the ground's friction
  bool any() const;
  /// @throws std::invalid_argument naming friction_scale.
  void validate() const;
};

/// The localisation faults of the sensors.
struct SensorFaults {
  bool pose_dropout = false;  ///< no new fix is taken
  Pose2 pose_offset{};        ///< added to every fix (world frame x, y; yaw)
};

}  // namespace fourws::sim
