#pragma once
/// @file simulator.hpp
/// A drivable 4WS4WD robot: actuators that take time, wheels that fight and slip.

#include <cstdint>

#include "fourws/forward.hpp"
#include "fourws/geometry.hpp"
#include "fourws/icr.hpp"
#include "fourws/maneuver.hpp"
#include "fourws/pose.hpp"
#include "fourws/sim/actuator_model.hpp"
#include "fourws/sim/actuators.hpp"
#include "fourws/sim/faults.hpp"

namespace fourws::sim {

/// State of the simulated robot.
struct SimState {
  double t = 0.0;                ///< s
  Pose2 pose;                    ///< world pose of the body frame
  PerWheel<WheelState> wheels;   ///< actual wheel states
  /// Body twist of the last internal step: the least-squares solution of the forward problem
  /// for the actual wheel states (twistFromWheels).
  Twist twist;
  /// twistFromWheels residual of the last internal step, m/s: the slip the wheels force.
  double slip_residual = 0.0;
  /// Largest slip_residual over the internal steps of the last step() call, m/s.
  double slip_residual_max = 0.0;
};

struct SimulatorOptions {
  double internal_dt = 1e-3;  ///< s, > 0: longest internal integration step
  std::uint64_t seed = 0;     ///< seeds the steering biases (steer_bias_sigma) and the noise
};

/// Simulated robot. Each internal step (<= internal_dt, dividing the control period evenly)
/// moves the actuators towards their targets (ActuatorModel, through Actuators), computes the body twist from the
/// actual wheel states by least squares (the forward problem, kinematics.md) and integrates it
/// with the exact SE(2) arc (fourws::integrate). step() allocates nothing.
/// @code
///   fourws::sim::Simulator sim(fourws::RobotGeometry::paper(), fourws::sim::ActuatorModel::defaults());
///   auto cmd = fourws::constrainedManeuver(sim.geometry(), motion);
///   for (int k = 0; k < 100; ++k) sim.step(cmd, 0.02);
///   double slip = sim.state().slip_residual;
/// @endcode
class Simulator {
 public:
  /// @param start        initial world pose.
  /// @param start_delta  initial actual steering angles (within the steering range).
  /// @throws std::invalid_argument naming the field: invalid actuators (ActuatorModel::validate),
  ///   internal_dt not finite > 0, a non-finite start pose, start_delta outside the range.
  Simulator(const RobotGeometry& geom, const ActuatorModel& act, const SimulatorOptions& opt = {},
            const Pose2& start = {}, const PerWheel<double>& start_delta = {});

  const SimState& state() const { return state_; }

  /// Applies the four commanded (delta_i, V_i) for control_dt seconds.
  /// @throws std::invalid_argument for control_dt not finite > 0 or a non-finite command.
  void step(const PerWheel<double>& delta_cmd, const PerWheel<double>& V_cmd, double control_dt);
  /// Same with the maneuver algorithm's output (uses delta and V).
  void step(const WheelCommands& cmd, double control_dt);

  const RobotGeometry& geometry() const { return geom_; }
  const ActuatorModel& actuators() const { return actuators_.model(); }
  const SimulatorOptions& options() const { return opt_; }
  /// Effective constant steering bias of each wheel (steer_bias plus the drawn part), rad.
  const PerWheel<double>& steeringBias() const { return actuators_.steeringBias(); }

  /// Actuator faults from now on (faults.hpp): a stuck steering holds the actual angle it has
  /// now; a wheel without drive rolls freely: it constrains the body only across its heading
  /// and its speed is the body's velocity at its contact point along it.
  /// @throws std::invalid_argument for friction_scale != 1 (no friction in this model).
  void setFaults(const PlantFaults& faults);
  const PlantFaults& faults() const { return faults_; }

 private:
  /// The body twist of the actual wheel states when some drives are lost (least squares of
  /// the driven wheels' velocities and every wheel's lateral constraint); sets the free
  /// wheels' speeds and the residual.
  TwistEstimate freeWheelTwist();
  bool anyDriveLost() const;

  PlantFaults faults_;
  PerWheel<double> stuck_delta_{};
  RobotGeometry geom_;
  Actuators actuators_;  // validates the model and draws the biases first
  SimulatorOptions opt_;
  SimState state_;
};

}  // namespace fourws::sim
