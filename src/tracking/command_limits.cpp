#include "fourws/tracking/command_limits.hpp"

#include <algorithm>
#include <cmath>

#include "fourws/angles.hpp"
#include "fourws/saturation.hpp"

namespace fourws::tracking {
namespace {

constexpr double kRel = 1e-9;
constexpr double kRange = 0.5 * kPi * kRel;  // the range check's tolerance, rad

// The largest step u towards a point D away from which the steering can still stop before
// it, braking by b a step: u + u^2 / (2 b) <= D (the steps u - b, u - 2b, ... sum to less than
// u^2 / (2 b)). A stream that kept to it can always keep to it (u - b meets it next).
double brakingStep(double D, double b) {
  return b * (std::sqrt(1.0 + 2.0 * std::max(0.0, D) / b) - 1.0);
}

}  // namespace

SteeringArc reachableArc(const RobotLimits& lim, double prev, double actual, double elapsed) {
  const double reach = lim.steer_rate_max * elapsed;
  const double lead = reach + lim.steer_rate_max * lim.steer_lag_tau;
  const double cmin = lim.commandMin(), cmax = lim.commandMax();
  const double lo = std::max({prev - reach, actual - lead, cmin});
  const double hi = std::min({prev + reach, actual + lead, cmax});
  if (lo <= hi) return {lo, hi};
  // The lead window inside the range, or (empty) the range end nearest to the actual angle.
  const double llo = std::max(actual - lead, cmin), lhi = std::min(actual + lead, cmax);
  const double a = llo <= lhi ? std::clamp(prev, llo, lhi) : std::clamp(actual, cmin, cmax);
  return {a, a};
}

SteeringArc accelArc(const RobotLimits& lim, double prev, double prev_rate, double dt) {
  const double b = lim.steer_accel_max * dt * dt;  // the largest change of a step's increment
  // Steps from which the wheel can still stop before a range end.
  const double up = brakingStep(lim.commandMax() - prev, b);
  const double down = brakingStep(prev - lim.commandMin(), b);
  const double lo = std::max(prev_rate * dt - b, -down), hi = std::min(prev_rate * dt + b, up);
  if (lo <= hi) return {prev + lo, prev + hi};
  // Braking cannot keep it off the range end any more: brake as hard as allowed.
  const double u = std::clamp(0.0, prev_rate * dt - b, prev_rate * dt + b);
  return {prev + u, prev + u};
}

double brakedSteerTowards(const RobotLimits& lim, double prev, double target, double dt) {
  const double b = lim.steer_accel_max * dt * dt;
  const double D = std::abs(target - prev);
  // Under b the whole distance: the previous step met the braking bound, so it differs from
  // this one by at most b (its largest value minus D peaks at b / 2).
  const double u = D <= b ? D : brakingStep(D, b);  // brakingStep(D, b) < D
  return target >= prev ? prev + u : prev - u;
}

LimitCheck checkLimits(const TrackerConfig& c, const WheelCommands& cmd,
                       const PerWheel<double>& prev_delta, const PerWheel<double>& prev_V,
                       const PerWheel<double>& actual_delta, const PerWheel<double>& prev_rate) {
  LimitCheck r;
  const double rate = c.limits.steer_rate_max * c.dt;
  const double lead = c.limits.steer_rate_max * (c.dt + c.limits.steer_lag_tau);
  const double dv = c.limits.drive_accel_max * c.dt;
  const double mug = c.limits.mu * c.limits.g;
  for (std::size_t k = 0; k < kWheels; ++k) {
    const double d = cmd.delta[k], V = std::abs(cmd.V[k]);
    if (!std::isfinite(d) || !std::isfinite(cmd.V[k])) {
      r.range = r.speed = false;
      continue;
    }
    if (d < c.limits.commandMin() - kRange || d > c.limits.commandMax() + kRange)
      r.range = false;
    if (V > c.limits.v_max * (1.0 + kRel)) r.speed = false;
    if (V > 0.0 && std::isfinite(cmd.r[k]) && V * V > mug * cmd.r[k] * (1.0 + kRel))
      r.friction = false;
    if (std::abs(d - prev_delta[k]) > rate * (1.0 + kRel) + 1e-12) r.rate = false;
    if (std::abs(d - actual_delta[k]) > lead * (1.0 + kRel) + 1e-12) r.lead = false;
    if (std::abs(cmd.V[k] - prev_V[k]) > dv * (1.0 + kRel) + 1e-12) r.accel = false;
    const double da = c.limits.steer_accel_max * c.dt * c.dt;
    if (std::abs(d - prev_delta[k] - prev_rate[k] * c.dt) > da * (1.0 + kRel) + 1e-12)
      r.steer_accel = false;
  }
  return r;
}

bool enforceLimits(const TrackerConfig& c, WheelCommands& cmd, const PerWheel<double>& prev_delta,
                   const PerWheel<double>& prev_V, const PerWheel<double>& actual_delta,
                   const PerWheel<double>& prev_rate) {
  const WheelCommands before = cmd;
  const double dv = c.limits.drive_accel_max * c.dt;
  for (std::size_t k = 0; k < kWheels; ++k) {
    if (!std::isfinite(cmd.delta[k]) || !std::isfinite(cmd.V[k])) {
      cmd.delta[k] = prev_delta[k];
      cmd.V[k] = 0.0;
    }
    const SteeringArc arc = reachableArc(c.limits, prev_delta[k], actual_delta[k], c.dt);
    const SteeringArc acc = accelArc(c.limits, prev_delta[k], prev_rate[k], c.dt);
    // Into the acceleration's arc, then the reachable one: their intersection when they meet,
    // else the reachable arc's end nearest to the acceleration's.
    const double d = std::clamp(std::clamp(cmd.delta[k], acc.lo, acc.hi), arc.lo, arc.hi);
    if (d != cmd.delta[k]) {
      cmd.V[k] *= std::cos(cmd.delta[k] - d);  // the part of the wanted velocity along d
      cmd.delta[k] = d;
    }
    cmd.V[k] = std::clamp(cmd.V[k], prev_V[k] - dv, prev_V[k] + dv);
  }
  cmd = saturate(cmd, c.limits);
  bool changed = false;
  for (std::size_t k = 0; k < kWheels; ++k)
    if (std::abs(cmd.delta[k] - before.delta[k]) > 1e-9 || std::abs(cmd.V[k] - before.V[k]) > 1e-9)
      changed = true;
  return changed;
}

WheelCommands stopCommand(const TrackerConfig& c, const PerWheel<double>& delta,
                          const PerWheel<double>& prev_V) {
  WheelCommands cmd;
  const double dv = c.limits.drive_accel_max * c.dt;
  for (std::size_t k = 0; k < kWheels; ++k) {
    cmd.delta[k] = std::clamp(delta[k], c.limits.commandMin(), c.limits.commandMax());
    cmd.V[k] = prev_V[k] - std::clamp(prev_V[k], -dv, dv);
    cmd.r[k] = kInf;
    cmd.singular[k] = false;
  }
  cmd.omega = 0.0;
  return cmd;
}

WheelCommands holdOnInvalidInput(const TrackerConfig& c, const PerWheel<double>& prev_delta,
                                 const PerWheel<double>& prev_V,
                                 const PerWheel<double>& measured_delta,
                                 const PerWheel<double>& prev_rate) {
  PerWheel<double> hold{}, v{};
  const double dw = c.limits.steer_accel_max * c.dt;
  for (std::size_t k = 0; k < kWheels; ++k) {
    hold[k] = std::isfinite(prev_delta[k]) ? prev_delta[k] : 0.0;
    const double w = std::isfinite(prev_rate[k]) ? prev_rate[k] : 0.0;
    hold[k] += (w - std::clamp(w, -dw, dw)) * c.dt;  // the rate braked towards 0
    v[k] = std::isfinite(prev_V[k]) ? prev_V[k] : 0.0;
  }
  WheelCommands cmd = stopCommand(c, hold, v);
  for (std::size_t k = 0; k < kWheels; ++k)
    if (std::isfinite(measured_delta[k])) {
      const SteeringArc arc = reachableArc(c.limits, cmd.delta[k], measured_delta[k], c.dt);
      cmd.delta[k] = std::clamp(cmd.delta[k], arc.lo, arc.hi);
    }
  return cmd;
}

WheelCommands brakeCommand(const TrackerConfig& c, const PerWheel<double>& prev_delta,
                           const PerWheel<double>& prev_V, const PerWheel<double>& measured_delta,
                           const PerWheel<double>& prev_rate) {
  WheelCommands cmd = holdOnInvalidInput(c, prev_delta, prev_V, measured_delta, prev_rate);
  double fastest = 0.0;
  for (double v : prev_V) fastest = std::max(fastest, std::isfinite(v) ? std::abs(v) : 0.0);
  const double dv = c.limits.drive_accel_max * c.dt;
  const double scale = fastest > dv ? (fastest - dv) / fastest : 0.0;
  for (std::size_t k = 0; k < kWheels; ++k)
    cmd.V[k] = std::isfinite(prev_V[k]) ? scale * prev_V[k] : 0.0;
  return cmd;
}

}  // namespace fourws::tracking
