// Closed-loop tests of the trackers on the simulator: every suite path to its end, limits never
// broken over many seeded random starts, flips without chatter, forced solver failures that
// fall back cleanly, determinism, and the real-time API's invalid input.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fourws/angles.hpp"
#include "fourws/sim/random.hpp"
#include "fourws/tracking/baseline_trackers.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/tracking/optimizing_tracker.hpp"
#include "fourws/eval/suite_paths.hpp"

#include "band_flip_path.hpp"

using namespace fourws;
using namespace fourws::tracking;
using namespace fourws::eval;

namespace {

std::vector<Pose2> suitePath(const std::string& name) {
  for (const auto& sp : analyticSuite(1, 2))
    if (sp.name == name) return sp.poses;
  ADD_FAILURE() << "no suite path " << name;
  return {};
}

// No CPU-time cap per step: a step that hits it falls back, so the tracking figures asserted
// here would depend on how fast the machine (or a sanitizer build) is.
TrackerConfig uncappedConfig() {
  TrackerConfig c;
  c.solver.max_cpu_time = 60.0;
  return c;
}

TrackingRun run(TrackerKind kind, const std::vector<Pose2>& poses, bool ideal,
                std::uint64_t seed = 0, const TrackerConfig& config = uncappedConfig()) {
  const auto ref = ReferenceTrajectory::fromPath(poses, config);
  auto tracker = makeTracker(kind, config, ref);
  RunOptions o;
  if (ideal) o.actuators = sim::ActuatorModel::ideal();
  o.seed = seed;
  return runTracking(*tracker, ref, config, o);
}

// Sign changes of each wheel's commanded speed within `window` seconds of each other.
int chatter(const TrackingRun& r, double window) {
  int n = 0;
  for (std::size_t i = 0; i < kWheels; ++i) {
    double last_sign = 0.0, last_t = -1e9;
    for (const auto& s : r.samples) {
      const double v = s.output.commands.V[i];
      if (std::abs(v) < 0.02) continue;
      const double sg = v > 0 ? 1.0 : -1.0;
      if (last_sign != 0.0 && sg != last_sign) {
        if (s.t - last_t < window) ++n;
        last_t = s.t;
      }
      last_sign = sg;
    }
  }
  return n;
}

}  // namespace

class SuiteIdeal : public ::testing::TestWithParam<std::string> {};

// Every suite path driven to its end in the ideal simulator with small error (Ipopt).
TEST_P(SuiteIdeal, IpoptDrivesToTheEnd) {
  const TrackingRun r = run(TrackerKind::Ipopt, suitePath(GetParam()), true);
  const RunMetrics& m = r.metrics;
  EXPECT_TRUE(m.finished);
  EXPECT_LT(m.max_cross_track, 0.005);
  EXPECT_LT(m.rms_cross_track, 0.002);
  EXPECT_LT(m.final_position_error, 0.01);
  EXPECT_EQ(m.limit_violations, 0);
  EXPECT_LE(m.reference_ratio, 1.10);  // the full-limit bound: completion_ratio (bench track)
}

INSTANTIATE_TEST_SUITE_P(Tracking, SuiteIdeal,
                         ::testing::Values("straight", "circle_1m", "figure_eight",
                                           "crab_lane_change", "corner_90", "u_turn",
                                           "point_turn_go", "spiral", "s_curve_heading",
                                           "random_0", "random_1"),
                         [](const auto& info) { return info.param; });

// Same for NLopt (it solves the same program).
TEST(Trackers, NloptDrivesEverySuitePathToTheEnd) {
  for (const auto& sp : analyticSuite(1, 2)) {
    const TrackingRun r = run(TrackerKind::Nlopt, sp.poses, true);
    EXPECT_TRUE(r.metrics.finished) << sp.name;
    EXPECT_LT(r.metrics.max_cross_track, 0.005) << sp.name;
    EXPECT_EQ(r.metrics.limit_violations, 0) << sp.name;
  }
}

// Property: over seeded random paths, start offsets, start steering angles and noisy
// actuators, no emitted command breaks a limit.
TEST(Trackers, LimitsNeverViolatedFromRandomStates) {
  sim::Random rng(2024);
  const TrackerConfig config = uncappedConfig();
  for (int trial = 0; trial < 24; ++trial) {
    const auto suite = analyticSuite(100 + static_cast<std::uint64_t>(trial), 1);
    const SuitePath& sp = trial % 3 == 0 ? suite.back() : suite[static_cast<std::size_t>(trial) % (suite.size() - 1)];
    PerWheel<double> start_delta{};
    for (auto& d : start_delta) d = (rng.uniform() - 0.5) * kPi * 0.9;
    const auto ref = ReferenceTrajectory::fromPath(sp.poses, config, start_delta);
    const TrackerKind kind = trial % 4 == 0 ? TrackerKind::Ipopt : TrackerKind::Nlopt;
    auto tracker = makeTracker(kind, config, ref);
    RunOptions o;
    o.seed = static_cast<std::uint64_t>(trial);
    o.start_delta = start_delta;
    Pose2 start = sp.poses.front();
    start.x += 0.05 * (rng.uniform() - 0.5);
    start.y += 0.05 * (rng.uniform() - 0.5);
    start.yaw += 0.1 * (rng.uniform() - 0.5);
    o.start = start;
    o.time_limit = 3.0;
    const TrackingRun r = runTracking(*tracker, ref, config, o);
    for (const auto& s : r.samples) {
      ASSERT_TRUE(s.audit.ok()) << "trial " << trial << " " << toString(kind) << " " << sp.name
                                << " t " << s.t << " result " << toString(s.result) << ": "
                                << describe(s.audit);
      for (std::size_t i = 0; i < kWheels; ++i) {
        ASSERT_TRUE(std::isfinite(s.output.commands.delta[i]));
        ASSERT_TRUE(std::isfinite(s.output.commands.V[i]));
      }
    }
  }
}

// A crab whose travel direction turns past sideways needs a flip of every wheel: the robot
// stops once, re-steers, and goes on, without chatter.
TEST(Trackers, FlipCompletesWithoutChatter) {
  std::vector<Pose2> p{{0, 0, 0}};
  for (int k = 1; k <= 300; ++k) {
    const double a = degToRad(60.0 + 60.0 * k / 300.0);
    p.push_back({p.back().x + 0.01 * std::cos(a), p.back().y + 0.01 * std::sin(a), 0.0});
  }
  for (TrackerKind kind : {TrackerKind::Ipopt, TrackerKind::Nlopt}) {
    const TrackingRun r = run(kind, p, false, 3);
    EXPECT_TRUE(r.metrics.finished);
    EXPECT_LE(r.metrics.flips, 4);  // each wheel at most once
    EXPECT_EQ(chatter(r, 1.0), 0);
    EXPECT_EQ(r.metrics.limit_violations, 0);
    EXPECT_LT(r.metrics.max_cross_track, 0.03);
    EXPECT_GE(r.metrics.resteers, 2);  // the start and the flip
  }
  // The swerve baseline flips wheel by wheel at the edge.
  const TrackingRun s = run(TrackerKind::Swerve, p, false, 3);
  EXPECT_GE(s.metrics.flips, 4);
}

// A forced flip that left a second wheel clamped at the range's end started its leg at
// angles no ICR gives all four wheels: from rest both trackers found no feasible step and
// fell back until the leg's time was over (the reference now flips that wheel too).
TEST(Trackers, ForcedFlipNextToTheRangeEndDrivesOnWithoutFallbacks) {
  const std::vector<Pose2> p = test::bandFlipPath(uncappedConfig().geometry);
  for (TrackerKind kind : {TrackerKind::Ipopt, TrackerKind::Nlopt}) {
    const TrackingRun r = run(kind, p, false, 5);
    EXPECT_TRUE(r.metrics.finished);
    EXPECT_EQ(r.metrics.fallbacks, 0);
    EXPECT_EQ(r.metrics.limit_violations, 0);
    EXPECT_LT(r.metrics.max_cross_track, 0.01);
  }
}

// A forced solver failure (one iteration allowed) falls back, is counted, and still emits only
// commands within the limits.
TEST(Trackers, ForcedSolverFailureFallsBackCleanly) {
  TrackerConfig config = uncappedConfig();
  config.solver.max_iterations = 1;
  for (TrackerKind kind : {TrackerKind::Ipopt, TrackerKind::Nlopt}) {
    const auto poses = suitePath("circle_1m");
    const auto ref = ReferenceTrajectory::fromPath(poses, config);
    auto tracker = makeTracker(kind, config, ref);
    RunOptions o;
    o.time_limit = 4.0;
    const TrackingRun r = runTracking(*tracker, ref, config, o);
    long fallbacks = 0;
    for (const auto& s : r.samples) {
      EXPECT_TRUE(s.audit.ok()) << s.t << ": " << describe(s.audit);
      fallbacks += s.result == TrackerStatus::FallbackShifted ||
                   s.result == TrackerStatus::FallbackGeometric;
    }
    EXPECT_GT(fallbacks, 0);
    EXPECT_EQ(fallbacks, r.metrics.fallbacks);
    EXPECT_EQ(tracker->stats().fallbacks_shifted + tracker->stats().fallbacks_geometric, fallbacks);
  }
}

TEST(Trackers, DeterministicPerSeed) {
  const auto poses = suitePath("s_curve_heading");
  TrackerConfig config = uncappedConfig();
  config.solver.max_cpu_time = 10.0;  // only the iteration limit, which does not depend on load
  for (TrackerKind kind : {TrackerKind::Ipopt, TrackerKind::Nlopt, TrackerKind::Swerve}) {
    const TrackingRun a = run(kind, poses, false, 9, config);
    const TrackingRun b = run(kind, poses, false, 9, config);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      ASSERT_EQ(a.samples[k].pose.x, b.samples[k].pose.x) << toString(kind) << " step " << k;
      ASSERT_EQ(a.samples[k].pose.yaw, b.samples[k].pose.yaw) << k;
      ASSERT_EQ(a.samples[k].output.commands.delta, b.samples[k].output.commands.delta)
          << toString(kind) << " step " << k;
    }
    const TrackingRun c = run(kind, poses, false, 10, config);
    EXPECT_NE(a.samples.back().pose.x, c.samples.back().pose.x);  // the noise differs
  }
}

TEST(Trackers, InvalidInputGivesAStopCommand) {
  const TrackerConfig config = uncappedConfig();
  const auto ref = ReferenceTrajectory::fromPath(suitePath("straight"), config);
  for (TrackerKind kind : {TrackerKind::Ipopt, TrackerKind::Nlopt, TrackerKind::Direct, TrackerKind::Swerve}) {
    auto t = makeTracker(kind, config, ref);
    TrackerInput in;
    in.pose.x = NAN;
    TrackerOutput out;
    EXPECT_EQ(t->step(in, out), TrackerStatus::ErrorInvalidInput) << toString(kind);
    for (std::size_t i = 0; i < kWheels; ++i) {
      EXPECT_TRUE(std::isfinite(out.commands.delta[i]));
      EXPECT_EQ(out.commands.V[i], 0.0);
    }
  }
}

TEST(Trackers, ConstructionValidates) {
  TrackerConfig bad;
  bad.solver.horizon = 9;
  const auto ref = ReferenceTrajectory::fromPath(suitePath("straight"), TrackerConfig{});
  EXPECT_THROW(makeTracker(TrackerKind::Ipopt, bad, ref), std::invalid_argument);
  TrackerConfig other;
  other.geometry = RobotGeometry(0.5, 0.5);
  EXPECT_THROW(makeTracker(TrackerKind::Nlopt, other, ref), std::invalid_argument);
  EXPECT_THROW(makeTracker(TrackerKind::Direct, other, ref), std::invalid_argument);
}

// The optimizing tracker beats both baselines on the default actuators (a sample of paths;
// the benchmark has the full table).
TEST(Trackers, BeatsTheBaselinesOnCrossTrack) {
  for (const char* name : {"circle_1m", "corner_90"}) {
    const auto poses = suitePath(name);
    const double opt = run(TrackerKind::Nlopt, poses, false, 1).metrics.rms_cross_track;
    EXPECT_LT(opt, run(TrackerKind::Direct, poses, false, 1).metrics.rms_cross_track) << name;
    EXPECT_LT(opt, run(TrackerKind::Swerve, poses, false, 1).metrics.rms_cross_track) << name;
  }
}

// The steering lag in the short program's prediction (steer_lag_share): on paths that keep
// the wheels turning, the kinematic plant's first-order steering lag (the default actuators,
// 0.05 s) costs the program that ignores it about twice the cross-track error (measured:
// 0.43-0.50 mm RMS with the default share 0.5 against 0.72-1.29 mm with 0, both solvers; the
// receding horizon 0.42-0.68 against 0.87-1.36 mm). Where the lag is 0 in the tracker's
// limits the share changes nothing at all.
TEST(Trackers, SteeringLagModelHalvesTheErrorWhileTheWheelsTurn) {
  for (const char* name : {"crab_lane_change", "s_curve_heading", "random_0", "random_1"}) {
    const auto poses = suitePath(name);
    for (TrackerKind kind : {TrackerKind::Ipopt, TrackerKind::Nlopt}) {
      TrackerConfig off = uncappedConfig();
      off.steer_lag_share = 0.0;
      const TrackerConfig on = uncappedConfig();
      ASSERT_GT(on.steer_lag_share, 0.0);
      const TrackingRun a = run(kind, poses, false, 1, off), b = run(kind, poses, false, 1, on);
      EXPECT_TRUE(b.metrics.finished) << name;
      EXPECT_EQ(b.metrics.fallbacks, 0) << name;
      EXPECT_EQ(b.metrics.limit_violations, 0) << name;
      EXPECT_LT(b.metrics.rms_cross_track, 0.7 * a.metrics.rms_cross_track)
          << name << " " << toString(kind) << ": " << b.metrics.rms_cross_track << " m with the lag modelled, "
          << a.metrics.rms_cross_track << " m without";
    }
  }
  // The receding horizon (Ipopt) carries the same model.
  for (const char* name : {"s_curve_heading", "random_0", "random_1"}) {
    const auto poses = suitePath(name);
    TrackerConfig on = uncappedConfig();
    on.solver.horizon_steps = 11;
    TrackerConfig off = on;
    off.steer_lag_share = 0.0;
    const TrackingRun a = run(TrackerKind::Ipopt, poses, false, 1, off), b = run(TrackerKind::Ipopt, poses, false, 1, on);
    EXPECT_TRUE(b.metrics.finished) << name;
    EXPECT_EQ(b.metrics.fallbacks, 0) << name;
    EXPECT_EQ(b.metrics.limit_violations, 0) << name;
    EXPECT_LT(b.metrics.rms_cross_track, 0.7 * a.metrics.rms_cross_track)
        << name << " (horizon): " << b.metrics.rms_cross_track << " m with the lag modelled, "
        << a.metrics.rms_cross_track << " m without";
  }
  TrackerConfig no_lag = uncappedConfig();
  no_lag.limits.steer_lag_tau = 0.0;
  TrackerConfig no_lag_off = no_lag;
  no_lag_off.steer_lag_share = 0.0;
  const auto poses = suitePath("s_curve_heading");
  const TrackingRun a = run(TrackerKind::Ipopt, poses, true, 1, no_lag), b = run(TrackerKind::Ipopt, poses, true, 1, no_lag_off);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    ASSERT_EQ(a.samples[k].output.commands.delta, b.samples[k].output.commands.delta) << "step " << k;
    ASSERT_EQ(a.samples[k].output.commands.V, b.samples[k].output.commands.V) << "step " << k;
  }
}

// A pivot about wheel 4's contact point: the ICR sits on that wheel (singular, speed 0). The
// wheel must not snap to 0 or swing: its commanded angle moves within the rate limit, its speed
// stays near 0, and the run ends at the path's end.
TEST(Trackers, PivotAboutAWheelKeepsThatWheelSteady) {
  const TrackerConfig config = uncappedConfig();
  const Eigen::Vector2d P4 = config.geometry.wheel(3);
  std::vector<Pose2> p;
  for (int k = 0; k <= 90; ++k) {
    const double yaw = degToRad(k);
    // Body origin such that wheel 4's contact point stays at the world point P4.
    const double c = std::cos(yaw), s = std::sin(yaw);
    p.push_back({P4.x() - (c * P4.x() - s * P4.y()), P4.y() - (s * P4.x() + c * P4.y()), yaw});
  }
  const auto ref = ReferenceTrajectory::fromPath(p, config);
  for (TrackerKind kind : {TrackerKind::Ipopt, TrackerKind::Nlopt}) {
    auto tracker = makeTracker(kind, config, ref);
    RunOptions o;
    o.actuators = sim::ActuatorModel::ideal();
    const TrackingRun r = runTracking(*tracker, ref, config, o);
    EXPECT_TRUE(r.metrics.finished) << toString(kind);
    EXPECT_EQ(r.metrics.limit_violations, 0) << toString(kind);
    EXPECT_LT(r.metrics.max_cross_track, 0.005) << toString(kind);
    double v4 = 0.0, v_other = 0.0;
    for (const auto& s : r.samples) {
      v4 = std::max(v4, std::abs(s.output.commands.V[3]));
      v_other = std::max(v_other, std::abs(s.output.commands.V[0]));
    }
    EXPECT_LT(v4, 0.05 * v_other) << toString(kind);  // wheel 4 (nearly) spins in place
  }
}

// The final clamp is a safety net, not part of the controller: no step whose solver converged
// needs it, on the whole analytic suite with the default (lagging, noisy) actuators, as
// `fourws bench track` runs it.
TEST(Trackers, ConvergedStepsNeverNeedTheClamp) {
  for (TrackerKind kind : {TrackerKind::Ipopt, TrackerKind::Nlopt})
    for (const auto& sp : analyticSuite(1, 3)) {
      const TrackingRun r = run(kind, sp.poses, false, 1);
      const RunMetrics& m = r.metrics;
      EXPECT_GT(m.solver_steps, 0) << sp.name;
      EXPECT_EQ(m.clamped_converged, 0)
          << toString(kind) << " " << sp.name << ": " << m.clamped_steps << " of "
          << m.solver_steps << " solver steps clamped, max change " << m.clamp_max_delta_change
          << " rad, " << m.clamp_max_speed_change << " m/s";
    }
}

// A run that cannot reach the end is not finished: by the time limit, and when the tracker
// gives up finish_timeout after the reference ended, away from the end.
TEST(Trackers, RunThatCannotFinishIsNotFinished) {
  const auto poses = suitePath("straight");
  TrackerConfig config = uncappedConfig();
  const auto ref = ReferenceTrajectory::fromPath(poses, config);
  {
    auto tracker = makeTracker(TrackerKind::Nlopt, config, ref);
    RunOptions o;
    o.time_limit = 0.5 * ref.duration();
    const TrackingRun r = runTracking(*tracker, ref, config, o);
    EXPECT_FALSE(r.metrics.finished);
    EXPECT_FALSE(r.metrics.tracker_finished);
    EXPECT_GT(r.metrics.finish_position_error, 10 * config.finish_position_tolerance);
    EXPECT_NEAR(r.metrics.completion_time, o.time_limit, config.dt + 1e-9);
  }
  {
    config.finish_position_tolerance = 1e-7;  // out of reach: the tracker gives up
    auto tracker = makeTracker(TrackerKind::Nlopt, config, ref);
    const TrackingRun r = runTracking(*tracker, ref, config, RunOptions{});
    EXPECT_TRUE(r.metrics.tracker_finished);
    EXPECT_FALSE(r.metrics.finished) << r.metrics.finish_position_error;
    EXPECT_GE(r.metrics.completion_time, ref.duration() + config.finish_timeout - config.dt);
  }
}

// completion_ratio is against the full-limit bound, reference_ratio against the reference
// (built at reference_margin of the limits, so it is the longer one).
TEST(Trackers, CompletionRatioIsAgainstTheFullLimitBound) {
  const auto poses = suitePath("circle_1m");
  const TrackerConfig config = uncappedConfig();
  const auto ref = ReferenceTrajectory::fromPath(poses, config);
  auto tracker = makeTracker(TrackerKind::Nlopt, config, ref);
  const TrackingRun r = runTracking(*tracker, ref, config, RunOptions{});
  const RunMetrics& m = r.metrics;
  EXPECT_DOUBLE_EQ(m.time_bound, timeOptimalBound(ref, config, {}));
  EXPECT_DOUBLE_EQ(m.reference_duration, ref.duration());
  EXPECT_LT(m.time_bound, m.reference_duration);
  EXPECT_DOUBLE_EQ(m.completion_ratio, m.completion_time / m.time_bound);
  EXPECT_DOUBLE_EQ(m.reference_ratio, m.completion_time / m.reference_duration);
  EXPECT_GT(m.solver_steps, 0);
  EXPECT_LE(m.solver_steps, static_cast<long>(r.samples.size()));
}

// A warm-started program that fails within its budget is solved once more from a cold start
// (the previous command's ICR at rest) before the tracker falls back. With a budget of 16
// NLopt evaluations (max_iterations 4) the warm start of the 2-step program fails now and then
// on random_1; the cold starts converge there (measured: 8 of them), so the run has no
// fallback at all, finishes, and every command meets the limits. (The default 3-step program
// with that budget had 36 fallbacks and did not finish.) With the default budget none is needed.
TEST(Trackers, ColdRestartRescuesAFailedWarmStart) {
  TrackerConfig c = uncappedConfig();
  c.solver.max_iterations = 4;
  c.solver.horizon = 2;
  const TrackingRun r = run(TrackerKind::Nlopt, suitePath("random_1"), false, 1, c);
  EXPECT_GE(r.metrics.cold_restarts, 1);
  EXPECT_EQ(r.metrics.fallbacks, 0);
  EXPECT_EQ(r.metrics.limit_violations, 0);
  EXPECT_TRUE(r.metrics.finished);
  const TrackingRun d = run(TrackerKind::Nlopt, suitePath("random_1"), false, 1);
  EXPECT_EQ(d.metrics.cold_restarts, 0);
  EXPECT_EQ(d.metrics.fallbacks, 0);
}
