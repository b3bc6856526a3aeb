// enforceLimits always produces a command that checkLimits accepts (property test over random
// commands and states), and checkLimits flags each kind of violation.
#include <gtest/gtest.h>

#include <cmath>

#include "fourws/angles.hpp"
#include "fourws/maneuver.hpp"
#include "fourws/sim/random.hpp"
#include "fourws/tracking/command_limits.hpp"

using namespace fourws;
using namespace fourws::tracking;

TEST(CommandLimits, EnforcedCommandsMeetEveryLimit) {
  const TrackerConfig c;
  sim::Random rng(5);
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  int accel_misses = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    // A random ICR motion through the constrained algorithm (radii are then consistent).
    const Twist t{u(-3, 3), u(-3, 3), u(-8, 8)};
    WheelCommands cmd = constrainedManeuver(c.geometry, IcrMotion::fromTwist(t));
    PerWheel<double> prev_delta{}, prev_V{}, actual{}, prev_rate{};
    for (std::size_t i = 0; i < kWheels; ++i) {
      prev_delta[i] = u(-0.5 * kPi, 0.5 * kPi);
      actual[i] = std::clamp(prev_delta[i] + u(-0.3, 0.3), -0.5 * kPi, 0.5 * kPi);
      prev_V[i] = u(-1, 1);
      prev_rate[i] = u(-1, 1) * c.limits.steer_rate_max;
    }
    if (trial % 7 == 0) cmd.delta[static_cast<std::size_t>(trial % 4)] = NAN;  // garbage in
    enforceLimits(c, cmd, prev_delta, prev_V, actual, prev_rate);
    const LimitCheck k = checkLimits(c, cmd, prev_delta, prev_V, actual, prev_rate);
    EXPECT_TRUE(k.range && k.speed && k.friction) << "trial " << trial;
    // The rate and the lead hold unless the actual angle is further than both allow.
    bool reachable = true;
    for (std::size_t i = 0; i < kWheels; ++i)
      reachable = reachable && std::abs(actual[i] - prev_delta[i]) <=
                                   c.limits.steer_rate_max * (2 * c.dt + c.limits.steer_lag_tau);
    if (reachable) {
      EXPECT_TRUE(k.rate) << "trial " << trial;
      EXPECT_TRUE(k.lead) << "trial " << trial;
    }
    // The steering acceleration holds where its arc meets the reachable one.
    bool accel_room = true;
    for (std::size_t i = 0; i < kWheels; ++i) {
      const SteeringArc arc = reachableArc(c.limits, prev_delta[i], actual[i], c.dt);
      const SteeringArc acc = accelArc(c.limits, prev_delta[i], prev_rate[i], c.dt);
      accel_room = accel_room && std::max(arc.lo, acc.lo) <= std::min(arc.hi, acc.hi);
    }
    if (accel_room) {
      EXPECT_TRUE(k.steer_accel) << "trial " << trial;
    }
    for (std::size_t i = 0; i < kWheels; ++i) EXPECT_TRUE(std::isfinite(cmd.V[i]));
    accel_misses += !k.accel;  // only where saturation must brake harder than the drive
  }
  EXPECT_LT(accel_misses, 20000);
}

TEST(CommandLimits, EachViolationIsFlagged) {
  const TrackerConfig c;
  WheelCommands ok;
  ok.r.fill(kInf);
  const PerWheel<double> zero{};
  EXPECT_TRUE(checkLimits(c, ok, zero, zero, zero, zero).ok());
  auto bad = [&](auto mutate) {
    WheelCommands w = ok;
    mutate(w);
    return checkLimits(c, w, zero, zero, zero, zero);
  };
  EXPECT_FALSE(bad([](WheelCommands& w) { w.delta[0] = 2.0; }).range);
  EXPECT_FALSE(bad([&](WheelCommands& w) { w.V[1] = c.limits.v_max * 1.01; }).speed);
  EXPECT_FALSE(bad([&](WheelCommands& w) {
                 w.r[2] = 0.01;
                 w.V[2] = 0.3;  // sqrt(0.6 * 9.81 * 0.01) = 0.24
               }).friction);
  EXPECT_FALSE(bad([&](WheelCommands& w) { w.delta[3] = c.limits.steer_rate_max * c.dt * 1.1; }).rate);
  EXPECT_FALSE(bad([&](WheelCommands& w) { w.V[0] = c.limits.drive_accel_max * c.dt * 1.1; }).accel);
  // Steering acceleration: from rest to 0.8 rad/s in one step (40 rad/s^2 > 20).
  EXPECT_FALSE(bad([&](WheelCommands& w) { w.delta[1] = 0.016; }).steer_accel);
  // Lead: the actual angle lags the previous command by more than the lag allows.
  PerWheel<double> prev{}, act{};
  prev[0] = 0.5;
  WheelCommands w = ok;
  w.delta[0] = 0.5;
  EXPECT_FALSE(checkLimits(c, w, prev, zero, act, zero).lead);
}

TEST(CommandLimits, StopCommandBrakesAtTheLimitAndHoldsAngles) {
  const TrackerConfig c;
  const PerWheel<double> delta{0.1, -0.2, 0.3, -1.0}, V{0.5, -0.01, 0.0, -0.4};
  const WheelCommands s = stopCommand(c, delta, V);
  const double dv = c.limits.drive_accel_max * c.dt;
  EXPECT_DOUBLE_EQ(s.V[0], 0.5 - dv);
  EXPECT_DOUBLE_EQ(s.V[1], 0.0);
  EXPECT_DOUBLE_EQ(s.V[2], 0.0);
  EXPECT_DOUBLE_EQ(s.V[3], -0.4 + dv);
  for (std::size_t i = 0; i < kWheels; ++i) EXPECT_EQ(s.delta[i], delta[i]);
}

TEST(CommandLimits, InvalidInputHoldsWithinTheLeadOfFiniteMeasurements) {
  const TrackerConfig c;
  sim::Random rng(17);
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  const double lead = c.limits.steer_rate_max * (c.dt + c.limits.steer_lag_tau);
  const double rate = c.limits.steer_rate_max * c.dt;
  for (int trial = 0; trial < 20000; ++trial) {
    PerWheel<double> prev_delta{}, prev_V{}, measured{};
    for (std::size_t i = 0; i < kWheels; ++i) {
      prev_delta[i] = u(-0.5 * kPi, 0.5 * kPi);
      // The actuator lags up to a little more than the lead allows.
      measured[i] = std::clamp(prev_delta[i] + u(-1.5 * lead, 1.5 * lead), -0.5 * kPi, 0.5 * kPi);
      prev_V[i] = u(-1, 1);
    }
    const std::size_t bad = static_cast<std::size_t>(trial % 5);  // 4: no NaN
    if (bad < kWheels) measured[bad] = NAN;
    const WheelCommands cmd = holdOnInvalidInput(c, prev_delta, prev_V, measured, PerWheel<double>{});
    for (std::size_t i = 0; i < kWheels; ++i) {
      ASSERT_TRUE(std::isfinite(cmd.delta[i]) && std::isfinite(cmd.V[i])) << trial;
      EXPECT_LE(std::abs(cmd.V[i]), std::abs(prev_V[i]));  // braking
      if (i == bad) {
        EXPECT_EQ(cmd.delta[i], prev_delta[i]) << trial;  // nothing to go by: hold
        continue;
      }
      const bool both = std::abs(measured[i] - prev_delta[i]) <= lead + rate;
      if (both) {
        EXPECT_LE(std::abs(cmd.delta[i] - measured[i]), lead * (1 + 1e-12)) << trial;
        EXPECT_LE(std::abs(cmd.delta[i] - prev_delta[i]), rate * (1 + 1e-12)) << trial;
      } else {  // unreachable within the rate: the lead wins, as in enforceLimits
        EXPECT_LE(std::abs(cmd.delta[i] - measured[i]), lead * (1 + 1e-12)) << trial;
      }
    }
  }
  // A wheel turning at full rate is braked at steer_accel_max, not stopped at once.
  {
    const PerWheel<double> d{0.2, 0.2, 0.2, 0.2}, w{2.0, -2.0, 0.1, 0.0};
    const WheelCommands h = holdOnInvalidInput(c, d, PerWheel<double>{}, d, w);
    const double dw = c.limits.steer_accel_max * c.dt;
    EXPECT_NEAR(h.delta[0], 0.2 + (2.0 - dw) * c.dt, 1e-12);
    EXPECT_NEAR(h.delta[1], 0.2 - (2.0 - dw) * c.dt, 1e-12);
    EXPECT_EQ(h.delta[2], 0.2);
    EXPECT_EQ(h.delta[3], 0.2);
  }
  // Nothing known at all (no previous command, NaN measurements): straight wheels, standing.
  PerWheel<double> nan4{NAN, NAN, NAN, NAN};
  const WheelCommands z = holdOnInvalidInput(c, nan4, nan4, nan4, nan4);
  for (std::size_t i = 0; i < kWheels; ++i) {
    EXPECT_EQ(z.delta[i], 0.0);
    EXPECT_EQ(z.V[i], 0.0);
  }
}

// Property: a wheel at rest steered to a random target by brakedSteerTowards, each command then
// through enforceLimits (the actual angle following the command exactly), arrives at the target
// exactly, never passes it, keeps the steering acceleration limit (checked here from the
// commands, not by the clamp) and arrives turning at most steer_accel_max dt, so one more step
// at the acceleration limit stops it there.
TEST(CommandLimits, BrakedSteeringArrivesAtTheTargetAtRest) {
  const TrackerConfig c;
  const double b = c.limits.steer_accel_max * c.dt * c.dt;
  sim::Random rng(17);
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  for (int trial = 0; trial < 500; ++trial) {
    const double lo = c.limits.commandMin(), hi = c.limits.commandMax();
    // Every fifth trial a short move (under a few b), every seventh a range end as the target.
    const double start = u(lo, hi);
    double target = trial % 5 == 0 ? std::clamp(start + u(-4 * b, 4 * b), lo, hi) : u(lo, hi);
    if (trial % 7 == 0) target = trial % 2 == 0 ? lo : hi;
    WheelCommands prev;
    prev.delta.fill(start);
    prev.V.fill(0.0);
    PerWheel<double> rate{};
    int steps = 0;
    while (std::abs(prev.delta[0] - target) > 1e-12 && steps < 2000) {
      WheelCommands cmd = stopCommand(c, prev.delta, prev.V);
      for (std::size_t i = 0; i < kWheels; ++i)
        cmd.delta[i] = brakedSteerTowards(c.limits, prev.delta[i], target, c.dt);
      enforceLimits(c, cmd, prev.delta, prev.V, prev.delta, rate);  // the rate and acceleration
      for (std::size_t i = 0; i < kWheels; ++i) {
        const double step = cmd.delta[i] - prev.delta[i];
        ASSERT_LE(std::abs(step - rate[i] * c.dt), b * (1 + 1e-9)) << "trial " << trial;
        ASSERT_LE(std::abs(step), c.limits.steer_rate_max * c.dt * (1 + 1e-9)) << trial;
        rate[i] = step / c.dt;
      }
      // Never past the target: still on the start's side of it (or at it).
      ASSERT_GE((cmd.delta[0] - target) * (start - target), -1e-15) << "trial " << trial;
      prev = cmd;
      ++steps;
    }
    ASSERT_LT(steps, 2000) << "trial " << trial << ": did not arrive";
    EXPECT_LE(std::abs(rate[0]) * c.dt, b * (1 + 1e-9)) << "trial " << trial;
    // No slower than needed: within two steps of the time a bang-bang profile at the rate and
    // acceleration limits takes, t = D / r + r / a (or 2 sqrt(D / a) when the rate is not
    // reached), plus the final approach's steps.
    const double D = std::abs(target - start), r = c.limits.steer_rate_max;
    const double a = c.limits.steer_accel_max;
    const double t = D >= r * r / a ? D / r + r / a : 2.0 * std::sqrt(D / a);
    EXPECT_LE(steps * c.dt, t + 8 * c.dt) << "trial " << trial << " D " << D;
  }
}
