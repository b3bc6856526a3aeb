// Faults of the robot (issue 15): parsing, what each does to the plants and the sensors, and
// the closed loop: every fault kind on the MuJoCo plant detected and the robot stopped within
// the limits; no fault detected on any suite path without one, on both plants.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "fourws/config/robot_config.hpp"
#include "fourws/config/robot_plant.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/eval/fault_injector.hpp"
#include "fourws/eval/suite_paths.hpp"
#include "fourws/forward.hpp"
#include "fourws/sim/faults.hpp"
#include "fourws/sim/mujoco_plant.hpp"
#include "test_support/invalid_message.hpp"

using namespace fourws;
using namespace fourws::eval;

namespace {

std::vector<Pose2> suitePath(const std::string& name) {
  for (const auto& sp : analyticSuite(1, 3))
    if (sp.name == name) return sp.poses;
  ADD_FAILURE() << "no suite path " << name;
  return {};
}

TrackingRun runWith(config::PlantKind plant_kind, const std::string& path,
                    tracking::TrackerKind kind, std::vector<sim::Fault> faults,
                    double fault_share = 0.4) {
  const RobotConfig robot = RobotConfig::paper();
  tracking::TrackerConfig config = robot.trackerConfig();
  config.solver.max_cpu_time = 60.0;  // no fallbacks from a slow (sanitizer) build
  const auto ref = tracking::ReferenceTrajectory::fromPath(suitePath(path), config);
  for (sim::Fault& f : faults) f.t = fault_share * ref.duration();
  auto tracker = tracking::makeTracker(kind, config, ref);
  RunOptions o;
  o.seed = 1;
  o.sensors = sim::SensorOptions::defaults();
  o.faults = faults;
  const std::unique_ptr<sim::Plant> plant =
      config::makePlant(plant_kind, robot, robot.actuators(), 1);
  return runTracking(*tracker, ref, config, *plant, o);
}

}  // namespace

TEST(Faults, ParseReadsEveryKindAndRejectsBadSpecs) {
  const sim::Fault f = sim::parseFault("steer-stuck@2.5:3");
  EXPECT_EQ(f.kind, sim::FaultKind::SteerStuck);
  EXPECT_DOUBLE_EQ(f.t, 2.5);
  EXPECT_EQ(f.wheel, 2);
  EXPECT_EQ(sim::toString(f), "steer-stuck@2.5:3");
  EXPECT_EQ(sim::parseFault("drive-lost@0").wheel, 0);  // wheel 1 by default
  for (const char* k : {"pose-dropout", "pose-jump", "slippery"})
    EXPECT_EQ(sim::toString(sim::parseFault(std::string(k) + "@1").kind), std::string(k));
  for (const char* bad : {"steer-stuck", "stuck@1", "pose-jump@-1", "pose-jump@nan",
                          "pose-jump@1:2", "drive-lost@1:5", "drive-lost@1:", "drive-lost@x",
                          "@1", ""}) {
    const std::string m = invalidMessage([&] { sim::parseFault(bad); });
    EXPECT_NE(m.find("fault \"" + std::string(bad) + "\""), std::string::npos) << bad << ": " << m;
  }
  sim::Fault w;
  w.kind = sim::FaultKind::PoseJump;
  w.wheel = 2;
  EXPECT_NE(invalidMessage([&] { w.validate(); }).find("fault.wheel"), std::string::npos);
  EXPECT_NE(invalidMessage([&] { FaultInjector({w}); }).find("fault1"), std::string::npos);
}

// A stuck steering holds the angle it had, whatever is commanded; reset() clears it.
TEST(Faults, StuckSteeringHoldsItsAngleOnBothPlants) {
  const RobotConfig robot = RobotConfig::paper();
  for (config::PlantKind kind : {config::PlantKind::Kinematic, config::PlantKind::Mujoco}) {
    auto plant = config::makePlant(kind, robot, sim::ActuatorModel::ideal(), 1);
    const PerWheel<double> turned{0.3, 0.3, 0.3, 0.3};
    for (int k = 0; k < 50; ++k) plant->step(turned, {0.2, 0.2, 0.2, 0.2}, 0.02);
    sim::PlantFaults f;
    f.steer_stuck[1] = true;
    plant->setFaults(f);
    const double held = plant->state().wheels[1].delta;
    for (int k = 0; k < 50; ++k) plant->step({-0.3, -0.3, -0.3, -0.3}, {0.2, 0.2, 0.2, 0.2}, 0.02);
    EXPECT_NEAR(plant->state().wheels[1].delta, held, 0.01) << plant->name();
    EXPECT_NEAR(plant->state().wheels[0].delta, -0.3, 0.02) << plant->name();
    plant->reset({0, 0, 0}, {});
    EXPECT_FALSE(plant->faults().any());
    for (int k = 0; k < 50; ++k) plant->step(turned, {0.0, 0.0, 0.0, 0.0}, 0.02);
    EXPECT_NEAR(plant->state().wheels[1].delta, 0.3, 0.02) << plant->name();
  }
}

// A lost drive: on the kinematic plant the wheel rolls with the body the other three drive
// (no slip along or across it); on MuJoCo its torque is 0.
TEST(Faults, LostDriveRollsFreely) {
  const RobotConfig robot = RobotConfig::paper();
  sim::PlantFaults f;
  f.drive_lost[3] = true;
  sim::KinematicPlant kin(robot.geometry, sim::ActuatorModel::ideal());
  kin.setFaults(f);
  // Commands that disagree: wheel 4 asked for 0 while the others drive 0.5 m/s forward.
  for (int k = 0; k < 50; ++k) kin.step({0, 0, 0, 0}, {0.5, 0.5, 0.5, 0.0}, 0.02);
  EXPECT_NEAR(kin.state().wheels[3].V, 0.5, 1e-6);
  EXPECT_NEAR(kin.state().twist.vx, 0.5, 1e-6);
  EXPECT_NEAR(kin.simulator().state().slip_residual, 0.0, 1e-9);
  EXPECT_TRUE(std::isnan(kin.state().drive_torque[0]));  // no forces in this model

  auto mj = config::makePlant(config::PlantKind::Mujoco, robot, sim::ActuatorModel::ideal(), 1);
  for (int k = 0; k < 25; ++k) mj->step({0, 0, 0, 0}, {0.5, 0.5, 0.5, 0.5}, 0.02);
  mj->setFaults(f);
  double others = 0.0;
  for (int k = 0; k < 25; ++k) {
    mj->step({0, 0, 0, 0}, {0.0, 0.0, 0.0, 0.0}, 0.02);  // braking: the others must pull
    EXPECT_EQ(mj->state().drive_torque[3], 0.0);
    others = std::max(others, std::abs(mj->state().drive_torque[0]));
  }
  EXPECT_GT(others, 0.5);
}

TEST(Faults, SlipperyNeedsFriction) {
  const RobotConfig robot = RobotConfig::paper();
  sim::PlantFaults f;
  f.friction_scale = sim::kSlipperyFrictionScale;
  sim::KinematicPlant kin(robot.geometry, sim::ActuatorModel::ideal());
  EXPECT_NE(invalidMessage([&] { kin.setFaults(f); }).find("friction_scale"), std::string::npos);
  EXPECT_FALSE(kin.faults().any());  // unchanged
  sim::Fault slippery{sim::FaultKind::Slippery, 1.0, 0};
  EXPECT_NE(invalidMessage([&] { FaultInjector({slippery}).requireSupported(kin); })
                .find("slippery@1"),
            std::string::npos);
  f.friction_scale = 0.0;
  auto mj = config::makePlant(config::PlantKind::Mujoco, robot, sim::ActuatorModel::ideal(), 1);
  EXPECT_NE(invalidMessage([&] { mj->setFaults(f); }).find("friction_scale"), std::string::npos);
}

// On a third of the friction, braking at 2.5 m/s^2 slides: the tyres' utilization (against the
// lowered friction) reaches 1 where it stays near a half on the dry floor (mu 0.6).
TEST(Faults, SlipperyFloorLowersTheGrip) {
  const RobotConfig robot = RobotConfig::paper();
  sim::ActuatorModel act = robot.actuators();
  act.limits.drive_accel_max = 2.5;
  double worst[2] = {0.0, 0.0};
  for (int wet = 0; wet < 2; ++wet) {
    auto mj = config::makePlant(config::PlantKind::Mujoco, robot, act, 1);
    if (wet) {
      sim::PlantFaults f;
      f.friction_scale = sim::kSlipperyFrictionScale;
      mj->setFaults(f);
    }
    for (int k = 0; k < 60; ++k) mj->step({0, 0, 0, 0}, {1.0, 1.0, 1.0, 1.0}, 0.02);
    for (int k = 0; k < 30; ++k) {
      mj->step({0, 0, 0, 0}, {0.0, 0.0, 0.0, 0.0}, 0.02);
      for (const auto& c : mj->state().contact) worst[wet] = std::max(worst[wet], c.utilization);
    }
  }
  EXPECT_LT(worst[0], 0.7);
  EXPECT_GT(worst[1], 0.95);
}

TEST(Faults, SensorsDropAndShiftTheFixes) {
  const RobotGeometry geom = RobotGeometry::paper();
  sim::Sensors sensors(geom, sim::SensorOptions::ideal());
  sim::PlantState st;
  st.t = 0.0;
  sensors.measure(st);
  sim::SensorFaults f;
  f.pose_dropout = true;
  sensors.setFaults(f);
  st.t = 0.5;
  st.pose = {1.0, 0.0, 0.0};
  EXPECT_EQ(sensors.measure(st).pose_fix_t, 0.0);  // the last fix before the dropout
  f = {};
  f.pose_offset = {0.0, 0.3, 0.1};
  sensors.setFaults(f);
  st.t = 1.0;
  const sim::Measurement& m = sensors.measure(st);
  EXPECT_EQ(m.pose_fix_t, 1.0);
  EXPECT_DOUBLE_EQ(m.pose_fix.y, 0.3);
  EXPECT_DOUBLE_EQ(m.pose_fix.yaw, 0.1);
  sensors.reset();
  EXPECT_FALSE(sensors.faults().pose_dropout);
}

// The injector ends a dropout after kPoseDropoutSeconds and offsets a jump to the robot's left.
TEST(Faults, InjectorAppliesTheScriptInTime) {
  const RobotConfig robot = RobotConfig::paper();
  sim::KinematicPlant plant(robot.geometry, sim::ActuatorModel::ideal(), {}, {0, 0, kPi / 2});
  sim::Sensors sensors(robot.geometry, sim::SensorOptions::ideal());
  FaultInjector inj({{sim::FaultKind::PoseJump, 2.0, 0}, {sim::FaultKind::PoseDropout, 1.0, 0},
                     {sim::FaultKind::SteerStuck, 0.5, 3}});
  EXPECT_DOUBLE_EQ(*inj.firstTime(), 0.5);
  inj.apply(0.4, plant, sensors);
  EXPECT_FALSE(plant.faults().steer_stuck[3]);
  inj.apply(0.5, plant, sensors);
  EXPECT_TRUE(plant.faults().steer_stuck[3]);
  inj.apply(1.0, plant, sensors);
  EXPECT_TRUE(sensors.faults().pose_dropout);
  inj.apply(1.98, plant, sensors);
  EXPECT_TRUE(sensors.faults().pose_dropout);
  inj.apply(2.0, plant, sensors);
  EXPECT_FALSE(sensors.faults().pose_dropout);
  // Facing +y, the robot's left is -x.
  EXPECT_NEAR(sensors.faults().pose_offset.x, -sim::kPoseJumpMetres, 1e-12);
  EXPECT_NEAR(sensors.faults().pose_offset.y, 0.0, 1e-12);
  EXPECT_NEAR(sensors.faults().pose_offset.yaw, sim::kPoseJumpRadians, 1e-12);
}

// Every fault kind on the MuJoCo plant, figure eight, both optimizing trackers: detected with
// the right result, the robot at rest within 1 s of the fault and less than 0.5 m after it,
// no command breaking a limit (the independent audit), the run not finished.
TEST(Faults, EveryFaultOnMujocoIsDetectedAndStopsTheRobot) {
  struct Expect {
    sim::Fault fault;
    const char* result;
  };
  const Expect cases[] = {{{sim::FaultKind::SteerStuck, 0.0, 0}, "error_actuator"},
                          {{sim::FaultKind::DriveLost, 0.0, 0}, "error_actuator"},
                          {{sim::FaultKind::PoseDropout, 0.0, 0}, "error_localization"},
                          {{sim::FaultKind::PoseJump, 0.0, 0}, "error_localization"}};
  for (tracking::TrackerKind kind : {tracking::TrackerKind::Ipopt, tracking::TrackerKind::Nlopt})
    for (const Expect& e : cases) {
      const TrackingRun run = runWith(config::PlantKind::Mujoco, "figure_eight", kind, {e.fault});
      const FaultReport& f = run.fault;
      const std::string what = std::string(tracking::toString(kind)) + " " + sim::toString(e.fault.kind);
      ASSERT_TRUE(f.t.has_value()) << what;
      EXPECT_TRUE(f.detected) << what;
      EXPECT_EQ(f.result, e.result) << what;
      EXPECT_GE(f.detected_at, *f.t) << what;
      EXPECT_TRUE(f.stopped) << what;
      EXPECT_LE(f.stopped_at - *f.t, 1.0) << what;
      EXPECT_LT(f.distance_after, 0.5) << what;
      EXPECT_EQ(run.metrics.limit_violations, 0) << what;
      EXPECT_FALSE(run.metrics.finished) << what;
    }
}

// The kinematic plant: the same faults but slippery (no friction there); a lost drive has no
// torque to show and rolls with the body, so it is not detected there (docs/faults.md).
TEST(Faults, KinematicPlantFaultsAreDetectedButTheLostDrive) {
  for (sim::FaultKind k : {sim::FaultKind::SteerStuck, sim::FaultKind::PoseDropout,
                           sim::FaultKind::PoseJump}) {
    const TrackingRun run =
        runWith(config::PlantKind::Kinematic, "figure_eight", tracking::TrackerKind::Nlopt, {{k, 0.0, 0}});
    EXPECT_TRUE(run.fault.detected) << sim::toString(k);
    EXPECT_TRUE(run.fault.stopped) << sim::toString(k);
    EXPECT_EQ(run.metrics.limit_violations, 0) << sim::toString(k);
  }
  const TrackingRun lost = runWith(config::PlantKind::Kinematic, "figure_eight",
                                   tracking::TrackerKind::Nlopt, {{sim::FaultKind::DriveLost, 0.0, 0}});
  EXPECT_FALSE(lost.fault.detected);
  EXPECT_TRUE(lost.metrics.finished);
}

// No false alarm: every analytic suite path, every tracker, both plants, default sensors. The
// optimizing trackers raise none. The baselines (direct, swerve) may truly leave the path
// (direct: 25 cm on the MuJoCo figure eight); a divergence they are stopped for must then be
// one of the truth too: beyond 90 % of the bound on the true pose before the detection.
class NoFalseAlarm
    : public ::testing::TestWithParam<std::tuple<config::PlantKind, tracking::TrackerKind>> {};

TEST_P(NoFalseAlarm, OnAnySuitePath) {
  const auto [plant, kind] = GetParam();
  const tracking::FaultDetectionSettings bounds;
  const bool optimizing =
      kind == tracking::TrackerKind::Ipopt || kind == tracking::TrackerKind::Nlopt;
  for (const SuitePath& p : analyticSuite(1, 3)) {
    const TrackingRun run = runWith(plant, p.name, kind, {});
    EXPECT_FALSE(run.fault.t.has_value());
    if (!run.fault.detected) continue;
    const std::string what = p.name + ": " + run.fault.result + " (" + run.fault.check +
                             ", wheel " + std::to_string(run.fault.wheel + 1) + ", " +
                             std::to_string(run.fault.value) + " > " +
                             std::to_string(run.fault.bound) + ") at " +
                             std::to_string(run.fault.detected_at) + " s";
    EXPECT_FALSE(optimizing) << what;
    ASSERT_EQ(run.fault.result, "error_diverged") << what;
    double cross = 0.0, heading = 0.0;
    for (const RunSample& s : run.samples) {
      if (s.t > run.fault.detected_at) break;
      cross = std::max(cross, s.cross_track);
      heading = std::max(heading, std::abs(s.heading_error));
    }
    EXPECT_TRUE(cross > 0.9 * bounds.max_cross_track || heading > 0.9 * bounds.max_heading_error)
        << what << ": true max cross-track " << cross << " m, heading " << heading << " rad";
  }
}

INSTANTIATE_TEST_SUITE_P(
    BothPlantsAllTrackers, NoFalseAlarm,
    ::testing::Combine(::testing::Values(config::PlantKind::Kinematic, config::PlantKind::Mujoco),
                       ::testing::Values(tracking::TrackerKind::Ipopt, tracking::TrackerKind::Nlopt,
                                         tracking::TrackerKind::Direct,
                                         tracking::TrackerKind::Swerve)),
    [](const auto& info) {
      return std::string(std::get<0>(info.param) == config::PlantKind::Mujoco ? "Mujoco" : "Kinematic") +
             "_" + tracking::toString(std::get<1>(info.param));
    });
