#pragma once
// The tracker soak (`fourws bench soak`, issue "hardening"): a tracker stepped a million times
// against random references and random states, every command checked against the limits
// (audited independently of the tracker's clamp: limit_audit.hpp) and for NaN, the heap measured between episodes for growth.

#include <cstdint>
#include <functional>
#include <string>

#include "fourws/config/robot_config.hpp"
#include "fourws/config/robot_plant.hpp"
#include "fourws/sim/sensors.hpp"
#include "fourws/eval/limit_audit.hpp"
#include "fourws/tracking/tracker.hpp"

namespace fourws::eval {

struct SoakOptions {
  long steps = 1000000;  ///< tracker steps in all, >= 1
  tracking::TrackerKind tracker = tracking::TrackerKind::Nlopt;
  std::uint64_t seed = 1;
  RobotConfig robot = RobotConfig::paper();  ///< geometry, limits, tracker config, actuators
  /// Each episode: a reference drawn from the analytic suite (eval::analyticSuite with the
  /// episode's seed: straight, circle, figure eight, crab, corner, u-turn, point turn, spiral,
  /// s-curve, a random path), started off the path by N(0, start_offset) m and
  /// N(0, start_yaw) rad with uniformly random steering angles, run to its end (or time limit,
  /// or at most episode_steps_max steps).
  double start_offset = 0.1, start_yaw = 0.1;
  long episode_steps_max = 4000;
  /// The plant each episode drives (seeded per episode) and the sensors between it and the
  /// perturbations below.
  config::PlantKind plant = config::PlantKind::Kinematic;
  sim::SensorOptions sensors = sim::SensorOptions::ideal();
  /// The measured state (what the tracker gets) is the sensors' measurement plus: a pose offset that
  /// jumps by N(0, jump_sigma) m / N(0, jump_yaw_sigma) rad with probability jump_probability
  /// a step (a relocalisation) and otherwise decays 1 % a step; pose noise N(0, pose_noise) m
  /// and rad every step; steering-rate noise N(0, rate_noise) rad/s. With nan_probability a step
  /// one measured value is NaN: the tracker must answer ErrorInvalidInput with a finite command.
  /// The tracker's fault detection is off (TrackerConfig::faults): these are faults by design.
  double jump_probability = 0.01, jump_sigma = 0.05, jump_yaw_sigma = 0.05;
  double pose_noise = 0.002, rate_noise = 0.02, nan_probability = 1e-4;
  /// Heap in use is first sampled after this many episodes (Ipopt's and the allocator's
  /// one-off set-up done); growth is measured against that sample.
  int warmup_episodes = 5;
  /// Called after every episode with the share of steps done, in [0, 1].
  std::function<void(double)> on_progress{};
};

struct SoakResult {
  long steps = 0, episodes = 0, episodes_finished = 0;
  /// The independent audit of every finite command (limit_audit.hpp): per kind the steps
  /// that break it and the worst excess.
  LimitAudit audit;
  long violations = 0;  ///< audit.violating_steps: steps whose command breaks any limit
  long non_finite_commands = 0;   ///< commands with a NaN or infinite delta or V
  long nan_inputs = 0;            ///< steps given a NaN measurement
  long invalid_input_results = 0; ///< ErrorInvalidInput answers (must equal nan_inputs)
  long fallbacks = 0, resteers = 0;
  /// The final clamp (tracking::enforceLimits): every step it changed; of the steps that ran
  /// the solver (solver_steps), those it changed, their share, those of them that had
  /// converged, and the largest change of an angle (rad) and of a wheel speed (m/s) there.
  long limited_steps = 0, solver_steps = 0, clamped_steps = 0, clamped_converged = 0;
  double clamped_share = 0.0, clamp_max_delta_change = 0.0, clamp_max_speed_change = 0.0;
  /// Sum over all steps and wheels of |delta| + |V| of the commands: equal runs, equal sums.
  double command_fingerprint = 0.0;
  double max_step_seconds = 0.0;  ///< wall time of the slowest Tracker::step
  double wall_seconds = 0.0;
  /// Heap bytes in use (glibc mallinfo2, all trackers destroyed) after the warm-up episodes,
  /// at most afterwards, and after the last episode; -1 if never sampled.
  long long heap_baseline = -1, heap_max = -1, heap_last = -1;
  long rss_kb_baseline = -1, rss_kb_last = -1;  ///< resident set (/proc/self/statm)
  std::string first_problem;  ///< the first violation or NaN: episode, step, what
  bool clean() const {
    return violations == 0 && non_finite_commands == 0 && invalid_input_results == nan_inputs;
  }
};

/// Runs the soak. Deterministic per seed except the timings and heap figures.
/// @throws std::invalid_argument for invalid options (steps < 1, negative sigmas, ...).
SoakResult runSoak(const SoakOptions& options);

}  // namespace fourws::eval
