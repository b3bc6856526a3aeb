#include "fourws/eval/soak.hpp"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "fourws/angles.hpp"
#include "fourws/sim/random.hpp"
#include "fourws/sim/plant.hpp"
#include "fourws/tracking/reference_trajectory.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/eval/measured_robot.hpp"
#include "fourws/eval/suite_paths.hpp"

namespace fourws::eval {
namespace {

long long heapInUse() { return static_cast<long long>(mallinfo2().uordblks); }

long residentKb() {
  long pages_total = 0, pages_resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return -1;
  const int n = std::fscanf(f, "%ld %ld", &pages_total, &pages_resident);
  std::fclose(f);
  return n == 2 ? pages_resident * 4 : -1;  // 4 KiB pages
}

bool finiteCommand(const WheelCommands& c) {
  for (std::size_t i = 0; i < kWheels; ++i)
    if (!std::isfinite(c.delta[i]) || !std::isfinite(c.V[i])) return false;
  return true;
}

void checkOptions(const SoakOptions& o) {
  auto nonNegative = [](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      std::ostringstream os;
      os << name << " = " << v << ": must be finite and >= 0";
      throw std::invalid_argument(os.str());
    }
  };
  if (o.steps < 1) throw std::invalid_argument("steps = " + std::to_string(o.steps) + ": must be >= 1");
  if (o.episode_steps_max < 1)
    throw std::invalid_argument("episode_steps_max = " + std::to_string(o.episode_steps_max) +
                                ": must be >= 1");
  nonNegative(o.start_offset, "start_offset");
  nonNegative(o.start_yaw, "start_yaw");
  nonNegative(o.jump_sigma, "jump_sigma");
  nonNegative(o.jump_yaw_sigma, "jump_yaw_sigma");
  nonNegative(o.pose_noise, "pose_noise");
  nonNegative(o.rate_noise, "rate_noise");
  for (const auto& [v, name] : {std::pair{o.jump_probability, "jump_probability"},
                                std::pair{o.nan_probability, "nan_probability"}})
    if (!(v >= 0.0 && v <= 1.0)) {
      std::ostringstream os;
      os << name << " = " << v << ": must be in [0, 1]";
      throw std::invalid_argument(os.str());
    }
  if (o.warmup_episodes < 0) throw std::invalid_argument("warmup_episodes: must be >= 0");
  o.robot.validate();
  o.sensors.validate();
}

// One episode of the soak (SoakOptions): adds its steps and findings to `res`.
void runEpisode(const SoakOptions& o, sim::Random& rng, SoakResult& res) {
  tracking::TrackerConfig config = o.robot.trackerConfig();
  // The soak's jumps and NaNs are faults by design: with fault detection on, every episode
  // would end braking after its first jump (the brake's limits are tested in tests/tracking).
  config.faults.enabled = false;
  const double dt = config.dt;
  const std::uint64_t episode_seed = rng.nextU64();
  // The reference: one of the analytic suite (its random path seeded per episode).
  std::vector<eval::SuitePath> suite = eval::analyticSuite(episode_seed, 1);
  const std::size_t pick = static_cast<std::size_t>(rng.nextU64() % suite.size());
  const tracking::ReferenceTrajectory ref =
      tracking::ReferenceTrajectory::fromPath(suite[pick].poses, config);
  suite.clear();

  Pose2 start = ref.nodes().front();
  start.x += o.start_offset * rng.normal();
  start.y += o.start_offset * rng.normal();
  start.yaw = wrapToPi(start.yaw + o.start_yaw * rng.normal());
  PerWheel<double> start_delta{};
  for (auto& d : start_delta)
    d = o.robot.limits.steer_min +
        rng.uniform() * (o.robot.limits.steer_max - o.robot.limits.steer_min);
  const std::unique_ptr<sim::Plant> plant =
      config::makePlant(o.plant, o.robot, o.robot.actuators(), episode_seed, start, start_delta);
  MeasuredRobot measured(config.geometry, o.sensors, estimatorFor(o.sensors), episode_seed);
  auto tracker = tracking::makeTracker(o.tracker, config, ref);

  const long limit_steps = std::min<long>(
      o.episode_steps_max, static_cast<long>((2.0 * ref.duration() + 10.0) / dt) + 1);
  // Before the first command the audit starts from the angles the tracker measured at rest.
  std::optional<CommandStreamAuditor> auditor;
  double off_x = 0.0, off_y = 0.0, off_yaw = 0.0;
  bool finished = false;
  long stop_steps = 0;
  for (long k = 0; k < limit_steps && res.steps < o.steps; ++k) {
    const tracking::TrackerInput& meas = measured.measure(plant->state(), static_cast<double>(k) * dt);
    const Pose2& est = meas.pose;
    if (rng.uniform() < o.jump_probability) {
      off_x += o.jump_sigma * rng.normal();
      off_y += o.jump_sigma * rng.normal();
      off_yaw += o.jump_yaw_sigma * rng.normal();
    } else {
      off_x *= 0.99;
      off_y *= 0.99;
      off_yaw *= 0.99;
    }
    tracking::TrackerInput in;
    in.t = static_cast<double>(k) * dt;
    in.pose = {est.x + off_x + o.pose_noise * rng.normal(),
               est.y + off_y + o.pose_noise * rng.normal(),
               wrapToPi(est.yaw + off_yaw + o.pose_noise * rng.normal())};
    for (std::size_t i = 0; i < kWheels; ++i) {
      in.delta[i] = meas.delta[i];
      in.delta_rate[i] = meas.delta_rate[i] + o.rate_noise * rng.normal();
      in.V[i] = meas.V[i];
    }
    // Not in an episode's first input: the audit measures the first command against the wheel
    // angles the tracker was given then, and a tracker that never saw a wheel's angle cannot
    // keep to a rate limit from it (it held that wheel at 0). The draws stay the same.
    const bool nan_drawn = rng.uniform() < o.nan_probability;
    const bool nan_input = nan_drawn && k > 0;
    if (nan_drawn) {
      const std::uint64_t field = rng.nextU64() % 4;
      const std::size_t wheel = field >= 2 ? static_cast<std::size_t>(rng.nextU64() % kWheels) : 0;
      const double nan = std::numeric_limits<double>::quiet_NaN();
      if (nan_input) {
        ++res.nan_inputs;
        switch (field) {
          case 0: in.pose.x = nan; break;
          case 1: in.pose.yaw = nan; break;
          case 2: in.delta_rate[wheel] = nan; break;
          default: in.delta[wheel] = nan; break;
        }
      }
    }
    tracking::TrackerOutput out;
    const tracking::TrackerStatus r = tracker->step(in, out);
    const double secs = out.step_seconds;
    res.max_step_seconds = std::max(res.max_step_seconds, secs);
    ++res.steps;
    if (r == tracking::TrackerStatus::ErrorInvalidInput) ++res.invalid_input_results;
    const bool clamped = clampChanged(out);
    if (clamped) ++res.limited_steps;
    if (out.solver_ran) {
      ++res.solver_steps;
      if (clamped) {
        ++res.clamped_steps;
        res.clamped_converged += r == tracking::TrackerStatus::Working;
        for (std::size_t i = 0; i < kWheels; ++i) {
          res.clamp_max_delta_change = std::max(
              res.clamp_max_delta_change, std::abs(out.commands.delta[i] - out.unclamped.delta[i]));
          res.clamp_max_speed_change = std::max(
              res.clamp_max_speed_change, std::abs(out.commands.V[i] - out.unclamped.V[i]));
        }
      }
    }

    auto problem = [&](const std::string& what) {
      if (!res.first_problem.empty()) return;
      std::ostringstream os;
      os << "episode " << res.episodes << " (seed " << episode_seed << ", path "
         << pick << "), step " << k << ": " << what;
      res.first_problem = os.str();
    };
    if (!finiteCommand(out.commands)) {
      ++res.non_finite_commands;
      problem(nan_input ? "non-finite command (NaN input)" : "non-finite command");
      break;  // the simulator refuses it; the episode cannot go on
    }
    // The limits against the measured wheel angles (before any NaN was put in), as
    // runTracking audits them.
    if (!auditor) auditor.emplace(config.geometry, config.limits, dt, meas.delta);
    const CommandAudit c = auditor->next(out.commands.delta, out.commands.V, meas.delta);
    if (!c.ok()) problem(std::string(nan_input ? "(NaN input) " : "") + "limit violation: " + describe(c));
    for (std::size_t i = 0; i < kWheels; ++i)
      res.command_fingerprint += std::abs(out.commands.delta[i]) + std::abs(out.commands.V[i]);
    plant->step(out.commands, dt);
    if (r == tracking::TrackerStatus::Finished) finished = true;
    if (finished && ++stop_steps > 50) break;  // a second of stop commands, then the next
  }
  if (auditor) res.audit.merge(auditor->totals());
  res.violations = res.audit.violating_steps;
  res.fallbacks += tracker->stats().fallbacks_shifted + tracker->stats().fallbacks_geometric;
  res.resteers += tracker->stats().resteers;
  res.episodes_finished += finished;
}

}  // namespace

SoakResult runSoak(const SoakOptions& o) {
  checkOptions(o);
  sim::Random rng(o.seed);
  SoakResult res;
  const auto wall0 = std::chrono::steady_clock::now();

  while (res.steps < o.steps) {
    runEpisode(o, rng, res);  // everything it allocates is freed when it returns
    ++res.episodes;
    if (res.episodes == o.warmup_episodes || (o.warmup_episodes == 0 && res.episodes == 1)) {
      res.heap_baseline = res.heap_max = heapInUse();
      res.rss_kb_baseline = residentKb();
    } else if (res.heap_baseline >= 0) {
      res.heap_max = std::max(res.heap_max, heapInUse());
    }
    if (o.on_progress) o.on_progress(static_cast<double>(res.steps) / static_cast<double>(o.steps));
  }
  if (res.solver_steps > 0)
    res.clamped_share =
        static_cast<double>(res.clamped_steps) / static_cast<double>(res.solver_steps);
  if (res.heap_baseline >= 0) {
    res.heap_last = heapInUse();
    res.rss_kb_last = residentKb();
  }
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace fourws::eval
