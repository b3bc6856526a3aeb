#include "fourws/plan_and_track/path_refinement.hpp"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "fourws/planning/heading_profile.hpp"
#include "fourws/planning/pose_path_check.hpp"
#include "fourws/tracking/reference_trajectory.hpp"

namespace fourws {
namespace {

void validate(const RefineOptions& o) {
  std::ostringstream os;
  if (!std::isfinite(o.range_margin) || o.range_margin < 0.0) {
    os << "range_margin = " << o.range_margin << ": must be finite and >= 0 (rad)";
  } else if (!std::isfinite(o.margin_weight) || o.margin_weight < 0.0) {
    os << "margin_weight = " << o.margin_weight << ": must be finite and >= 0";
  } else if (!std::isfinite(o.travel_weight) || o.travel_weight < 0.0) {
    os << "travel_weight = " << o.travel_weight << ": must be finite and >= 0 (s/rad)";
  } else if (!(o.time_limit > 0.0)) {
    os << "time_limit = " << o.time_limit << ": must be > 0 (s)";
  } else if (o.max_evaluations < 1) {
    os << "max_evaluations = " << o.max_evaluations << ": must be >= 1";
  } else if (!std::isfinite(o.step) || !(o.step > 0.0)) {
    os << "step = " << o.step << ": must be finite and > 0 (m)";
  } else if (!std::isfinite(o.spacing) || !(o.spacing > 0.0)) {
    os << "spacing = " << o.spacing << ": must be finite and > 0 (m)";
  }
  if (!os.str().empty()) throw std::invalid_argument(os.str());
}

}  // namespace

namespace {

// The objective of a timed reference: its duration plus the range-margin cost.
double objectiveOf(const tracking::ReferenceTrajectory* ref, const tracking::TrackerConfig& config,
                   const RefineOptions& options) {
  const double T = ref->duration();
  const double m = options.range_margin;
  const bool margin = m > 0.0 && options.margin_weight > 0.0, travel = options.travel_weight > 0.0;
  if (!margin && !travel) return T;
  const RobotGeometry& g = config.geometry;
  const double lo = config.limits.commandMin() + m, hi = config.limits.commandMax() - m;
  const double v = std::isfinite(config.limits.v_max) ? config.limits.v_max : 1.0;
  // Angles within +-inner are inside [lo, hi] without an atan2.
  const double inner = std::max(0.0, std::min(std::abs(lo), std::abs(hi)));
  const double inner_cos = lo < 0.0 && hi > 0.0 ? std::cos(std::min(inner, kPi)) : 2.0;
  double cost = 0.0, turned = 0.0;  // turned: mean steering travel of the wheels within legs, rad
  PerWheel<Eigen::Vector2d> prev{};
  for (int j = 0; j < ref->segmentCount(); ++j) {
    const Twist& xi = ref->segmentTwist(j);
    const auto& branch = ref->legs()[static_cast<std::size_t>(ref->segmentLeg(j))].branch;
    double ell = 0.0, depth = 0.0;
    PerWheel<Eigen::Vector2d> u{};
    for (int i = 0; i < kWheels; ++i) {
      const Eigen::Vector2d& w = g.wheel(i);
      u[static_cast<std::size_t>(i)] = Eigen::Vector2d(xi.vx - xi.omega * w.y(), xi.vy + xi.omega * w.x());
      ell = std::max(ell, u[static_cast<std::size_t>(i)].norm());
    }
    for (int i = 0; travel && i < kWheels; ++i) {
      // The angle between consecutive wheel directions (the same on either branch).
      const auto k = static_cast<std::size_t>(i);
      const double n = u[k].norm(), n0 = prev[k].norm();
      if (n <= 1e-6 * ell) continue;
      if (n0 > 0.0 && j > 0 && ref->segmentLeg(j) == ref->segmentLeg(j - 1)) {
        const double cr = prev[k].x() * u[k].y() - prev[k].y() * u[k].x(), dot = prev[k].dot(u[k]);
        turned += 0.25 * (dot > 0.99 * n * n0 ? std::abs(cr) / (n * n0) : std::abs(std::atan2(cr, dot)));
      }
      prev[k] = u[k];
    }
    for (int i = 0; margin && i < kWheels; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const double n = u[k].norm();
      if (n <= 1e-6 * ell) continue;
      const double b = branch[k] < 0.0 ? -1.0 : 1.0;
      if (b * u[k].x() >= n * inner_cos) continue;  // within [-inner, inner], inside [lo, hi]
      const double a = std::atan2(b * u[k].y(), b * u[k].x());
      depth = std::max(depth, planning::rangeMarginDepth(a, config.limits.commandMin(), config.limits.commandMax(), m));
    }
    cost += options.margin_weight * depth * ell / v;
  }
  return T + cost + options.travel_weight * turned;
}

// The search times its trials without the drift flips (flip_drift): its range-margin cost
// stands for them, and a trial that turns the body off the range's end passes through states
// a little past it, which the drift flips would charge a stop each (measured: the crab of
// PathRefinement.KeepsTheWheelsOffTheSteeringRangesEnds stayed at the end).
tracking::TrackerConfig searchConfig(const tracking::TrackerConfig& config) {
  tracking::TrackerConfig c = config;
  c.flip_drift = kInf;
  return c;
}

std::optional<tracking::ReferenceTrajectory> timed(const std::vector<Pose2>& path,
                                                   const tracking::TrackerConfig& config) {
  try {
    return tracking::ReferenceTrajectory::fromPath(path, config);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

// path[from..to] timed: its objective (+inf when it cannot be timed) and the pose indices
// (of `path`) where its legs after the first begin.
struct Section {
  double objective = std::numeric_limits<double>::infinity();
  double duration = std::numeric_limits<double>::infinity();
  std::vector<int> stops;
};
Section evaluate(const std::vector<Pose2>& path, int from, int to, const tracking::TrackerConfig& config,
                 const RefineOptions& options) {
  Section out;
  const std::vector<Pose2> part(path.begin() + from, path.begin() + to + 1);
  const auto ref = timed(part, config);
  if (!ref) return out;
  out.duration = ref->duration();
  out.objective = objectiveOf(&*ref, config, options);
  std::vector<int> node_pose{from};  // the reference's nodes: consecutive duplicates dropped
  for (int k = from + 1; k <= to; ++k) {
    const Pose2& p = path[static_cast<std::size_t>(k)];
    const Pose2& q = path[static_cast<std::size_t>(node_pose.back())];
    if (std::hypot(p.x - q.x, p.y - q.y) >= 1e-9 || std::abs(angleDiff(p.yaw, q.yaw)) >= 1e-9) node_pose.push_back(k);
  }
  for (std::size_t l = 1; l < ref->legs().size(); ++l)
    out.stops.push_back(node_pose[static_cast<std::size_t>(ref->legs()[l].first_segment)]);
  return out;
}

// The headings of `P` unwrapped (continuous from P[0].yaw): turns and shifts are added to these.
std::vector<double> unwrappedYaws(const std::vector<Pose2>& P) {
  std::vector<double> yaw(P.size());
  if (P.empty()) return yaw;
  yaw[0] = P[0].yaw;
  for (std::size_t k = 1; k < P.size(); ++k) yaw[k] = yaw[k - 1] + angleDiff(P[k].yaw, P[k - 1].yaw);
  return yaw;
}

// Runs of steps [first, last] of `P` with some wheel within options.range_margin of the
// range's ends (each wheel's direction folded into [-pi/2, pi/2], the constrained algorithm's
// angle); none when the margin costs nothing.
std::vector<std::pair<int, int>> nearEndRuns(const std::vector<Pose2>& P, const tracking::TrackerConfig& config,
                                             const RefineOptions& o) {
  std::vector<std::pair<int, int>> runs;
  if (!(o.range_margin > 0.0) || !(o.margin_weight > 0.0)) return runs;
  const double lo_m = config.limits.commandMin() + o.range_margin, hi_m = config.limits.commandMax() - o.range_margin;
  for (std::size_t k = 1; k < P.size(); ++k) {
    const Pose2& a = P[k - 1];
    const Pose2& b = P[k];
    const double c = std::cos(a.yaw), s = std::sin(a.yaw), dx = b.x - a.x, dy = b.y - a.y;
    const double vx = c * dx + s * dy, vy = -s * dx + c * dy, w = angleDiff(b.yaw, a.yaw);
    bool near = false;
    for (int i = 0; i < kWheels && !near; ++i) {
      const Eigen::Vector2d& q = config.geometry.wheel(i);
      const double ux = vx - w * q.y(), uy = vy + w * q.x();
      if (std::hypot(ux, uy) < 1e-9) continue;
      double d = std::atan2(uy, ux);
      if (std::cos(d) < 0.0) d = wrapToPi(d + kPi);
      near = d > hi_m || d < lo_m;
    }
    if (!near) continue;
    const int ki = static_cast<int>(k);
    if (!runs.empty() && runs.back().second >= ki - 2) runs.back().second = ki;
    else runs.push_back({ki, ki});
  }
  return runs;
}

constexpr double kTurns[] = {-30.0, -20.0, -15.0, -10.0, -5.0, 5.0, 10.0, 15.0, 20.0, 30.0};  // deg
constexpr int kHolds[] = {4, 8, 16, 32};
constexpr int kHoldReach = 2 * kHolds[std::size(kHolds) - 1];  // poses after a stop that a turn there changes
constexpr double kShifts[] = {-20.0, -15.0, -10.0, -6.0, -4.0, 4.0, 6.0, 10.0, 15.0, 20.0};  // deg
constexpr int kRamps[] = {4, 8, 16, 32};
// The passes' evaluations time longer sections than the search's average (measured on
// maze_corners: about twice); their share of a time-limited refinement is capped.
constexpr double kPassCost = 2.0;
constexpr double kPassShareMax = 0.2;

// Whether a turn at stops[i] can merge it with a neighbour: the next stop (or the one before)
// lies within the reach of a hold.
bool turnMayMerge(const std::vector<int>& stops, std::size_t i) {
  return (i + 1 < stops.size() && stops[i + 1] - stops[i] <= kHoldReach) ||
         (i > 0 && stops[i] - stops[i - 1] <= kHoldReach);
}

// Evaluations the turns may take on a path with these stops.
int turnEvaluations(const std::vector<int>& stops) {
  int n = 1;
  for (std::size_t i = 0; i < stops.size(); ++i)
    if (turnMayMerge(stops, i)) n += static_cast<int>(std::size(kTurns) * std::size(kHolds)) + 1;
  return n;
}

// A turn in place at each stop (turnInPlaceAtStops). Wheels parted by a rotation while driving
// leave the range one side at a time, a stop each (the demo's first corner: a stop there, then
// a flip 0.3 m on, as the body turns through the aisle); the body turned at a stop, where the
// robot stands anyway, and held while it drives off lets the wheels change branch in that stop.
// Each stop gets the best of these turns (by the objective of its section, with `config`'s
// reference) when it is free and the whole path's objective drops. `late(evaluations)` ends it.
template <class Late>
void turnAtStops(std::vector<Pose2>& P, const tracking::TrackerConfig& config, const maps::FootprintChecker& checker,
                 const RefineOptions& o, int keep_end, int& evaluations, int& accepted, const Late& late) {
  int N = static_cast<int>(P.size()) - 1;
  std::vector<double> yaw = unwrappedYaws(P);
  const double max_rot = o.spacing / checker.footprint().circumscribedRadius();
  const Section start = evaluate(P, 0, N, config, o);
  ++evaluations;
  std::vector<int> stops = start.stops;
  double whole = start.objective;
  std::vector<Pose2> best, trial;
  std::size_t next = 0;  // the stop to try next
  while (next < stops.size() && !late(evaluations)) {
    const std::size_t si = next++;
    const int st = stops[si];
    if (st < 1 || !turnMayMerge(stops, si)) continue;
    const int from = si >= 2 ? stops[si - 2] : 0, to = si + 2 < stops.size() ? stops[si + 2] : N;
    const double before = evaluate(P, from, to, config, o).objective;
    double best_objective = before - 1e-6;
    int best_n = 0;
    for (double turn : kTurns) {
      const double y1 = yaw[static_cast<std::size_t>(st)] + degToRad(turn);
      const int n = static_cast<int>(std::ceil(std::abs(degToRad(turn)) / max_rot));
      for (int w : kHolds) {
        if (st + 2 * w >= N - keep_end || late(evaluations)) continue;
        trial.assign(P.begin(), P.begin() + st + 1);
        for (int q = 1; q <= n; ++q) {
          const double y = yaw[static_cast<std::size_t>(st)] + (y1 - yaw[static_cast<std::size_t>(st)]) * q / n;
          trial.push_back({P[static_cast<std::size_t>(st)].x, P[static_cast<std::size_t>(st)].y, wrapToPi(y)});
        }
        // Held for w poses, then back to the planned headings over w more.
        bool fits = true;
        double prev_y = y1;
        for (int k = st + 1; k <= N; ++k) {
          const int q = k - st;
          const double ramp = q <= w ? 1.0 : (q < 2 * w ? 0.5 * (1.0 + std::cos(kPi * (q - w) / w)) : 0.0);
          const double y = yaw[static_cast<std::size_t>(k)] + ramp * (y1 - yaw[static_cast<std::size_t>(k)]);
          const double r = std::abs(y - prev_y), r0 = std::abs(yaw[static_cast<std::size_t>(k)] - yaw[static_cast<std::size_t>(k - 1)]);
          if (q <= 2 * w + 1) fits = fits && (r <= max_rot + 1e-9 || r <= r0 + 1e-12);
          prev_y = y;
          Pose2 pose = P[static_cast<std::size_t>(k)];
          pose.yaw = wrapToPi(y);
          trial.push_back(pose);
        }
        if (!fits) continue;
        const std::vector<Pose2> window(trial.begin() + (st - 1), trial.begin() + std::min(N + n, st + n + 2 * w + 1) + 1);
        if (!planning::posesFree(checker, window, o.step)) continue;
        const double after = evaluate(trial, from, to + n, config, o).objective;
        ++evaluations;
        if (after < best_objective) {
          best_objective = after;
          best.swap(trial);
          best_n = n;
        }
      }
    }
    if (best_n == 0) continue;
    // The stops after a section keep the branches it leaves them: judged on the whole path.
    const Section whole_after = evaluate(best, 0, N + best_n, config, o);
    ++evaluations;
    if (!(whole_after.objective < whole - 1e-6)) continue;
    P.swap(best);
    N = static_cast<int>(P.size()) - 1;
    yaw = unwrappedYaws(P);
    ++accepted;
    whole = whole_after.objective;
    // Go on at the first stop after this one's turn (the stops' poses have moved).
    stops = whole_after.stops;
    next = static_cast<std::size_t>(std::upper_bound(stops.begin(), stops.end(), st + best_n) - stops.begin());
  }
}

// Drops each pose equal to the one before it. A turn inserted at a stop and held over a turn in
// place that follows it (turnAtStops) makes those poses equal; they add no motion, and a path
// file may not repeat a line.
void dropRepeatedPoses(std::vector<Pose2>& P) {
  const auto same = [](const Pose2& a, const Pose2& b) { return a.x == b.x && a.y == b.y && a.yaw == b.yaw; };
  P.erase(std::unique(P.begin(), P.end(), same), P.end());
}

// The headings of each run with a wheel near the range's end shifted (refinePath's passes),
// judged by the reference as the tracker will follow it, drift flips included: the search's
// objective, without them, charges a crab held at the range's end only its margin cost, and
// misses the stops its drift flips make (maze_corners seed 5: 3.6 m of crab within 1 deg of
// sideways, 7 stops). Each run with a stop within a ramp's reach gets the best shift by +-4 to
// +-20 deg (ramps of 4-32 poses on either side) when it is free and the objective of the whole
// path drops.
template <class Late>
void shiftRuns(std::vector<Pose2>& P, const tracking::TrackerConfig& true_config, const maps::FootprintChecker& checker,
               const RefineOptions& o, int keep_end, int& evaluations, int& accepted, const Late& late) {
  const int N = static_cast<int>(P.size()) - 1;
  std::vector<double> yaw = unwrappedYaws(P);
  const double max_rot = o.spacing / checker.footprint().circumscribedRadius();
  Section whole = evaluate(P, 0, N, true_config, o);
  ++evaluations;
  const std::vector<std::pair<int, int>> runs = nearEndRuns(P, true_config, o);
  std::vector<Pose2> trial, best;
  for (const auto& run : runs) {
    if (late(evaluations)) break;
    const int r0 = run.first - 1, r1 = run.second;  // the run's poses
    const auto& st = whole.stops;
    // Only runs with a stop in their reach: the drift flips' stops are what the search missed.
    const auto in_reach = std::lower_bound(st.begin(), st.end(), r0 - kRamps[std::size(kRamps) - 1]);
    if (in_reach == st.end() || *in_reach > r1 + kRamps[std::size(kRamps) - 1]) continue;
    // The section: from the second stop before the run to the second after it.
    const auto it = std::lower_bound(st.begin(), st.end(), r0);
    const int from = it - st.begin() >= 2 ? *(it - 2) : 0;
    const auto jt = std::upper_bound(st.begin(), st.end(), r1);
    const int to = st.end() - jt >= 2 ? *(jt + 1) : N;
    double best_objective = evaluate(P, from, to, true_config, o).objective - 1e-6;
    ++evaluations;
    bool found = false;
    for (double amp_deg : kShifts)
      for (int w : kRamps) {
        const int a = std::max(0, r0 - w), b = std::min(N, r1 + w);
        if (b > N - keep_end || a < from || b > to || late(evaluations)) continue;
        trial = P;
        const double amp = degToRad(amp_deg);
        bool fits = true;
        double prev = yaw[static_cast<std::size_t>(a)];
        for (int k = std::max(1, a + 1); k <= b; ++k) {  // b < N: the ramp ends at 0 there
          const auto kk = static_cast<std::size_t>(k);
          const double out = k < r0 ? static_cast<double>(r0 - k) / w : (k > r1 ? static_cast<double>(k - r1) / w : 0.0);
          const double y = yaw[kk] + amp * 0.5 * (1.0 + std::cos(kPi * std::min(1.0, out)));
          const double r = std::abs(y - prev), r_before = std::abs(yaw[kk] - yaw[kk - 1]);
          fits = fits && (r <= max_rot + 1e-9 || r <= r_before + 1e-12);
          prev = y;
          trial[kk].yaw = wrapToPi(y);
        }
        if (!fits) continue;
        const std::vector<Pose2> window(trial.begin() + std::max(0, a - 1), trial.begin() + std::min(N, b + 1) + 1);
        if (!planning::posesFree(checker, window, o.step)) continue;
        const double after = evaluate(trial, from, to, true_config, o).objective;
        ++evaluations;
        if (after < best_objective) {
          best_objective = after;
          best.swap(trial);
          found = true;
        }
      }
    if (!found) continue;
    const Section whole_after = evaluate(best, 0, N, true_config, o);
    ++evaluations;
    if (!(whole_after.objective < whole.objective - 1e-6)) continue;
    P.swap(best);
    yaw = unwrappedYaws(P);
    whole = whole_after;
    ++accepted;
  }
}

}  // namespace

double refineObjective(const std::vector<Pose2>& path, const tracking::TrackerConfig& tracker_config,
                       const RefineOptions& options, double* duration) {
  const tracking::TrackerConfig config = searchConfig(tracker_config);
  const auto ref = timed(path, config);
  if (duration) *duration = ref ? ref->duration() : std::numeric_limits<double>::infinity();
  return ref ? objectiveOf(&*ref, config, options) : std::numeric_limits<double>::infinity();
}

RefineResult refinePath(const std::vector<Pose2>& path, const tracking::TrackerConfig& tracker_config,
                        const maps::FootprintChecker& checker, const RefineOptions& o) {
  const tracking::TrackerConfig config = searchConfig(tracker_config);
  validate(o);
  if (path.size() < 2) throw std::invalid_argument("path: needs at least two poses");
  const auto t0 = std::chrono::steady_clock::now();
  const auto late = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > o.time_limit;
  };
  RefineResult out;
  out.path = path;
  std::vector<Pose2>& P = out.path;
  const int N = static_cast<int>(P.size()) - 1;
  // Unwrapped yaws: the bumps are added to these.
  std::vector<double> yaw = unwrappedYaws(P);
  out.objective_before = refineObjective(P, config, o, &out.duration_before);
  out.duration_after = out.duration_before;
  out.evaluations = 1;
  if (!std::isfinite(out.objective_before) || N < 2) {
    out.objective_after = out.objective_before;
    return out;
  }
  const double rc = checker.footprint().circumscribedRadius();
  const double max_rot = o.spacing / rc;
  // Pose indices where the current reference stops (a leg begins): most time is lost there.
  // A change is judged on the path between the second stops before and after it (the
  // reference's speed is zero at a stop, so the times of the parts add up), the whole path
  // near its ends.
  Section whole = evaluate(P, 0, N, config, o);
  std::vector<int> stops = whole.stops;
  std::unordered_map<std::uint64_t, double> before_cache;  // section objectives of the current path
  std::vector<std::pair<int, int>> near_end;
  const auto findNearEnd = [&] { near_end = nearEndRuns(P, config, o); };
  findNearEnd();
  const int keep_end = std::min(20, N / 5);
  std::mt19937 rng(o.seed);
  const auto uniform = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  constexpr int kWidths[] = {2, 4, 8, 16, 32, 64};
  constexpr double kAmplitudes[] = {2.0, 5.0, 10.0, 20.0, 45.0, 90.0};  // deg
  std::vector<Pose2> trial;
  std::vector<double> trial_yaw;
  // The search leaves the passes after it (the turns at the stops, the shifts of the runs near
  // the range's ends) the share of the time that their evaluations may take against the
  // search's (kPassCost, at most kPassShareMax). They are not counted against max_evaluations
  // (at most 42 per stop and per run).
  const auto turn_share = [&] {
    const int shifts = static_cast<int>(near_end.size() * (std::size(kShifts) * std::size(kRamps) + 2)) + 1;
    return std::min(kPassShareMax, kPassCost * (turnEvaluations(stops) + shifts) / o.max_evaluations);
  };
  const auto search_done = [&] {
    return out.evaluations >= o.max_evaluations ||
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > (1.0 - turn_share()) * o.time_limit;
  };
  while (!search_done() && !o.cancel.stop_requested()) {
    int c = uniform(1, N - 1);
    if (!stops.empty() && uniform(0, 1) == 0) {
      c = std::clamp(stops[static_cast<std::size_t>(uniform(0, static_cast<int>(stops.size()) - 1))] + uniform(-8, 8), 1,
                     N - 1);
    }
    // 0-3 a heading bump, 4 a corner blend, 5 a shortcut, 6-7 headings averaged, 8-9 positions averaged,
    // 10-12 the headings of a run near the range's ends shifted (ramps of w on either side).
    const int kind = uniform(0, near_end.empty() ? 9 : 12);
    const bool blend = kind == 4 || kind == 5;
    const int w = kWidths[uniform(0, blend ? 3 : 5)];
    int a = std::max(0, c - w), b = std::min(N, c + w);
    trial = P;
    trial_yaw = yaw;
    bool changed = false;
    if (kind >= 10) {
      const auto& run = near_end[static_cast<std::size_t>(uniform(0, static_cast<int>(near_end.size()) - 1))];
      constexpr double kShifts[] = {8.0, 12.0, 16.0, 24.0, 35.0};  // deg
      const double amp = degToRad(kShifts[uniform(0, 4)]) * (uniform(0, 1) ? 1.0 : -1.0);
      const int r0 = run.first - 1, r1 = run.second;  // the run's poses
      a = std::max(0, r0 - w);
      b = std::min(N, r1 + w);
      for (int k = std::max(1, a + 1); k <= std::min(N - 1, b - 1); ++k) {
        const double out = k < r0 ? static_cast<double>(r0 - k) / w : (k > r1 ? static_cast<double>(k - r1) / w : 0.0);
        trial_yaw[static_cast<std::size_t>(k)] += amp * 0.5 * (1.0 + std::cos(kPi * std::min(1.0, out)));
        trial[static_cast<std::size_t>(k)].yaw = wrapToPi(trial_yaw[static_cast<std::size_t>(k)]);
      }
      changed = true;
    } else if (blend) {
      // The corner at c blended into the quadratic curve from P[a] over P[c] to P[b].
      const Eigen::Vector2d A(P[a].x, P[a].y), V(P[c].x, P[c].y), B(P[b].x, P[b].y);
      for (int k = a + 1; k < b; ++k) {
        const double t = static_cast<double>(k - a) / (b - a);
        // kind 5: the straight shortcut from P[a] to P[b] instead.
        const Eigen::Vector2d q = kind == 5 ? Eigen::Vector2d((1 - t) * A + t * B)
                                            : Eigen::Vector2d((1 - t) * (1 - t) * A + 2 * t * (1 - t) * V + t * t * B);
        changed = changed || std::hypot(q.x() - P[k].x, q.y() - P[k].y) > 1e-6;
        trial[static_cast<std::size_t>(k)].x = q.x();
        trial[static_cast<std::size_t>(k)].y = q.y();
      }
    } else if (kind >= 6) {
      // A moving average over +-h of the window's headings (kind 6-7) or positions (8-9).
      const int h = std::max(1, w / 4);
      for (int k = std::max(1, a + 1); k <= std::min(N - 1, b - 1); ++k) {
        double sy = 0.0, sx = 0.0, sp = 0.0;
        int n = 0;
        for (int q = std::max(0, k - h); q <= std::min(N, k + h); ++q, ++n) {
          sy += yaw[static_cast<std::size_t>(q)];
          sx += P[static_cast<std::size_t>(q)].x;
          sp += P[static_cast<std::size_t>(q)].y;
        }
        auto& t = trial[static_cast<std::size_t>(k)];
        if (kind <= 7) {
          trial_yaw[static_cast<std::size_t>(k)] = sy / n;
          t.yaw = wrapToPi(sy / n);
        } else {
          t.x = sx / n;
          t.y = sp / n;
        }
      }
      changed = true;
    } else {
      const double amp = degToRad(kAmplitudes[uniform(0, 5)]) * (uniform(0, 1) ? 1.0 : -1.0);
      for (int k = std::max(1, c - w + 1); k <= std::min(N - 1, c + w - 1); ++k) {
        trial_yaw[static_cast<std::size_t>(k)] += amp * 0.5 * (1.0 + std::cos(kPi * (k - c) / w));
        trial[static_cast<std::size_t>(k)].yaw = wrapToPi(trial_yaw[static_cast<std::size_t>(k)]);
      }
      changed = true;
    }
    // The last poses as planned (up to 1 m at 5 cm): the goal is approached as the plan does,
    // so the tracker settles the goal heading (a refined approach turning with the wheels at
    // the range's end left maze_corners 1.04 deg off, outside the 1 deg finish tolerance).
    if (!changed || b > N - keep_end) continue;
    // Spacing and rotation per step no larger than the output allows (or than before).
    bool fits = true;
    for (int k = std::max(1, a); k <= std::min(N, b + 1) && fits; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const double d = std::hypot(trial[i].x - trial[i - 1].x, trial[i].y - trial[i - 1].y);
      const double r = std::abs(trial_yaw[i] - trial_yaw[i - 1]);
      fits = (d <= o.spacing + 1e-9 || d <= std::hypot(P[i].x - P[i - 1].x, P[i].y - P[i - 1].y) + 1e-12) &&
             (r <= max_rot + 1e-9 || r <= std::abs(yaw[i] - yaw[i - 1]) + 1e-12);
    }
    if (!fits) continue;
    const std::vector<Pose2> window(trial.begin() + std::max(0, a - 1), trial.begin() + std::min(N, b + 1) + 1);
    if (!planning::posesFree(checker, window, o.step)) continue;
    // The stops around the window, two on each side where there are.
    int from = 0, to = N;
    {
      const auto it = std::lower_bound(stops.begin(), stops.end(), a - 1);
      if (it - stops.begin() >= 2) from = *(it - 2);
      const auto jt = std::upper_bound(stops.begin(), stops.end(), b + 1);
      if (stops.end() - jt >= 2) to = *(jt + 1);
    }
    const auto key = (static_cast<std::uint64_t>(from) << 32) | static_cast<std::uint64_t>(to);
    auto hit = before_cache.find(key);
    if (hit == before_cache.end()) hit = before_cache.emplace(key, evaluate(P, from, to, config, o).objective).first;
    const double before = hit->second;
    const Section after = evaluate(trial, from, to, config, o);
    ++out.evaluations;
    if (!(after.objective < before - 1e-6)) continue;
    before_cache.clear();
    P.swap(trial);
    yaw.swap(trial_yaw);
    ++out.accepted;
    // The stops inside the section are the new ones.
    std::vector<int> merged;
    for (int q : stops)
      if (q <= from) merged.push_back(q);
    merged.insert(merged.end(), after.stops.begin(), after.stops.end());
    for (int q : stops)
      if (q >= to) merged.push_back(q);
    stops.swap(merged);
    findNearEnd();
  }
  // The sum of the parts' changes is checked on the whole path: never worse than the input.
  const Section final_eval = evaluate(P, 0, static_cast<int>(P.size()) - 1, config, o);
  ++out.evaluations;
  if (!(final_eval.objective <= out.objective_before)) P = path;
  // Then two passes on what the search leaves of the budget, judged by the reference as the
  // tracker follows it (the drift flips included; each change lowers its objective on the
  // whole path): the runs near the range's ends shifted, then the turns in place at the stops
  // that remain (run before the search, the turns led it elsewhere, as often worse as better:
  // maze_corners).
  const auto passes_late = [&](int) { return late() || o.cancel.stop_requested(); };
  const int before_passes = out.accepted;
  shiftRuns(P, tracker_config, checker, o, keep_end, out.evaluations, out.accepted, passes_late);
  out.shifts = out.accepted - before_passes;
  turnAtStops(P, tracker_config, checker, o, keep_end, out.evaluations, out.accepted, passes_late);
  dropRepeatedPoses(P);
  out.objective_after = refineObjective(P, config, o, &out.duration_after);
  ++out.evaluations;
  out.changed = P.size() != path.size() || !std::equal(P.begin(), P.end(), path.begin(), [](const Pose2& a, const Pose2& b) {
                  return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
                });
  return out;
}

RefineResult turnInPlaceAtStops(const std::vector<Pose2>& path, const tracking::TrackerConfig& tracker_config,
                                const maps::FootprintChecker& checker, const RefineOptions& o) {
  const tracking::TrackerConfig config = searchConfig(tracker_config);  // for the objectives reported
  validate(o);
  if (path.size() < 2) throw std::invalid_argument("path: needs at least two poses");
  const auto t0 = std::chrono::steady_clock::now();
  RefineResult out;
  out.path = path;
  out.objective_before = refineObjective(path, config, o, &out.duration_before);
  out.objective_after = out.objective_before;
  out.duration_after = out.duration_before;
  out.evaluations = 1;
  if (!std::isfinite(out.objective_before)) return out;
  const int keep_end = std::min(20, (static_cast<int>(path.size()) - 1) / 5);
  turnAtStops(out.path, tracker_config, checker, o, keep_end, out.evaluations, out.accepted, [&](int evaluations) {
    return evaluations >= o.max_evaluations || o.cancel.stop_requested() ||
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > o.time_limit;
  });
  dropRepeatedPoses(out.path);
  out.objective_after = refineObjective(out.path, config, o, &out.duration_after);
  ++out.evaluations;
  out.changed = out.accepted > 0;
  return out;
}

}  // namespace fourws
