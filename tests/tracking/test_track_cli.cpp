// `fourws track` end to end (without the plot) and the path CSV reader's errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli_parse.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/tracking/reference_trajectory.hpp"
#include "commands.hpp"
#include "track_run.hpp"

namespace fs = std::filesystem;

namespace {

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fourws_track_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file.string();
}

std::string errorOf(const std::string& file, bool strict = false) {
  try {
    fourws::cli::readTrackPath(file, fourws::tracking::TrackerConfig{}, strict);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

int runCli(std::vector<std::string> args) {
  CLI::App app;
  CLI::App* bench = app.add_subcommand("bench");
  int code = 0;
  fourws::cli::addTrackingCommands(app, *bench, code);
  std::vector<const char*> argv{"fourws"};
  for (const auto& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
  return code;
}

}  // namespace

TEST(TrackPath, ReadsColumnsInAnyOrderWithOptionalTimeAndWarnsOfExtraOnes) {
  const fs::path d = tempDir("read");
  const fourws::tracking::TrackerConfig config;
  const auto p = fourws::cli::readTrackPath(
      write(d / "p.csv", "yaw,x,extra,y\n0,0,a,0\n0.1,1,b,2\n"), config, false);
  ASSERT_EQ(p.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(p.poses[1].x, 1.0);
  EXPECT_DOUBLE_EQ(p.poses[1].y, 2.0);
  EXPECT_DOUBLE_EQ(p.poses[1].yaw, 0.1);
  EXPECT_TRUE(p.times.empty());
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("'extra' ignored"), std::string::npos) << p.warnings[0];
  const auto q =
      fourws::cli::readTrackPath(write(d / "q.csv", "x,y,yaw,t\n0,0,0,0\n1,0,0,2\n"), config, false);
  ASSERT_EQ(q.times.size(), 2u);
  EXPECT_DOUBLE_EQ(q.times[1], 2.0);
  // Untimed waypoints may be far apart (the reference gives them time); no glitch limit.
  const auto w = fourws::cli::readTrackPath(write(d / "w.csv", "x,y,yaw\n0,0,0\n20,0,3\n"), config,
                                            false);
  EXPECT_EQ(w.poses.size(), 2u);
}

TEST(TrackPath, ErrorsNameFileLineAndField) {
  const fs::path d = tempDir("errors");
  const std::string bad = write(d / "bad.csv", "x,y,yaw\n0,0,0\n1,zz,0\n");
  EXPECT_EQ(errorOf(bad), bad + ":3: field 'y' (column 2): 'zz' is not a number");
  const std::string missing = write(d / "missing.csv", "x,y,yaw\n0,0,0\n1,2\n");
  EXPECT_EQ(errorOf(missing), missing + ":3: 2 fields, the header (line 1) has 3");
  const std::string header = write(d / "header.csv", "x,y\n0,0\n");
  EXPECT_NE(errorOf(header).find("no column 'yaw'"), std::string::npos);
  const std::string time = write(d / "time.csv", "x,y,yaw,t\n0,0,0,1\n1,0,0,1\n");
  EXPECT_NE(errorOf(time).find(time + ":3: field 't' (column 4): '1' repeats the time of line 2"),
            std::string::npos)
      << errorOf(time);
  // Timed rows faster than the robot (v_max 1 m/s, +10 %): 5 m in 1 s.
  const std::string fast = write(d / "fast.csv", "x,y,yaw,t\n0,0,0,0\n5,0,0,1\n");
  EXPECT_NE(errorOf(fast).find(fast + ":3: a jump from line 2"), std::string::npos) << errorOf(fast);
  const std::string extra = write(d / "extra.csv", "x,y,yaw,v\n0,0,0,1\n1,0,0,1\n");
  EXPECT_EQ(errorOf(extra), "");
  EXPECT_NE(errorOf(extra, true).find(extra + ":1: header column 4: unknown column 'v'"),
            std::string::npos);
  EXPECT_NE(errorOf(write(d / "empty.csv", "")).find("empty"), std::string::npos);
  EXPECT_NE(errorOf(write(d / "one.csv", "x,y,yaw\n0,0,0\n")), "");
  EXPECT_NE(errorOf((d / "nope.csv").string()).find("cannot open"), std::string::npos);
  EXPECT_NE(errorOf(write(d / "nan.csv", "x,y,yaw\n0,0,0\nnan,0,0\n")).find(":3: field 'x'"),
            std::string::npos);
}

TEST(TrackCommand, WritesTheRunFolder) {
  const fs::path d = tempDir("run");
  std::string csv = "x,y,yaw\n";
  for (int k = 0; k <= 100; ++k) csv += std::to_string(0.01 * k) + ",0,0\n";
  const std::string path = write(d / "line.csv", csv);
  const fs::path out = d / "run";
  const int code = runCli({"track", "--path", path, "--tracker", "nlopt", "--out", out.string(),
                           "--no-plot", "--quiet", "--seed", "4"});
  EXPECT_EQ(code, fourws::cli::kExitOk);
  for (const char* f : {"trajectory.csv", "commands.csv", "measurements.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream js(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(js);
  // The defaults: the physical plant, seen through the default sensors (cli-and-formats.md).
  EXPECT_EQ(j["plant"], "mujoco");
  EXPECT_EQ(j["sensors"], "default");
  EXPECT_DOUBLE_EQ(j["sensor_model"]["pose_latency"].get<double>(), 0.02);
  EXPECT_GT(j["metrics"]["friction_utilization_max"].get<double>(), 0.0);
  EXPECT_GT(j["metrics"]["max_pose_error"].get<double>(), 0.0);
  {
    // measurements.csv: the trajectory's columns, then the steering rates.
    std::ifstream me(out / "measurements.csv"), tj(out / "trajectory.csv");
    std::string mh, th;
    std::getline(me, mh);
    std::getline(tj, th);
    const std::string state = "t,x,y,yaw,vx,vy,omega,slip,cross_track,heading_error,delta1,delta2,"
                              "delta3,delta4,V1,V2,V3,V4";
    EXPECT_EQ(mh, state + ",delta_rate1,delta_rate2,delta_rate3,delta_rate4,pose_age,"
                          "drive_torque1,drive_torque2,drive_torque3,drive_torque4");
    EXPECT_EQ(th.rfind(state + ",slip_speed1", 0), 0u);
  }
  for (const char* k : {"L", "W", "v_max", "mu", "g", "steer_rate_max", "dt"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(j["metrics"]["finished"].get<bool>());
  EXPECT_LT(j["metrics"]["max_cross_track"].get<double>(), 0.01);
  // The honest figures (docs/metrics.md).
  const nlohmann::json& m = j["metrics"];
  for (const char* k : {"clamped_share", "clamp_max_delta_change", "clamp_max_speed_change",
                        "reference_ratio", "completion_ratio", "solver_steps",
                        "final_position_error", "tracker_finished"})
    EXPECT_TRUE(m.contains(k)) << k;
  for (const char* k : {"range", "speed", "friction", "steer_rate", "steer_accel", "lead",
                        "drive_accel"}) {
    EXPECT_EQ(m["violations"][k].get<long>(), 0) << k;
    EXPECT_TRUE(m["violation_worst_excess"].contains(k)) << k;
  }
  EXPECT_GT(m["solver_steps"].get<long>(), 0);
  EXPECT_GT(m["reference_ratio"].get<double>(), 0.0);
  // The full-limit bound is shorter than the reference (reference_margin 0.9).
  EXPECT_GT(m["completion_ratio"].get<double>(), m["reference_ratio"].get<double>());
  std::ifstream tr(out / "trajectory.csv");
  std::string head;
  std::getline(tr, head);
  EXPECT_EQ(head.rfind("t,x,y,yaw,vx,vy,omega", 0), 0u);
  std::ifstream cm(out / "commands.csv");
  std::getline(cm, head);
  EXPECT_EQ(head.rfind("t,R,beta,d,delta1,delta2,delta3,delta4,V1,V2,V3,V4", 0), 0u);
  std::string row;
  std::getline(cm, row);
  EXPECT_EQ(row.rfind("0,inf,", 0), 0u);  // straight ahead: R = inf

  // The run's trajectory.csv (t,x,y,yaw and more columns) is itself a timed path to track.
  const fs::path again = d / "again";
  EXPECT_EQ(runCli({"track", "--path", (out / "trajectory.csv").string(), "--tracker", "nlopt",
                    "--out", again.string(), "--no-plot", "--quiet", "--plant", "kinematic",
                    "--sensors", "ideal"}),
            fourws::cli::kExitOk);
  std::ifstream js2(again / "summary.json");
  const nlohmann::json j2 = nlohmann::json::parse(js2);
  EXPECT_EQ(j2["plant"], "kinematic");
  EXPECT_EQ(j2["metrics"]["friction_utilization_max"].get<double>(), 0.0);
  EXPECT_EQ(j2["metrics"]["max_pose_error"].get<double>(), 0.0);
  EXPECT_TRUE(j2["metrics"]["finished"].get<bool>());
  EXPECT_LT(j2["metrics"]["max_cross_track"].get<double>(), 0.01);
  EXPECT_THROW(runCli({"track", "--path", (out / "trajectory.csv").string(), "--strict-columns",
                       "--out", again.string(), "--no-plot", "--quiet"}),
               std::invalid_argument);
}

TEST(RunTracking, ReportsProgressRisingToOne) {
  std::vector<fourws::Pose2> line;
  for (int k = 0; k <= 100; ++k) line.push_back({0.01 * k, 0.0, 0.0});
  const fourws::tracking::TrackerConfig config;
  const auto ref = fourws::tracking::ReferenceTrajectory::fromPath(line, config);
  auto tracker = fourws::tracking::makeTracker(fourws::tracking::TrackerKind::Direct, config, ref);
  std::vector<double> seen;
  fourws::eval::RunOptions opt;
  opt.on_progress = [&seen](double f) { seen.push_back(f); };
  const auto run = fourws::eval::runTracking(*tracker, ref, config, opt);
  ASSERT_EQ(seen.size(), run.samples.size() + 1);  // every step, then the end
  for (std::size_t k = 1; k < seen.size(); ++k) EXPECT_GE(seen[k], seen[k - 1]) << k;
  EXPECT_GE(seen.front(), 0.0);
  EXPECT_LT(seen[seen.size() - 2], 1.0);
  EXPECT_EQ(seen.back(), 1.0);
}

TEST(TrackCommand, BadInputIsAUsageError) {
  const fs::path d = tempDir("bad");
  const std::string path = write(d / "bad.csv", "x,y,yaw\n0,0,0\n1,?,0\n");
  EXPECT_THROW(runCli({"track", "--path", path, "--out", (d / "o").string(), "--no-plot"}),
               std::invalid_argument);
  EXPECT_THROW(runCli({"track", "--path", path, "--tracker", "mpc", "--out", "x"}),
               CLI::ValidationError);
  EXPECT_THROW(runCli({"track", "--path", path, "--plant", "gazebo", "--out", "x"}),
               CLI::ValidationError);
  EXPECT_THROW(runCli({"track", "--path", path, "--sensors", "perfect", "--out", "x"}),
               CLI::ValidationError);
}

// `--fault`: a pose dropout 1 s into a 3 m line stops the run (exit 1) and summary.json tells
// the fault, when it was found and where the robot stood; a fault-free run reports none; a bad
// spec, or slippery on the kinematic plant, is a usage error naming --fault.
TEST(TrackCommand, FaultStopsTheRunAndIsReported) {
  const fs::path d = tempDir("fault");
  std::string csv = "x,y,yaw\n";
  for (int k = 0; k <= 300; ++k) csv += std::to_string(0.01 * k) + ",0,0\n";
  const std::string path = write(d / "line.csv", csv);
  const fs::path out = d / "run";
  const int code = runCli({"track", "--path", path, "--tracker", "nlopt", "--out", out.string(),
                           "--no-plot", "--quiet", "--fault", "pose-dropout@1.5"});
  EXPECT_EQ(code, fourws::cli::kExitFailed);
  std::ifstream js(out / "summary.json");
  const nlohmann::json f = nlohmann::json::parse(js)["fault"];
  EXPECT_EQ(f["kind"], "pose-dropout");
  EXPECT_DOUBLE_EQ(f["t"].get<double>(), 1.5);
  EXPECT_EQ(f["result"], "error_localization");
  EXPECT_EQ(f["check"], "pose_age");
  EXPECT_GE(f["detected_at"].get<double>(), 1.5);
  EXPECT_LE(f["stopped_at"].get<double>(), 2.5);
  EXPECT_LT(f["distance_after"].get<double>(), 0.5);
  EXPECT_TRUE(f["wheel"].is_null());

  const fs::path clean = d / "clean";
  EXPECT_EQ(runCli({"track", "--path", path, "--tracker", "nlopt", "--out", clean.string(),
                    "--no-plot", "--quiet"}),
            fourws::cli::kExitOk);
  std::ifstream cj(clean / "summary.json");
  const nlohmann::json none = nlohmann::json::parse(cj)["fault"];
  EXPECT_EQ(none["kind"], "none");
  EXPECT_FALSE(none["detected"].get<bool>());

  for (const char* bad : {"steer-stuck@x", "jam@1", "pose-jump@1:2"}) {
    try {
      runCli({"track", "--path", path, "--out", (d / "o").string(), "--no-plot", "--fault", bad});
      ADD_FAILURE() << bad << ": no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--fault"), std::string::npos) << e.what();
    }
  }
  try {
    runCli({"track", "--path", path, "--out", (d / "o").string(), "--no-plot", "--plant",
            "kinematic", "--fault", "slippery@1"});
    ADD_FAILURE() << "slippery on the kinematic plant: no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("slippery@1"), std::string::npos) << e.what();
  }
}
