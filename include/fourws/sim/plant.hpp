#pragma once
/// @file plant.hpp
/// The seam between a controller and the robot it drives: one interface for the kinematic
/// Simulator (KinematicPlant: exact, fast, the controller's own model) and the MuJoCo rigid-body
/// plant (MujocoPlant: mass, tyres on a floor, servos; mujoco_plant.hpp).

#include <limits>
#include <memory>
#include <string_view>

#include "fourws/geometry.hpp"
#include "fourws/icr.hpp"
#include "fourws/maneuver.hpp"
#include "fourws/pose.hpp"
#include "fourws/sim/actuators.hpp"
#include "fourws/sim/faults.hpp"
#include "fourws/sim/simulator.hpp"

namespace fourws::sim {

/// Tyre-floor contact of one wheel. A plant without contact physics (KinematicPlant) leaves
/// every field at its zero default.
struct WheelContact {
  bool in_contact = false;
  /// Longitudinal slip speed, m/s: the tyre's rolling speed (spin rate x radius) minus the hub's
  /// ground speed along the wheel heading (> 0 when the wheel spins faster than it travels).
  double slip_speed = 0.0;
  /// Slip angle, rad: atan2(lateral, |longitudinal|) hub velocity in the wheel frame (> 0 when
  /// the wheel travels to the left of its heading); 0 below 1 cm/s of hub speed, where it is
  /// undefined (a wheel pivoting about its own contact point).
  double slip_angle = 0.0;
  double normal_force = 0.0;      ///< N, >= 0
  double tangential_force = 0.0;  ///< |friction force| in the ground plane, N
  /// tangential_force / (mu_ground x normal_force): 1 = at the friction limit; 0 without contact.
  double utilization = 0.0;
};

/// True state of a plant (what a perfect sensor would read), after the last step().
struct PlantState {
  double t = 0.0;                ///< s since reset
  Pose2 pose;                    ///< world pose of the body frame (kinematics.md)
  Twist twist;                   ///< body-frame twist of the body origin
  PerWheel<WheelState> wheels;   ///< actual steering angle, steering rate, ground speed V_i
  PerWheel<WheelContact> contact;
  /// Torque each drive motor applies to its wheel, N m (what a motor driver reports as its
  /// current); NaN where the plant has no forces (the kinematic plant).
  PerWheel<double> drive_torque{kNaN, kNaN, kNaN, kNaN};

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
};

/// A drivable 4WS4WD robot. Commands are the maneuver algorithm's (delta_i, V_i); each plant
/// shapes them through the same seeded actuator model (Actuators), so a command sequence and a
/// seed give the same setpoints on every plant. Not thread-safe; plants are independent.
/// @code
///   std::unique_ptr<fourws::sim::Plant> plant = std::make_unique<fourws::sim::KinematicPlant>(geom, act);
///   plant->reset({0, 0, 0}, cmd.delta);
///   for (int k = 0; k < 100; ++k) plant->step(cmd, 0.02);
///   const fourws::Pose2& p = plant->state().pose;
/// @endcode
class Plant {
 public:
  virtual ~Plant() = default;

  /// Back to t = 0 at `pose`, at rest, with the actual steering angles `start_delta`; the seeded
  /// noise stream restarts (the same reset and commands give the same run).
  /// @throws std::invalid_argument naming start.x/y/yaw or start_deltaN (outside the range).
  virtual void reset(const Pose2& pose, const PerWheel<double>& start_delta) = 0;

  /// Applies the commanded (delta_i, V_i) for control_dt seconds.
  /// @throws std::invalid_argument naming control_dt (not finite > 0), delta_cmdN or V_cmdN
  ///   (not finite); the state is unchanged then.
  virtual void step(const PerWheel<double>& delta_cmd, const PerWheel<double>& V_cmd,
                    double control_dt) = 0;
  /// Same with the maneuver algorithm's output (uses delta and V).
  void step(const WheelCommands& cmd, double control_dt) { step(cmd.delta, cmd.V, control_dt); }

  virtual const PlantState& state() const = 0;

  /// Actuator and ground faults from now on, for test rigs (faults.hpp), replacing the previous
  /// ones (PlantFaults{} clears them; so does reset()). A steering that sticks holds the actual
  /// angle it has at the call that sets it.
  /// @throws std::invalid_argument naming the field: friction_scale outside (0, 1], or a fault
  ///   the plant cannot model (the kinematic plant has no friction); the faults are unchanged.
  virtual void setFaults(const PlantFaults& faults) = 0;
  virtual const PlantFaults& faults() const = 0;

  /// "kinematic", "mujoco".
  virtual std::string_view name() const = 0;

 protected:
  Plant() = default;
  Plant(const Plant&) = default;
  Plant& operator=(const Plant&) = default;
};

/// The kinematic Simulator behind the Plant seam (the body follows the least-squares twist of
/// the actual wheel states, exact SE(2) integration). Contact fields stay zero; the Simulator's
/// slip residual is in simulator().state().
class KinematicPlant final : public Plant {
 public:
  /// Same arguments and exceptions as Simulator's constructor.
  KinematicPlant(const RobotGeometry& geom, const ActuatorModel& act,
                 const SimulatorOptions& opt = {}, const Pose2& start = {},
                 const PerWheel<double>& start_delta = {});

  using Plant::step;
  void reset(const Pose2& pose, const PerWheel<double>& start_delta) override;
  void step(const PerWheel<double>& delta_cmd, const PerWheel<double>& V_cmd,
            double control_dt) override;
  const PlantState& state() const override { return state_; }
  /// Simulator::setFaults.
  void setFaults(const PlantFaults& faults) override { sim_.setFaults(faults); }
  const PlantFaults& faults() const override { return sim_.faults(); }
  std::string_view name() const override { return "kinematic"; }

  const Simulator& simulator() const { return sim_; }

 private:
  void copyState();

  Simulator sim_;
  PlantState state_;
};

/// The slip the plant's actual wheel states force on a rigid body, m/s: the residual of the
/// forward problem (twistFromWheels, kinematics.md) on state().wheels. For a KinematicPlant the
/// largest over the last step's internal steps (SimState::slip_residual_max).
double wheelSlipResidual(const Plant& plant, const RobotGeometry& geom);

}  // namespace fourws::sim
