#pragma once
/// @file mujoco_plant.hpp
/// The physical plant: the robot as a MuJoCo rigid-body model with tyres on a floor, generated
/// in memory from RobotGeometry + Dynamics. MuJoCo itself stays inside the library (no MuJoCo
/// type here).

#include <cstdint>
#include <memory>
#include <string>

#include "fourws/sim/dynamics.hpp"
#include "fourws/sim/plant.hpp"

namespace fourws::sim {

/// How the servos are integrated (docs/plant.md compares them).
enum class MujocoServos {
  /// MJCF servos (position + velocity gains, torque limits) under MuJoCo's `implicit`
  /// integrator: the written model drives itself in any MuJoCo tool.
  Implicit,
  /// MuJoCo's `Euler` integrator, about twice as fast: each servo's velocity gain is joint
  /// damping (implicit in Euler), the plant applies the rest of the same servo law and its
  /// torque limit through plain motors (the written model then needs that controller).
  EulerDamped,
};

struct MujocoPlantOptions {
  std::uint64_t seed = 0;   ///< seeds the actuator model's biases and noise (Actuators)
  double timestep = 2e-3;   ///< s, > 0: longest physics step (docs/plant.md: how it was chosen)
  MujocoServos servos = MujocoServos::Implicit;
};

/// MJCF text of the robot: chassis (free joint), four steering hinges at the contact points of
/// kinematics.md limited to [steer_range_min, steer_range_max], four wheels with ellipsoid tyre
/// contacts, a ground plane with friction mu_ground, the servos as `servos` says; angles in
/// radians. What MujocoPlant loads, for writing out.
/// @throws std::invalid_argument naming the field (Dynamics::validate, the range, timestep).
std::string mujocoModelXml(const RobotGeometry& geom, const Dynamics& dyn, double steer_range_min,
                           double steer_range_max, double timestep,
                           MujocoServos servos = MujocoServos::Implicit);

/// What MuJoCo compiled from an MJCF file.
struct MujocoModelInfo {
  int bodies = 0;     ///< including the world body
  int joints = 0;
  int geoms = 0;
  int actuators = 0;
  double timestep = 0.0;  ///< s
};

/// Compiles the MJCF file at `path` with MuJoCo, as MuJoCo's own tools load it (mj_loadXML from
/// the file system), and discards the model: a check that a written model loads. Loads are
/// serialised with MujocoPlant's (one mutex).
/// @throws std::invalid_argument "PATH: MuJoCo rejected the model: ..." (MuJoCo's message;
///   also for a missing file).
MujocoModelInfo loadMujocoModelFile(const std::string& path);

/// The robot simulated by MuJoCo 2.2. Each physics step (<= timestep, dividing the control
/// period evenly) advances the shared actuator model (Actuators) and hands its wheel states to
/// MuJoCo's servos as setpoints: steering hinge angle delta_i (with the rate as feed-forward),
/// wheel spin rate V_i / wheel_radius. state() is read back from MuJoCo: pose and body twist
/// from the free joint, delta_i and its rate from the steering hinge, V_i = spin rate x radius,
/// tyre contact forces and slip of the same instant (one mj_forward after the last physics
/// step). The actuator setpoints are clamped to the steering range; the hinges carry the same
/// range as joint limits. Deterministic for a seed;
/// step() allocates nothing and never prints. MuJoCo 2.2 swaps its process-wide error handlers
/// while it compiles a model: the library serialises every model load (one mutex), so plants
/// may be constructed from several threads.
/// @code
///   fourws::sim::MujocoPlant plant(geom, fourws::sim::ActuatorModel::defaults(), fourws::sim::Dynamics{});
///   plant.reset({0, 0, 0}, cmd.delta);
///   for (int k = 0; k < 500; ++k) plant.step(cmd, 0.02);
///   double worst = plant.state().contact[0].utilization;
/// @endcode
class MujocoPlant final : public Plant {
 public:
  /// Starts at `start` at rest with the steering at `start_delta`.
  /// @throws std::invalid_argument naming the field: invalid actuators, dynamics or options,
  ///   a bad start; a model MuJoCo rejects (its message).
  MujocoPlant(const RobotGeometry& geom, const ActuatorModel& act, const Dynamics& dyn,
              const MujocoPlantOptions& opt = {}, const Pose2& start = {},
              const PerWheel<double>& start_delta = {});
  ~MujocoPlant() override;
  MujocoPlant(MujocoPlant&&) noexcept;
  MujocoPlant& operator=(MujocoPlant&&) noexcept;

  using Plant::step;
  void reset(const Pose2& pose, const PerWheel<double>& start_delta) override;
  /// Also @throws std::runtime_error when MuJoCo finds the simulation diverged (NaN or huge
  /// accelerations); the plant must be reset then.
  void step(const PerWheel<double>& delta_cmd, const PerWheel<double>& V_cmd,
            double control_dt) override;
  const PlantState& state() const override;
  /// A stuck steering: the servo's setpoint holds the hinge angle of the call (rate 0). A lost
  /// drive: the drive actuator's torque is 0 and the spin joint undamped, so the wheel rolls
  /// freely. friction_scale: of the floor's and the tyres' sliding friction (and of
  /// mu_ground in the contacts' utilization).
  void setFaults(const PlantFaults& faults) override;
  const PlantFaults& faults() const override;
  std::string_view name() const override { return "mujoco"; }

  const Dynamics& dynamics() const;
  const ActuatorModel& actuators() const;
  /// Effective constant steering bias of each wheel, rad (as Simulator::steeringBias).
  const PerWheel<double>& steeringBias() const;
  /// The MJCF the plant was built from.
  const std::string& modelXml() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fourws::sim
