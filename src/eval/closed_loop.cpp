#include "fourws/eval/closed_loop.hpp"

#include <algorithm>
#include <cmath>

#include "fourws/angles.hpp"
#include "fourws/eval/fault_injector.hpp"
#include "fourws/tracking/path_progress.hpp"

namespace fourws::eval {
using namespace fourws::tracking;

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

TrackerInput measuredInput(const sim::SimState& st, double t) {
  TrackerInput in;
  in.t = t;
  in.pose = st.pose;
  for (std::size_t i = 0; i < kWheels; ++i) {
    in.delta[i] = st.wheels[i].delta;
    in.delta_rate[i] = st.wheels[i].delta_rate;
    in.V[i] = st.wheels[i].V;
  }
  return in;
}

bool clampChanged(const TrackerOutput& out) {
  if (!out.limited) return false;
  for (std::size_t i = 0; i < kWheels; ++i)
    if (std::abs(out.commands.delta[i] - out.unclamped.delta[i]) > 1e-6 ||
        std::abs(out.commands.V[i] - out.unclamped.V[i]) > 1e-6)
      return true;
  return false;
}

TrackingRun runTracking(Tracker& tracker, const ReferenceTrajectory& reference,
                        const TrackerConfig& config, const RunOptions& options) {
  config.validate();
  sim::SimulatorOptions so;
  so.internal_dt = options.internal_dt;
  so.seed = options.seed;
  sim::KinematicPlant plant(config.geometry, options.actuators, so,
                            options.start.value_or(reference.nodes().front()),
                            options.start_delta);
  return runTracking(tracker, reference, config, plant, options);
}

TrackingRun runTracking(Tracker& tracker, const ReferenceTrajectory& reference,
                        const TrackerConfig& config, sim::Plant& plant,
                        const RunOptions& options) {
  config.validate();
  const Pose2 start = options.start.value_or(reference.nodes().front());
  FaultInjector injector(options.faults);
  injector.requireSupported(plant);
  plant.reset(start, options.start_delta);
  MeasuredRobot measured(config.geometry, options.sensors,
                         options.estimator.value_or(estimatorFor(options.sensors)), options.seed);
  const double dt = config.dt;
  const double limit =
      options.time_limit > 0.0 ? options.time_limit : 2.0 * reference.duration() + 10.0;
  PathProgress progress(reference.nodes(), config.geometry.p());
  PathProgress measured_progress(reference.nodes(), config.geometry.p());

  TrackingRun run;
  run.samples.reserve(static_cast<std::size_t>(limit / dt) + 16);
  // The audit's "previous commands" before the first one: the steering angles the tracker
  // measured at rest (what it starts from; with ideal sensors options.start_delta).
  std::optional<CommandStreamAuditor> auditor;
  bool finished = false, faulted = false;
  std::size_t completion = 0;
  double stop_until = 0.0;
  FaultReport& report = run.fault;
  report.injected = injector.faults();
  report.t = injector.firstTime();
  Pose2 last_pose = start;
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (!finished && !faulted && t >= limit) break;
    injector.apply(t, plant, measured.sensors());
    const sim::PlantState& st = plant.state();
    RunSample s;
    s.t = t;
    s.pose = st.pose;
    s.twist = st.twist;
    s.contact = st.contact;
    for (std::size_t i = 0; i < kWheels; ++i) {
      s.delta[i] = st.wheels[i].delta;
      s.V[i] = st.wheels[i].V;
    }
    s.measured = measured.measure(st, t);
    const sim::Measurement& meas = measured.readings();
    s.measured_twist = meas.odometry;
    s.measured_slip = meas.odometry_residual;
    const PathProgress::Projection mp = measured_progress.update(s.measured.pose);
    s.measured_cross_track = mp.distance;
    s.measured_heading_error = mp.heading_error;
    s.result = tracker.step(s.measured, s.output);
    s.solve_seconds = s.output.step_seconds;
    const PathProgress::Projection pr = progress.update(st.pose);
    s.cross_track = pr.distance;
    s.heading_error = pr.heading_error;
    if (!auditor) auditor.emplace(config.geometry, config.limits, dt, s.measured.delta);
    s.audit = auditor->next(s.output.commands.delta, s.output.commands.V, s.measured.delta);
    plant.step(s.output.commands, dt);
    s.slip = sim::wheelSlipResidual(plant, config.geometry);
    run.samples.push_back(s);
    // Distance after the fault (or after a false alarm), on the true pose.
    const Pose2& now = plant.state().pose;
    if ((report.t && t + dt > *report.t + 1e-9) || (!report.t && faulted))
      report.distance_after += std::hypot(now.x - last_pose.x, now.y - last_pose.y);
    last_pose = now;
    if (!finished && !faulted && isFaultStatus(s.result)) {
      faulted = true;
      completion = run.samples.size() - 1;
      stop_until = t + options.stop_time;
      report.detected = true;
      report.detected_at = t;
      report.result = toString(s.result);
      report.check = tracker.fault().check;
      report.wheel = tracker.fault().wheel;
      report.value = tracker.fault().value;
      report.bound = tracker.fault().bound;
    }
    if (faulted) {
      const Twist& tw = plant.state().twist;
      if (std::hypot(tw.vx, tw.vy) + config.geometry.p() * std::abs(tw.omega) < 0.01) {
        report.stopped = true;
        report.stopped_at = t + dt;
        break;
      }
      if (t >= stop_until) break;
    }
    if (options.on_progress)
      options.on_progress(std::min(0.999, t / std::max(reference.duration(), dt)));
    if (!finished && s.result == TrackerStatus::Finished) {
      finished = true;
      completion = run.samples.size() - 1;
      stop_until = t + options.stop_time;
    }
    if (finished) {
      // Stopped: zero commands and the wheels at rest (within the speed noise).
      bool still = true;
      for (std::size_t i = 0; i < kWheels; ++i)
        still = still && s.output.commands.V[i] == 0.0 && std::abs(plant.state().wheels[i].V) < 0.02;
      if (still || t >= stop_until) break;
    }
  }
  RunOutcome outcome;
  outcome.tracker_finished = finished;
  outcome.completion_index =
      finished || faulted ? completion : (run.samples.empty() ? 0 : run.samples.size() - 1);
  if (options.on_progress) options.on_progress(1.0);
  const Pose2& end = reference.nodes().back();
  if (!run.samples.empty()) {
    const Pose2& at = run.samples[outcome.completion_index].pose;
    outcome.finish_position_error = std::hypot(at.x - end.x, at.y - end.y);
    outcome.finish_heading_error = std::abs(angleDiff(at.yaw, end.yaw));
  }
  // Honest: a Finished after the tracker's finish_timeout, away from the end, is not finished.
  outcome.finished = finished &&
                     outcome.finish_position_error <= config.finish_position_tolerance &&
                     outcome.finish_heading_error <= config.finish_heading_tolerance;
  const Pose2& fin = plant.state().pose;
  outcome.final_position_error = std::hypot(fin.x - end.x, fin.y - end.y);
  outcome.time_bound = timeOptimalBound(reference, config, options.start_delta);
  run.metrics = computeMetrics(run.samples, outcome, reference, tracker.stats());
  return run;
}

double timeOptimalBound(const ReferenceTrajectory& reference, const TrackerConfig& config,
                        const PerWheel<double>& start_delta) {
  TrackerConfig full = config;
  full.reference_margin = 1.0;
  return ReferenceTrajectory::fromPath(reference.nodes(), full, start_delta).duration();
}

RunMetrics computeMetrics(const std::vector<RunSample>& samples, const RunOutcome& o,
                          const ReferenceTrajectory& reference, const TrackerStats& stats) {
  RunMetrics m;
  m.finished = o.finished;
  m.tracker_finished = o.tracker_finished;
  m.time_bound = o.time_bound;
  m.reference_duration = reference.duration();
  m.finish_position_error = o.finish_position_error;
  m.finish_heading_error = o.finish_heading_error;
  m.final_position_error = o.final_position_error;
  m.fallbacks = stats.fallbacks_shifted + stats.fallbacks_geometric;
  m.cold_restarts = stats.cold_restarts;
  m.resteers = stats.resteers;
  if (samples.empty()) return m;
  const std::size_t completion = std::min(o.completion_index, samples.size() - 1);
  m.completion_time = samples[completion].t;
  m.completion_ratio = m.time_bound > 0.0 ? m.completion_time / m.time_bound : 0.0;
  m.reference_ratio =
      m.reference_duration > 0.0 ? m.completion_time / m.reference_duration : 0.0;
  double sum_ct = 0.0, sum_h = 0.0, sum_slip = 0.0;
  long sum_iter = 0;
  std::vector<double> times, utilization;
  times.reserve(samples.size());
  utilization.reserve(samples.size());
  double sum_pose_err = 0.0;
  PerWheel<double> last_sign{};
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const RunSample& s = samples[k];
    if (k <= completion) {
      sum_ct += s.cross_track * s.cross_track;
      sum_h += s.heading_error * s.heading_error;
      m.max_cross_track = std::max(m.max_cross_track, s.cross_track);
      ++m.steps;
    }
    sum_slip += s.slip;
    double step_util = 0.0;
    for (const sim::WheelContact& c : s.contact) {
      step_util = std::max(step_util, c.utilization);
      if (c.in_contact) {
        m.slip_speed_max = std::max(m.slip_speed_max, std::abs(c.slip_speed));
        m.slip_angle_max = std::max(m.slip_angle_max, std::abs(c.slip_angle));
      }
    }
    utilization.push_back(step_util);
    m.friction_utilization_max = std::max(m.friction_utilization_max, step_util);
    const double pe = std::hypot(s.measured.pose.x - s.pose.x, s.measured.pose.y - s.pose.y);
    sum_pose_err += pe * pe;
    m.max_pose_error = std::max(m.max_pose_error, pe);
    m.step_max = std::max(m.step_max, s.solve_seconds);
    m.audit.add(s.audit);
    const bool clamped = clampChanged(s.output);
    m.clamped_all_steps += clamped;
    if (s.output.solver_ran) {
      ++m.solver_steps;
      times.push_back(s.solve_seconds);
      sum_iter += s.output.iterations;
      m.max_iterations = std::max<long>(m.max_iterations, s.output.iterations);
      if (clamped) {
        ++m.clamped_steps;
        m.clamped_converged += s.result == TrackerStatus::Working;
        for (std::size_t i = 0; i < kWheels; ++i) {
          m.clamp_max_delta_change =
              std::max(m.clamp_max_delta_change,
                       std::abs(s.output.commands.delta[i] - s.output.unclamped.delta[i]));
          m.clamp_max_speed_change = std::max(
              m.clamp_max_speed_change, std::abs(s.output.commands.V[i] - s.output.unclamped.V[i]));
        }
      }
    }
    for (std::size_t i = 0; i < kWheels; ++i) {
      const double v = s.output.commands.V[i];
      if (std::abs(v) > 0.02) {
        const double sg = v > 0.0 ? 1.0 : -1.0;
        if (last_sign[i] != 0.0 && sg != last_sign[i]) ++m.flips;
        last_sign[i] = sg;
      }
      if (k > 0) m.steering_travel += std::abs(s.delta[i] - samples[k - 1].delta[i]);
    }
  }
  m.limit_violations = m.audit.violating_steps;
  const double n = static_cast<double>(m.steps);
  m.rms_cross_track = std::sqrt(sum_ct / n);
  m.rms_heading = std::sqrt(sum_h / n);
  m.mean_slip = sum_slip / static_cast<double>(samples.size());
  m.friction_utilization_p99 = quantile(utilization, 0.99);
  m.rms_pose_error = std::sqrt(sum_pose_err / static_cast<double>(samples.size()));
  if (m.solver_steps > 0) {
    const double ns = static_cast<double>(m.solver_steps);
    m.mean_iterations = static_cast<double>(sum_iter) / ns;
    m.clamped_share = static_cast<double>(m.clamped_steps) / ns;
    m.solve_p50 = quantile(times, 0.5);
    m.solve_p99 = quantile(times, 0.99);
    m.solve_max = *std::max_element(times.begin(), times.end());
  }
  return m;
}

}  // namespace fourws::eval
