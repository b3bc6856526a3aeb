#include "fourws/tracking/tracker.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "fourws/tracking/baseline_trackers.hpp"
#include "fourws/tracking/command_limits.hpp"
#include "fourws/tracking/optimizing_tracker.hpp"

namespace fourws::tracking {

namespace {

bool finiteInput(const TrackerInput& in) {
  if (!std::isfinite(in.t) || !std::isfinite(in.pose.x) || !std::isfinite(in.pose.y) ||
      !std::isfinite(in.pose.yaw) || !std::isfinite(in.pose_age))
    return false;
  for (std::size_t k = 0; k < kWheels; ++k)
    if (!std::isfinite(in.delta[k]) || !std::isfinite(in.delta_rate[k]) || !std::isfinite(in.V[k]))
      return false;
  return true;
}

TrackerStatus faultStatus(FaultCause cause) {
  switch (cause) {
    case FaultCause::Localization: return TrackerStatus::ErrorLocalization;
    case FaultCause::Actuator: return TrackerStatus::ErrorActuator;
    case FaultCause::Diverged: return TrackerStatus::ErrorDiverged;
    case FaultCause::None: break;
  }
  return TrackerStatus::Working;
}

}  // namespace

bool isFaultStatus(TrackerStatus r) {
  return r == TrackerStatus::ErrorDiverged || r == TrackerStatus::ErrorActuator ||
         r == TrackerStatus::ErrorLocalization;
}

void Tracker::monitorPath(const TrackerConfig& config, const ReferenceTrajectory& reference) {
  if (!monitor_) {
    monitor_.emplace(config, reference.nodes());
  } else {
    monitor_->setPath(reference.nodes());
  }
}

TrackerStatus Tracker::step(const TrackerInput& in, TrackerOutput& out) {
  const auto t0 = std::chrono::steady_clock::now();
  out.limited = false;
  out.solver_ran = false;
  TrackerStatus r = TrackerStatus::Working;
  if (fault_.cause == FaultCause::None && monitor_ && monitor_->config().faults.enabled && finiteInput(in)) {
    const FaultCause cause = monitor_->check(in, last_);
    if (cause != FaultCause::None) fault_ = monitor_->diagnosis();
  }
  if (fault_.cause != FaultCause::None) {
    brake(in, out);
    r = faultStatus(fault_.cause);
  } else {
    r = update(in, out);
  }
  if (!out.limited) out.unclamped = out.commands;
  out.previous_commands = last_;
  before_last_ = last_;
  last_ = out.commands;
  ++commands_;
  out.step_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void Tracker::brake(const TrackerInput& in, TrackerOutput& out) {
  const TrackerConfig& c = monitor_->config();
  PerWheel<double> prev_rate{};
  if (commands_ >= 2)
    for (std::size_t k = 0; k < kWheels; ++k)
      prev_rate[k] = (last_.delta[k] - before_last_.delta[k]) / c.dt;
  out.commands = brakeCommand(c, last_.delta, last_.V, in.delta, prev_rate);
  out.twist = Twist{};
  out.iterations = 0;
  out.mode = TrackerMode::Tracking;
}

void Tracker::reset() {
  restart();
  stats_ = {};
  last_ = {};
  before_last_ = {};
  commands_ = 0;
  fault_ = {};
  if (monitor_) monitor_->reset();
}

const char* toString(TrackerStatus r) {
  switch (r) {
    case TrackerStatus::Working: return "working";
    case TrackerStatus::Finished: return "finished";
    case TrackerStatus::FallbackShifted: return "fallback_shifted";
    case TrackerStatus::FallbackGeometric: return "fallback_geometric";
    case TrackerStatus::ErrorInvalidInput: return "error_invalid_input";
    case TrackerStatus::ErrorDiverged: return "error_diverged";
    case TrackerStatus::ErrorActuator: return "error_actuator";
    case TrackerStatus::ErrorLocalization: return "error_localization";
  }
  return "unknown";
}

TrackerKind parseTrackerKind(const std::string& name) {
  if (name == "ipopt") return TrackerKind::Ipopt;
  if (name == "nlopt") return TrackerKind::Nlopt;
  if (name == "direct") return TrackerKind::Direct;
  if (name == "swerve") return TrackerKind::Swerve;
  if (name == "ipopt-rbeta") return TrackerKind::IpoptRBeta;
  std::ostringstream os;
  os << "tracker = \"" << name << "\": must be one of ipopt, nlopt, direct, swerve, ipopt-rbeta";
  throw std::invalid_argument(os.str());
}

const char* toString(TrackerKind kind) {
  switch (kind) {
    case TrackerKind::Ipopt: return "ipopt";
    case TrackerKind::Nlopt: return "nlopt";
    case TrackerKind::Direct: return "direct";
    case TrackerKind::Swerve: return "swerve";
    case TrackerKind::IpoptRBeta: return "ipopt-rbeta";
  }
  return "unknown";
}

std::unique_ptr<Tracker> makeTracker(TrackerKind kind, const TrackerConfig& config,
                                     const ReferenceTrajectory& reference) {
  switch (kind) {
    case TrackerKind::Ipopt:
      return std::make_unique<OptimizingTracker>(SolverKind::Ipopt, config, reference);
    case TrackerKind::Nlopt:
      return std::make_unique<OptimizingTracker>(SolverKind::Nlopt, config, reference);
    case TrackerKind::Direct: return std::make_unique<DirectTracker>(config, reference);
    case TrackerKind::Swerve: return std::make_unique<SwerveTracker>(config, reference);
    case TrackerKind::IpoptRBeta: {
      TrackerConfig c = config;
      c.solver.chart = IcrChart::RadiusAzimuth;
      return std::make_unique<OptimizingTracker>(SolverKind::Ipopt, c, reference);
    }
  }
  throw std::invalid_argument("kind: unknown tracker kind");
}

}  // namespace fourws::tracking
