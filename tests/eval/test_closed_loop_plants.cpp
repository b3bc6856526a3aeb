// The closed loop on both plants behind the Plant seam, the tracker seeing measurements
// (sim::Sensors + tracking::PoseEstimator), never the truth: the plants agree where the
// kinematic model holds and part where physics says they must (issue 10).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "fourws/config/robot_config.hpp"
#include "fourws/config/robot_plant.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/eval/suite_paths.hpp"
#include "test_support/invalid_message.hpp"

using namespace fourws;
using namespace fourws::eval;

namespace {

std::vector<Pose2> suitePath(const std::string& name) {
  for (const auto& sp : analyticSuite(1, 0))
    if (sp.name == name) return sp.poses;
  ADD_FAILURE() << "no suite path " << name;
  return {};
}

struct RunSetup {
  RobotConfig robot = RobotConfig::paper();
  sim::ActuatorModel actuators = RobotConfig::paper().actuators();
  sim::SensorOptions sensors = sim::SensorOptions::defaults();
};

TrackingRun runOn(config::PlantKind kind, const std::string& path, const RunSetup& s,
                  tracking::TrackerKind tracker_kind = tracking::TrackerKind::Nlopt,
                  std::uint64_t seed = 1) {
  tracking::TrackerConfig config = s.robot.trackerConfig();
  config.solver.max_cpu_time = 60.0;  // no fallbacks from a slow (sanitizer) build
  const auto ref = tracking::ReferenceTrajectory::fromPath(suitePath(path), config);
  auto tracker = tracking::makeTracker(tracker_kind, config, ref);
  RunOptions o;
  o.seed = seed;
  o.sensors = s.sensors;
  const std::unique_ptr<sim::Plant> plant = config::makePlant(kind, s.robot, s.actuators, seed);
  return runTracking(*tracker, ref, config, *plant, o);
}

// Low speed (v_max 0.3 m/s), ideal actuators and sensors: on the circle the MuJoCo robot
// drives where the kinematic one does, within 1 cm at every step, and both track it to
// within millimetres.
TEST(ClosedLoopPlants, AgreeAtLowSpeed) {
  RunSetup s;
  s.robot.limits.v_max = 0.3;
  s.actuators = sim::ActuatorModel::ideal();
  s.sensors = sim::SensorOptions::ideal();
  for (const char* path : {"circle_1m", "crab_lane_change"}) {
    const TrackingRun kin = runOn(config::PlantKind::Kinematic, path, s);
    const TrackingRun mj = runOn(config::PlantKind::Mujoco, path, s);
    EXPECT_TRUE(kin.metrics.finished) << path;
    EXPECT_TRUE(mj.metrics.finished) << path;
    EXPECT_LT(kin.metrics.rms_cross_track, 0.002) << path;
    EXPECT_LT(mj.metrics.rms_cross_track, 0.002) << path;
    EXPECT_EQ(mj.metrics.limit_violations, 0) << path;
    EXPECT_LT(mj.metrics.friction_utilization_max, 0.5) << path;
    EXPECT_GT(mj.metrics.friction_utilization_max, 0.0) << path;  // it has contacts
    EXPECT_EQ(kin.metrics.friction_utilization_max, 0.0) << path;
    const std::size_t n = std::min(kin.samples.size(), mj.samples.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < n; ++k)
      worst = std::max(worst, std::hypot(kin.samples[k].pose.x - mj.samples[k].pose.x,
                                         kin.samples[k].pose.y - mj.samples[k].pose.y));
    EXPECT_LT(worst, 0.01) << path;
  }
}

// The default sensors: what the tracker gets is not the truth (the estimate is off by
// millimetres, the encoders read in steps), the error is measured on the truth, and the run
// still tracks within the goals.
TEST(ClosedLoopPlants, TrackerSeesMeasurementsNotTheTruth) {
  const RunSetup s;
  const TrackingRun r = runOn(config::PlantKind::Kinematic, "figure_eight", s);
  EXPECT_TRUE(r.metrics.finished);
  EXPECT_GT(r.metrics.max_pose_error, 0.5e-3);
  EXPECT_LT(r.metrics.rms_pose_error, 3e-3);
  long differs = 0;
  for (const RunSample& smp : r.samples) {
    differs += smp.measured.delta[0] != smp.delta[0];
    EXPECT_EQ(smp.measured.t, smp.t);
  }
  EXPECT_GT(differs, static_cast<long>(r.samples.size()) / 2);
  EXPECT_LT(r.metrics.rms_cross_track, 0.01);
  EXPECT_LT(r.metrics.max_cross_track, 0.03);
  EXPECT_EQ(r.metrics.limit_violations, 0);
}

// Ideal sensors are the truth: the tracker's input equals the plant's state.
TEST(ClosedLoopPlants, IdealSensorsAreTheTruth) {
  RunSetup s;
  s.sensors = sim::SensorOptions::ideal();
  const TrackingRun r = runOn(config::PlantKind::Mujoco, "corner_90", s);
  for (const RunSample& smp : r.samples) {
    ASSERT_EQ(smp.measured.pose.x, smp.pose.x);
    ASSERT_EQ(smp.measured.pose.yaw, smp.pose.yaw);
    ASSERT_EQ(smp.measured.delta[2], smp.delta[2]);
  }
  EXPECT_EQ(r.metrics.max_pose_error, 0.0);
}

// An icy floor (mu_ground 0.05 against the tracker's mu 0.6): the circle's 0.9 m/s on 1 m
// asks 0.81 m/s^2 of lateral acceleration, more than mu_ground g = 0.49 m/s^2, so the tyres
// reach their friction limit and the robot slides off the path, which no kinematic plant can
// show (it tracks the same run within millimetres). Fault detection is off to measure the
// slide; with it on, the slide (the pose moving unlike the wheels) stops the run.
TEST(ClosedLoopPlants, SlipperyFloorSlidesWhereTheKinematicPlantCannot) {
  RunSetup s;
  s.sensors = sim::SensorOptions::ideal();
  s.robot.dynamics.mu_ground = 0.05;
  const TrackingRun detected = runOn(config::PlantKind::Mujoco, "circle_1m", s);
  EXPECT_EQ(detected.fault.result, "error_diverged");
  EXPECT_TRUE(detected.fault.stopped);
  s.robot.tuning.faults.enabled = false;
  const TrackingRun kin = runOn(config::PlantKind::Kinematic, "circle_1m", s);
  const TrackingRun mj = runOn(config::PlantKind::Mujoco, "circle_1m", s);
  EXPECT_LT(kin.metrics.max_cross_track, 0.005);
  EXPECT_GT(mj.metrics.friction_utilization_max, 0.99);
  EXPECT_GT(mj.metrics.friction_utilization_p99, 0.99);
  EXPECT_GT(mj.metrics.slip_angle_max, 0.05);
  EXPECT_GT(mj.metrics.max_cross_track, 0.02);
  EXPECT_GT(mj.metrics.max_cross_track, 5.0 * kin.metrics.max_cross_track);
}

// Cornering slip (tracker.slip_compensation_time): on MuJoCo the tyres drift outwards in a
// steady turn, which the program's kinematic model does not see, so without the compensation
// the robot drives the circle with a steady outward offset (both programs). Measured, NLopt
// and Ipopt alike (the short program),
// mean radius error over the second half without / with the compensation: ideal sensors 0.585
// / -0.015 mm (RMS cross-track 0.61 / 0.26 mm); default sensors 1.17 / 0.62 mm (RMS 1.28 /
// 0.94 mm): there it takes away what the tracker measures, and the estimate itself misses
// part of the drift (the 20 ms old pose is brought forward by odometry, which does not see
// the slip).
TEST(ClosedLoopPlants, SlipCompensationTakesTheOffsetOutOfASteadyTurn) {
  // The circle's centre is (0, 1), its radius 1 m (suite_paths.cpp).
  auto outward = [](const TrackingRun& r) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t k = r.samples.size() / 2; k < r.samples.size(); ++k, ++n)
      sum += std::hypot(r.samples[k].pose.x, r.samples[k].pose.y - 1.0) - 1.0;
    return sum / n;
  };
  struct Program {
    tracking::TrackerKind kind;
    int horizon_steps;  // 0: the short program
  };
  for (const Program prog : {Program{tracking::TrackerKind::Nlopt, 0},
                             Program{tracking::TrackerKind::Ipopt, 0},
                             Program{tracking::TrackerKind::Ipopt, 11}}) {
    const tracking::TrackerKind kind = prog.kind;
    for (bool ideal : {true, false}) {
      RunSetup on;
      on.robot.tuning.solver.horizon_steps = prog.horizon_steps;
      if (ideal) on.sensors = sim::SensorOptions::ideal();
      ASSERT_GT(on.robot.tuning.slip_compensation_time, 0.0);
      RunSetup off = on;
      off.robot.tuning.slip_compensation_time = 0.0;
      const TrackingRun a = runOn(config::PlantKind::Mujoco, "circle_1m", off, kind);
      const TrackingRun b = runOn(config::PlantKind::Mujoco, "circle_1m", on, kind);
      const std::string name = std::string(tracking::toString(kind)) + " h" +
                               std::to_string(prog.horizon_steps) + (ideal ? ", ideal sensors" : "");
      EXPECT_TRUE(b.metrics.finished) << name;
      EXPECT_EQ(b.metrics.fallbacks, 0) << name;
      EXPECT_EQ(b.metrics.limit_violations, 0) << name;
      EXPECT_GT(outward(a), 0.4e-3) << name;
      EXPECT_LT(std::abs(outward(b)), (ideal ? 0.1 : 0.7) * outward(a)) << name;
      EXPECT_LT(b.metrics.rms_cross_track, 0.85 * a.metrics.rms_cross_track)
          << name << ": " << b.metrics.rms_cross_track << " m with the compensation, "
          << a.metrics.rms_cross_track << " m without";
    }
  }
}

TEST(ClosedLoopPlants, BadSensorOptionsNameTheField) {
  RunSetup s;
  s.sensors.pose_noise_yaw = -1.0;
  EXPECT_NE(invalidMessage([&] { runOn(config::PlantKind::Kinematic, "straight", s); })
                .find("pose_noise_yaw"),
            std::string::npos);
}

}  // namespace
