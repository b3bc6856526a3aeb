#include "fourws/planning/heading_profile.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "fourws/planning/pose_path_check.hpp"

namespace fourws::planning {
namespace {

using Vec = Eigen::Vector2d;
constexpr int kUnset = 16;   // no drive branch chosen yet (before the first motion)
constexpr int kMasks = 17;   // 16 branch masks (bit i: wheel i drives backwards) + unset
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxStep = 3;  // heading grid steps per position step

// Rest-to-rest steering time under a rate and acceleration limit.
double steerTime(double angle, double rate, double accel) {
  angle = std::abs(angle);
  if (angle >= rate * rate / accel) return angle / rate + rate / accel;
  return 2.0 * std::sqrt(angle / accel);
}

void validate(const HeadingProblem& p, double step) {
  std::ostringstream os;
  if (p.positions.empty()) {
    os << "positions: empty";
  } else if (p.mode == HeadingMode::Free) {
    os << "mode = free: headings are chosen only for auto, tangent or fixed";
  } else if (!std::isfinite(p.start_yaw) || !std::isfinite(p.goal_yaw)) {
    os << "start_yaw = " << p.start_yaw << ", goal_yaw = " << p.goal_yaw << ": must be finite";
  } else if (!std::isfinite(p.spacing) || !(p.spacing > 0.0)) {
    os << "spacing = " << p.spacing << ": must be finite and > 0 (m)";
  } else if (!std::isfinite(step) || !(step > 0.0)) {
    os << "step = " << step << ": must be finite and > 0 (m)";
  } else if (!(p.time_limit > 0.0)) {
    os << "time_limit = " << p.time_limit << ": must be > 0 (s)";
  } else if (!std::isfinite(p.flip_hysteresis) || p.flip_hysteresis < 0.0) {
    os << "flip_hysteresis = " << p.flip_hysteresis << ": must be finite and >= 0 (rad)";
  } else if (!(p.resteer_angle > 0.0)) {
    os << "resteer_angle = " << p.resteer_angle << ": must be > 0 (rad; +inf: no junction cost)";
  } else if (!std::isfinite(p.range_margin) || p.range_margin < 0.0) {
    os << "range_margin = " << p.range_margin << ": must be finite and >= 0 (rad)";
  } else if (!std::isfinite(p.margin_weight) || p.margin_weight < 0.0) {
    os << "margin_weight = " << p.margin_weight << ": must be finite and >= 0";
  } else {
    for (std::size_t k = 0; k < p.positions.size(); ++k) {
      if (!p.positions[k].allFinite()) {
        os << "positions[" << k << "]: must be finite";
        break;
      }
    }
  }
  if (!os.str().empty()) throw std::invalid_argument(os.str());
}

// The pieces emit() splits a rotation by `turn` into, so that no piece turns by more than
// spacing / rc (0 for no rotation); the search checks the same poses (Search::motionFree).
int rotationPieces(double rc, double turn, double spacing) {
  return static_cast<int>(std::ceil(rc * std::abs(turn) / spacing - 1e-9));
}

// Poses from node positions and unwrapped node yaws (after turning in place by turns[k] at
// node k), a step split where it would rotate the body by more than spacing / rc; at the end,
// turning by end_turn onto goal_yaw.
std::vector<Pose2> emit(const std::vector<Vec>& pos, const std::vector<double>& yaw, const std::vector<double>& turns,
                        double start_yaw, double goal_yaw, double end_turn, double spacing, double rc) {
  std::vector<Pose2> out{{pos[0].x(), pos[0].y(), wrapToPi(start_yaw)}};
  double y = start_yaw;
  const auto rotateTo = [&](const Vec& p, double target) {
    const int n = rotationPieces(rc, target - y, spacing);
    for (int i = 1; i <= n; ++i) out.push_back({p.x(), p.y(), wrapToPi(y + (target - y) * i / n)});
    y = target;
  };
  rotateTo(pos[0], yaw[0]);
  for (std::size_t k = 1; k < pos.size(); ++k) {
    const double arrival = yaw[k] - turns[k];
    // Split a step that rotates by more than spacing / rc (the same linear motion).
    const int n = std::max(1, rotationPieces(rc, arrival - y, spacing));
    for (int i = 1; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      const Vec q = pos[k - 1] + t * (pos[k] - pos[k - 1]);
      out.push_back({q.x(), q.y(), wrapToPi(y + t * (arrival - y))});
    }
    y = arrival;
    if (turns[k] != 0.0) rotateTo(pos[k], yaw[k]);
  }
  rotateTo(pos.back(), y + end_turn);
  out.back().yaw = wrapToPi(goal_yaw);
  return out;
}

int countTurnsInPlace(const std::vector<Pose2>& poses) {
  int n = 0;
  bool in_turn = false;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const bool turn = std::hypot(poses[k].x - poses[k - 1].x, poses[k].y - poses[k - 1].y) < 1e-12;
    if (turn && !in_turn) ++n;
    in_turn = turn;
  }
  return n;
}

class Search {
 public:
  // `p.positions` are the searched nodes, full[at[k]] for every k.
  Search(const HeadingProblem& p, const maps::FootprintChecker& c, double step, const std::vector<Vec>& full,
         const std::vector<std::size_t>& at)
      : p_(p), c_(c), full_(full), at_(at), step_(step), rc_(c.footprint().circumscribedRadius()) {
    stride_ = at.size() > 1 ? static_cast<int>(at[1] - at[0]) : 1;
    const double d = std::min(2.0 * kPi / 144.0, p.spacing / rc_);
    H_ = static_cast<int>(std::ceil(2.0 * kPi / d - 1e-9));
    dh_ = 2.0 * kPi / H_;
    // Between two consecutive real positions (a sub-sampled search has stride of them per
    // step) no point of the body moves more than `travel`; grown by (travel - step) / 2 more
    // than `c`, the footprints of the free states at both ends cover the motion between them
    // at the checker's resolution (a shortcut; otherwise the motion's interior states are
    // checked).
    const double travel = p.spacing / stride_ + rc_ * kMaxStep * dh_ / stride_;
    const double grow = 0.5 * std::max(0.0, travel - step);
    wide_ = std::make_unique<maps::FootprintChecker>(c, c.footprint().inflated(grow));
    lo_ = p.limits.commandMin();
    hi_ = p.limits.commandMax();
    const double v = p.limits.v_max, a = p.limits.drive_accel_max;
    const double stop = std::isfinite(v) && std::isfinite(a) ? v / a : 0.0;
    const double rate = p.limits.steer_rate_max, acc = p.limits.steer_accel_max;
    const bool steer_finite = std::isfinite(rate) && std::isfinite(acc);
    flip_cost_ = stop + (steer_finite ? steerTime(kPi, rate, acc) : 0.0);
    turn_cost_ = stop + (steer_finite ? 2.0 * steerTime(0.5 * kPi, rate, acc) : 0.0);
    inv_v_ = std::isfinite(v) ? 1.0 / v : 1.0;
    jump_on_ = steer_finite && std::isfinite(p.resteer_angle);
    resteer_ = p.resteer_angle;
    rate_ = rate;
    acc_ = acc;
    stop_ = stop;
    margin_on_ = p.range_margin > 0.0 && p.margin_weight > 0.0;
    headings_.resize(static_cast<std::size_t>(H_));
    cos_.resize(static_cast<std::size_t>(H_));
    sin_.resize(static_cast<std::size_t>(H_));
    for (int j = 0; j < H_; ++j) {
      const double h = wrapToPi(p.start_yaw + j * dh_);
      headings_[static_cast<std::size_t>(j)] = h;
      cos_[static_cast<std::size_t>(j)] = std::cos(h);
      sin_[static_cast<std::size_t>(j)] = std::sin(h);
    }
    // The SE(2) logarithm's factors per rotation step (motion()).
    for (int dj = -kMaxStep; dj <= kMaxStep; ++dj) {
      const double th = dj * dh_;
      double S = 1.0 - th * th / 6.0, C = th * (0.5 - th * th / 24.0);
      if (std::abs(th) >= 1e-4) {
        S = std::sin(th) / th;
        C = (1.0 - std::cos(th)) / th;
      }
      arc_[static_cast<std::size_t>(dj + kMaxStep)] = {S, C, S * S + C * C};
    }
    const double far = rc_ + 1.5 * c.resolution() + p.spacing + 1e-9;
    open_.resize(p.positions.size());
    for (std::size_t k = 0; k < p.positions.size(); ++k)
      open_[k] = c.centreDistance(p.positions[k].x(), p.positions[k].y()) > far;
  }

  // The unwrapped yaws of the cheapest profile, or empty when none is free.
  std::vector<double> run(int& flips, std::vector<double>& turns) {
    const std::size_t N = p_.positions.size() - 1;
    const std::size_t S = static_cast<std::size_t>(H_) * kMasks;
    std::vector<double> cur(S, kInf), next(S, kInf);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const Angles none{nan, nan, nan, nan};
    std::vector<Angles> cur_ang(S, none), next_ang(S, none);
    std::vector<std::int32_t> back((N + 1) * S, -1);
    std::vector<double> start_turn(static_cast<std::size_t>(H_), 0.0);  // signed rotation at the start
    reachBackwards();
    if (timed_out_) return {};
    // Layer 0: the start heading, and every heading reachable by a free turn in place.
    cur[idx(0, kUnset)] = 0.0;
    for (int dir : {1, -1}) {
      for (int s = 1; s < H_; ++s) {
        const int j = mod(dir * s);
        if (!nodeFree(0, j)) break;
        const double cost = turn_cost_ + p_.geometry.p() * s * dh_ * inv_v_;
        if (cost < cur[idx(j, kUnset)]) {
          cur[idx(j, kUnset)] = cost;
          start_turn[static_cast<std::size_t>(j)] = dir * s * dh_;
        }
      }
    }
    for (std::size_t k = 0; k < N; ++k) {
      std::fill(next.begin(), next.end(), kInf);
      std::fill(next_ang.begin(), next_ang.end(), none);
      const Vec a = p_.positions[k], b = p_.positions[k + 1];
      for (int j = 0; j < H_; ++j) {
        bool any = false;
        for (int m = 0; m < kMasks && !any; ++m) any = std::isfinite(cur[idx(j, m)]);
        if (!any) continue;
        for (int dj = -kMaxStep; dj <= kMaxStep; ++dj) {
          const int j2 = mod(j + dj);
          if (!reach_[(k + 1) * static_cast<std::size_t>(H_) + static_cast<std::size_t>(j2)] || !moveFree(k, j, dj))
            continue;
          Motion mo = motion(a, b, j, dj);
          for (int m = 0; m < kMasks; ++m) {
            const double c0 = cur[idx(j, m)];
            if (!std::isfinite(c0)) continue;
            bool flipped = false;
            const int m2 = branches(mo, m, flipped);
            const double c1 = c0 + mo.ell * inv_v_ + (flipped ? flip_cost_ : junctionCost(cur_ang[idx(j, m)], mo));
            const auto relax = [&](int to) {
              const double c = c1 + marginCost(mo, to);
              if (c < next[idx(j2, to)]) {
                next[idx(j2, to)] = c;
                next_ang[idx(j2, to)] = mo.ang;
                back[(k + 1) * S + idx(j2, to)] = static_cast<std::int32_t>(idx(j, m));
              }
            };
            if (!flipped) {
              relax(m2);
            } else if (dj == 0) {
              // A flip only as the whole robot's, without rotating: the wheels' angles are then
              // equal and cross the range's end together (one stop, not one per wheel).
              const int all = allFlipped(mo, m, m2);
              if (all == (m ^ mo.moving)) relax(all);
            }
          }
        }
      }
      std::swap(cur, next);
      std::swap(cur_ang, next_ang);
      bool alive = false;
      for (double v : cur) alive = alive || std::isfinite(v);
      if (!alive) {
        failed_at_ = k + 1;
        return {};
      }
      if (k + 1 < N && corner(k + 1)) turnInPlace(k + 1, cur, back, S, cur_ang);
      if (k % 64 == 0 && late()) {
        timed_out_ = true;
        return {};
      }
    }
    // The end: a ramp onto the goal within half a grid step, else a free turn in place.
    double best = kInf;
    std::size_t best_s = 0;
    end_turn_ = 0.0;
    for (int j = 0; j < H_; ++j) {
      const double turn = goal_turn_[static_cast<std::size_t>(j)];
      const double extra = turn == 0.0 ? 0.0 : (std::isfinite(turn) ? turnCost(turn) : kInf);
      for (int m = 0; m < kMasks; ++m) {
        const double c = cur[idx(j, m)] + extra;
        if (c < best) { best = c; best_s = idx(j, m); end_turn_ = turn; }
      }
    }
    if (!std::isfinite(best)) {
      failed_at_ = N;
      return {};
    }
    std::vector<std::size_t> states(N + 1);
    states[N] = best_s;
    // Backwards: a state reached by a turn in place points (with kTurn added) at the state
    // of the same layer it turned from, which points on to the layer before.
    std::vector<std::size_t> arrive(N + 1);  // the state each layer was entered in
    std::vector<double> turn(N + 1, 0.0);    // signed turn in place at each layer
    std::size_t s = best_s;
    for (std::size_t k = N + 1; k-- > 0;) {
      states[k] = s;
      std::int32_t b = back[k * S + s];
      if (b >= kTurn) {
        const std::size_t from = static_cast<std::size_t>(b - kTurn);
        turn[k] = turn_of_[k * S + s];
        s = from;
        b = back[k * S + s];
      }
      arrive[k] = s;
      if (k > 0) s = static_cast<std::size_t>(b);
    }
    std::vector<double> yaw(N + 1);
    yaw[0] = p_.start_yaw + start_turn[static_cast<std::size_t>(arrive[0] / kMasks)] + turn[0];
    flips = 0;
    for (std::size_t k = 1; k <= N; ++k) {
      const int ja = static_cast<int>(states[k - 1] / kMasks), jb = static_cast<int>(arrive[k] / kMasks);
      int dj = mod(jb - ja);
      if (dj > H_ / 2) dj -= H_;
      yaw[k] = yaw[k - 1] + dj * dh_ + turn[k];
      const int ma = static_cast<int>(states[k - 1] % kMasks), mb = static_cast<int>(arrive[k] % kMasks);
      if (ma != kUnset && ma != mb) {
        ++flips;
        flip_nodes_.push_back(k);
      }
    }
    turns = turn;
    return yaw;
  }

  double endTurn() const { return end_turn_; }
  std::size_t failedAt() const { return failed_at_; }
  bool timedOut() const { return timed_out_; }
  bool late() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count() > p_.time_limit;
  }
  const std::vector<std::size_t>& flipNodes() const { return flip_nodes_; }
  double gridStep() const { return dh_; }

 private:
  // One motion's wheels: per wheel, its branch bit after the motion from bit 0 or 1 (or
  // from none yet), and whether that is a flip.
  struct Motion {
    double ell = 0.0;
    std::array<std::array<int, 3>, kWheels> next{};  // [wheel][from: 0, 1, unset]
    std::array<std::array<bool, 2>, kWheels> flip{};
    std::array<std::array<bool, 2>, kWheels> fits{};  // within the range (+ hysteresis) on branch bit
    std::array<std::array<double, 2>, kWheels> depth{};  // into the range margin on branch bit, <= 1.5
    int moving = 0;  // mask of the wheels that are not singular
    std::array<float, kWheels> ang{};  // each wheel's travel direction in the body (NaN: singular)
  };
  // The refinement's margin cost (path_refinement.cpp): margin_weight times the motion's time
  // at v_max times the deepest wheel's depth into the margin, on the branches of `mask`.
  double marginCost(const Motion& mo, int mask) const {
    if (!margin_on_) return 0.0;
    double d = 0.0;
    for (std::size_t i = 0; i < kWheels; ++i) d = std::max(d, mo.depth[i][static_cast<std::size_t>((mask >> i) & 1)]);
    return p_.margin_weight * d * mo.ell * inv_v_;
  }
  std::size_t idx(int j, int m) const { return static_cast<std::size_t>(j) * kMasks + static_cast<std::size_t>(m); }
  int mod(int j) const { return ((j % H_) + H_) % H_; }
  double heading(int j) const { return headings_[static_cast<std::size_t>(mod(j))]; }
  double outside(double a) const { return std::max({lo_ - a, a - hi_, 0.0}); }

  // The motion from (a, yaw) to b, rotating by dth: its largest wheel travel, and each
  // wheel's branch by the reference's rule (keep the branch until the wheel is
  // flip_hysteresis outside the range and the other branch is nearer; a first choice as the
  // constrained algorithm's: cos >= 0 forward, unless backward is nearer a narrower range).
  Motion motion(const Vec& a, const Vec& b, int j, int dj) const {
    // The unit-time body twist carrying (a, yaw) to (b, yaw + dth) along an arc (the SE(2)
    // logarithm, as the timed reference drives it).
    const double dth = dj * dh_;
    const double c = cos_[static_cast<std::size_t>(j)], s = sin_[static_cast<std::size_t>(j)];
    const Vec d = b - a;
    const double px = c * d.x() + s * d.y(), py = -s * d.x() + c * d.y();
    const auto& [S, C, det] = arc_[static_cast<std::size_t>(dj + kMaxStep)];
    const double dx = (S * px + C * py) / det, dy = (-C * px + S * py) / det;
    Motion mo;
    PerWheel<Vec> u{};
    for (int i = 0; i < kWheels; ++i) {
      const Vec& w = p_.geometry.wheel(i);
      u[static_cast<std::size_t>(i)] = Vec(dx - dth * w.y(), dy + dth * w.x());
      mo.ell = std::max(mo.ell, u[static_cast<std::size_t>(i)].norm());
    }
    const double hyst = p_.flip_hysteresis;
    for (std::size_t i = 0; i < kWheels; ++i) {
      const double ang = std::atan2(u[i].y(), u[i].x());
      const std::array<double, 2> in{ang, ang > 0.0 ? ang - kPi : ang + kPi};  // forward, backward
      const std::array<double, 2> out{outside(in[0]), outside(in[1])};
      int first = u[i].x() < 0.0 ? 1 : 0;
      if (out[1 - first] < out[first]) first = 1 - first;
      mo.next[i][2] = first;
      const bool singular = u[i].norm() <= 1e-9 * std::max(mo.ell, 1e-12);
      if (!singular) mo.moving |= 1 << i;
      mo.ang[i] = singular ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(ang);
      for (int bit = 0; bit < 2; ++bit) {
        const double x = in[static_cast<std::size_t>(bit)];
        const double o_in = out[static_cast<std::size_t>(bit)], o_other = out[static_cast<std::size_t>(1 - bit)];
        // Kept only well inside the reference's hysteresis (half of it), so that the smoothing
        // afterwards cannot push a wheel over.
        const bool flip = !singular && (x > hi_ + 0.5 * hyst || x < lo_ - 0.5 * hyst) && (o_other == 0.0 || o_other + hyst < o_in);
        mo.next[i][static_cast<std::size_t>(bit)] = flip ? 1 - bit : bit;
        mo.flip[i][static_cast<std::size_t>(bit)] = flip;
        mo.fits[i][static_cast<std::size_t>(bit)] = singular || (x <= hi_ + hyst && x >= lo_ - hyst);
        if (margin_on_ && !singular)
          mo.depth[i][static_cast<std::size_t>(bit)] = rangeMarginDepth(x, lo_, hi_, p_.range_margin);
      }
    }
    return mo;
  }

  // At a flip the robot stands: every wheel whose other branch fits may flip with it (the
  // reference's look-ahead then flips them at once instead of stopping again).
  int allFlipped(const Motion& mo, int mask, int after) const {
    int out = after;
    for (std::size_t i = 0; i < kWheels; ++i) {
      const int bit = (mask >> i) & 1;
      if (((after >> i) & 1) == bit && mo.fits[i][static_cast<std::size_t>(1 - bit)]) out ^= 1 << i;
    }
    return out;
  }

  int branches(const Motion& mo, int mask, bool& flipped) const {
    int out = 0;
    for (std::size_t i = 0; i < kWheels; ++i) {
      const int from = mask == kUnset ? 2 : (mask >> i) & 1;
      if (from < 2 && mo.flip[i][static_cast<std::size_t>(from)]) flipped = true;
      out |= mo.next[i][static_cast<std::size_t>(from)] << i;
    }
    return out;
  }

  double turnCost(double turn) const { return turn_cost_ + p_.geometry.p() * std::abs(turn) * inv_v_; }
  std::size_t cell(std::size_t k, int j) const { return k * static_cast<std::size_t>(H_) + static_cast<std::size_t>(j); }

  // Cached checks: state (k, j) free (the start pose counts as free), and by the grown
  // footprint.
  bool nodeFree(std::size_t k, int j) {
    auto& f = node_[cell(k, j)];
    // The grown footprint first: where it is free (most free states), so is the footprint,
    // and moveFree needs its answer anyway.
    if (f < 0)
      f = (k == 0 && j == 0) || open_[k] || wideFree(k, j) ||
          c_.isFree({p_.positions[k].x(), p_.positions[k].y(), heading(j)});
    return f == 1;
  }
  bool wideFree(std::size_t k, int j) {
    auto& f = wide_node_[cell(k, j)];
    if (f < 0) f = wide_->isFree({p_.positions[k].x(), p_.positions[k].y(), heading(j)});
    return f == 1;
  }
  // The real states between nodes k and k + 1 (a sub-sampled search) by the grown checker,
  // cached by real position and yaw on a grid stride_ times finer than the headings'. Only for
  // a step of stride_ real ones (a shorter last step rotates faster than `travel` allows).
  bool interiorWide(std::size_t k, int j, int dj) {
    if (at_[k + 1] - at_[k] != static_cast<std::size_t>(stride_)) return false;
    for (std::size_t i = at_[k] + 1; i < at_[k + 1]; ++i) {
      const int t = static_cast<int>(i - at_[k]);
      const int key = ((stride_ * j + dj * t) % (stride_ * H_) + stride_ * H_) % (stride_ * H_);
      auto [it, fresh] = interior_.try_emplace(i * static_cast<std::size_t>(stride_ * H_) + static_cast<std::size_t>(key), 0);
      if (fresh) it->second = wide_->isFree({full_[i].x(), full_[i].y(), heading(j) + dj * dh_ * t / stride_}) ? 1 : 0;
      if (!it->second) return false;
    }
    return true;
  }
  // The motion (k, j) -> (k + 1, j + dj), both ends free.
  bool moveFree(std::size_t k, int j, int dj) {
    auto& f = move_[cell(k, j) * (2 * kMaxStep + 1) + static_cast<std::size_t>(dj + kMaxStep)];
    if (f < 0) {
      const int j2 = mod(j + dj);
      f = nodeFree(k, j) && nodeFree(k + 1, j2) &&
          (open_[k] || (wideFree(k, j) && wideFree(k + 1, j2) && interiorWide(k, j, dj)) ||
           motionFree(k, heading(j), dj * dh_));
    }
    return f == 1;
  }

  // reach_: the states from which the goal can be reached (the goal heading by a ramp or a
  // free turn in place at the end, turns in place at corners), so that the forward search
  // dies where the ways from the start and to the goal part.
  void reachBackwards() {
    const std::size_t N = p_.positions.size() - 1, H = static_cast<std::size_t>(H_);
    node_.assign((N + 1) * H, -1);
    wide_node_.assign((N + 1) * H, -1);
    move_.assign(N * H * (2 * kMaxStep + 1), -1);
    reach_.assign((N + 1) * H, 0);
    goal_turn_.assign(H, kInf);
    for (int j = 0; j < H_; ++j) {
      if (!nodeFree(N, j)) continue;
      const double e = angleDiff(p_.goal_yaw, heading(j));
      double& g = goal_turn_[static_cast<std::size_t>(j)];
      if (std::abs(e) <= 0.5 * dh_ + 1e-9) {
        g = 0.0;
      } else {
        for (double t : {e, e > 0.0 ? e - 2.0 * kPi : e + 2.0 * kPi})
          if (std::abs(t) < std::abs(g) && rotationFree(p_.positions[N], heading(j), t)) g = t;
      }
      reach_[cell(N, j)] = std::isfinite(g);
    }
    for (std::size_t k = N; k-- > 0;) {
      if (k % 64 == 0 && late()) {
        timed_out_ = true;
        return;
      }
      for (int j = 0; j < H_; ++j) {
        bool r = false;
        for (int dj = -kMaxStep; dj <= kMaxStep && !r; ++dj)
          r = reach_[cell(k + 1, mod(j + dj))] && moveFree(k, j, dj);
        reach_[cell(k, j)] = r;
      }
      if (k > 0 && k < N && corner(k)) {
        // Turning in place spreads reach over each free interval of headings.
        for (int j = 0; j < 2 * H_; ++j) {
          const int a = mod(j), b = mod(j + 1);
          if (reach_[cell(k, a)] && !reach_[cell(k, b)] && nodeFree(k, b)) reach_[cell(k, b)] = 1;
          const int c = mod(-j), d = mod(-j - 1);
          if (reach_[cell(k, c)] && !reach_[cell(k, d)] && nodeFree(k, d)) reach_[cell(k, d)] = 1;
        }
      }
    }
  }

  // The motion from node k at yaw to node k + 1 at yaw + dth, along the real positions between
  // the two nodes (a sub-sampled search skips some; a chord would cut their corners), the yaw
  // changing in proportion: its interior states, those the final check (posesFree on emit()'s
  // poses) tests: each real step split where it rotates by more than spacing / r_c (emit), the
  // poses in between, and each piece's interior at the motion step (posesFree). With its own
  // pieces instead, the search passed profiles that failed the final check (measured:
  // warehouse_aisles, every default plan of the demo fell back to the planner's headings).
  bool motionFree(std::size_t k, double yaw, double dth) const {
    const std::size_t i0 = at_[k], i1 = at_[k + 1];
    const double span = static_cast<double>(i1 - i0), rot = dth / span;
    const int m = std::max(1, rotationPieces(rc_, rot, p_.spacing / stride_));
    Pose2 prev{full_[i0].x(), full_[i0].y(), yaw};
    for (std::size_t i = i0; i < i1; ++i) {
      const double ya = yaw + rot * static_cast<double>(i - i0);
      for (int s = 1; s <= m; ++s) {
        const double t = static_cast<double>(s) / m;
        const Vec q = full_[i] + t * (full_[i + 1] - full_[i]);
        const Pose2 b{q.x(), q.y(), ya + t * rot};
        if ((i + 1 < i1 || s < m) && !c_.isFree(b)) return false;
        const int n = motionPieces(prev, b, rc_, step_);
        for (int piece = 1; piece < n; ++piece) {
          const double u = static_cast<double>(piece) / n;
          if (!c_.isFree({prev.x + u * (b.x - prev.x), prev.y + u * (b.y - prev.y), prev.yaw + u * (b.yaw - prev.yaw)}))
            return false;
        }
        prev = b;
      }
    }
    return true;
  }

  // Turning in place at p from yaw by `turn`, at states dh_ apart (end state included).
  bool rotationFree(const Vec& p, double yaw, double turn) const {
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / dh_ - 1e-9)));
    for (int i = 1; i <= n; ++i)
      if (!c_.isFree({p.x(), p.y(), yaw + turn * i / n})) return false;
    return true;
  }

  const HeadingProblem& p_;
  const maps::FootprintChecker& c_;
  const std::vector<Vec>& full_;
  const std::vector<std::size_t>& at_;
  std::unique_ptr<maps::FootprintChecker> wide_;
  int stride_ = 1;
  bool margin_on_ = false;
  std::unordered_map<std::size_t, std::uint8_t> interior_;
  double step_, rc_;
  int H_ = 144;
  double dh_ = 0.0, lo_ = 0.0, hi_ = 0.0, flip_cost_ = 0.0, turn_cost_ = 0.0, inv_v_ = 1.0;
  double end_turn_ = 0.0;
  bool jump_on_ = false;
  double resteer_ = 0.5, rate_ = 1.0, acc_ = 1.0, stop_ = 0.0;
  using Angles = std::array<float, kWheels>;  // the wheels' directions in the motion into a state
  // The junction of the motion into a state (its wheels along `in`) with the next one: where
  // a wheel's direction jumps by more than resteer_angle the reference stops to re-steer (a
  // stop and the re-steer), else the time the steering rate needs beyond the motion's own.
  // The state does not hold its incoming motion, so the search charges it for the motion its
  // cheapest arrival made (a heuristic: the search is no longer exact).
  double junctionCost(const Angles& in, const Motion& out) const {
    if (!jump_on_) return 0.0;
    double jump = 0.0;
    for (std::size_t i = 0; i < kWheels; ++i) {
      if (std::isnan(in[i]) || std::isnan(out.ang[i])) continue;
      jump = std::max(jump, std::abs(wrapToPi(static_cast<double>(out.ang[i]) - static_cast<double>(in[i]))));
    }
    if (jump > resteer_) return stop_ + steerTime(jump, rate_, acc_);
    return std::max(0.0, jump / rate_ - out.ell * inv_v_);
  }
  std::size_t failed_at_ = 0;
  bool timed_out_ = false;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  std::vector<std::size_t> flip_nodes_;
  std::vector<bool> open_;
  std::vector<double> headings_, cos_, sin_;
  std::array<std::array<double, 3>, 2 * kMaxStep + 1> arc_{};  // S, C, S^2 + C^2 per dj
  std::vector<std::int8_t> node_, wide_node_, move_, reach_;  // caches (-1 unknown) and reach
  std::vector<double> goal_turn_;  // per heading at the end: 0 ramp, the turn, or inf
  std::vector<double> turn_of_;  // per (layer, state): the signed turn in place that reached it
  static constexpr std::int32_t kTurn = 1 << 24;  // back pointer offset: a turn in place

  // Whether the path turns by more than 10 deg at position k.
  bool corner(std::size_t k) const {
    const Vec a = p_.positions[k] - p_.positions[k - 1], b = p_.positions[k + 1] - p_.positions[k];
    return std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b))) > degToRad(10.0);
  }

  // Turning in place at layer k from every state of the layer, both ways while free; the
  // branches are chosen afresh after it (mask unset: the reference starts a new leg).
  void turnInPlace(std::size_t k, std::vector<double>& cur, std::vector<std::int32_t>& back, std::size_t S,
                   std::vector<Angles>& ang) {
    if (turn_of_.empty()) turn_of_.assign(back.size(), 0.0);
    const std::vector<double> before = cur;
    for (int j = 0; j < H_; ++j) {
      double c0 = kInf;
      int m0 = 0;
      for (int m = 0; m < kMasks; ++m)
        if (before[idx(j, m)] < c0) { c0 = before[idx(j, m)]; m0 = m; }
      if (!std::isfinite(c0)) continue;
      for (int dir : {1, -1}) {
        for (int s = 1; s < H_ / 2 + 1; ++s) {
          const int j2 = mod(j + dir * s);
          if (!nodeFree(k, j2)) break;
          const double c = c0 + turn_cost_ + p_.geometry.p() * s * dh_ * inv_v_;
          const std::size_t to = idx(j2, kUnset);
          if (c < cur[to]) {
            cur[to] = c;
            back[k * S + to] = kTurn + static_cast<std::int32_t>(idx(j, m0));
            turn_of_[k * S + to] = dir * s * dh_;
            ang[to].fill(std::numeric_limits<float>::quiet_NaN());  // it stood: re-steered
          }
        }
      }
    }
  }
};

// Moving average of the inner yaws over +-w nodes (ends kept), the turns in place kept as
// they are (the average is of the yaws between them).
std::vector<double> smoothed(std::vector<double> yaw, const std::vector<double>& turns, int w) {
  std::vector<double> cum(yaw.size(), 0.0);
  for (std::size_t k = 0; k < yaw.size(); ++k) {
    cum[k] = (k > 0 ? cum[k - 1] : 0.0) + turns[k];
    yaw[k] -= cum[k];
  }
  const int n = static_cast<int>(yaw.size());
  std::vector<double> prefix(yaw.size() + 1, 0.0);
  for (int k = 0; k < n; ++k) prefix[static_cast<std::size_t>(k) + 1] = prefix[static_cast<std::size_t>(k)] + yaw[static_cast<std::size_t>(k)];
  std::vector<double> out = yaw;
  for (int k = 1; k + 1 < n; ++k) {
    const int r = std::min({w, k, n - 1 - k});
    out[static_cast<std::size_t>(k)] = (prefix[static_cast<std::size_t>(k + r + 1)] - prefix[static_cast<std::size_t>(k - r)]) / (2 * r + 1);
  }
  for (std::size_t k = 0; k < out.size(); ++k) out[k] += cum[k];
  return out;
}

// Whether the motion into node k (and its turn in place) is free.
bool stepFree(const std::vector<Vec>& pos, const std::vector<double>& yaw, const std::vector<double>& turns,
              std::size_t k, const maps::FootprintChecker& checker, double step) {
  const double arrival = yaw[k] - turns[k];
  std::vector<Pose2> q{{pos[k - 1].x(), pos[k - 1].y(), yaw[k - 1]}, {pos[k].x(), pos[k].y(), arrival}};
  if (turns[k] != 0.0) {
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(turns[k]) / 0.02)));
    for (int i = 1; i <= n; ++i) q.push_back({pos[k].x(), pos[k].y(), arrival + turns[k] * i / n});
  }
  return posesFree(checker, q, step);
}

// The raw profile smoothed three times over +-10 steps (near-Gaussian: the rotation rate
// changes gradually, so do the wheels' angles), blended back to the raw profile around the
// flips (within 10 steps: a rotation there would part the wheels' angles, and the wheels
// would flip one side at a time) and around the steps where the smoothed one collides
// (within 15 steps, widening each round).
std::vector<double> smoothedWhereFree(const std::vector<double>& raw, const std::vector<double>& turns,
                                      const std::vector<std::size_t>& flips, const std::vector<Vec>& pos,
                                      const maps::FootprintChecker& checker, double step) {
  std::vector<double> smooth = smoothed(smoothed(smoothed(raw, turns, 10), turns, 10), turns, 10);
  const std::size_t N = raw.size() - 1;
  std::vector<double> weight(N + 1, 1.0), y = smooth;
  for (int round = 0; round <= 6; ++round) {
    std::vector<std::size_t> bad;
    if (round == 0) {
      bad = flips;
    } else {
      for (std::size_t k = 1; k <= N; ++k)
        if (!stepFree(pos, y, turns, k, checker, step)) bad.push_back(k);
      if (bad.empty()) return y;
    }
    const double reach = round == 0 ? 10.0 : 15.0 * round;
    for (std::size_t b : bad) {
      const std::size_t lo = b > static_cast<std::size_t>(reach) ? b - static_cast<std::size_t>(reach) : 0;
      for (std::size_t k = lo; k <= std::min(N, b + static_cast<std::size_t>(reach)); ++k) {
        const double d = std::abs(static_cast<double>(k) - static_cast<double>(b)) - 0.5;
        weight[k] = std::min(weight[k], std::clamp(d / reach, 0.0, 1.0));
      }
    }
    for (std::size_t k = 0; k <= N; ++k) y[k] = raw[k] + weight[k] * (smooth[k] - raw[k]);
  }
  return raw;
}

}  // namespace

const char* toString(HeadingMode mode) {
  switch (mode) {
    case HeadingMode::Auto: return "auto";
    case HeadingMode::Tangent: return "tangent";
    case HeadingMode::Fixed: return "fixed";
    case HeadingMode::Free: return "free";
  }
  return "auto";
}

HeadingMode parseHeadingMode(const std::string& name) {
  for (HeadingMode m : {HeadingMode::Auto, HeadingMode::Tangent, HeadingMode::Fixed, HeadingMode::Free})
    if (name == toString(m)) return m;
  throw std::invalid_argument("heading mode '" + name + "': must be auto, tangent, fixed or free");
}

HeadingProfile chooseHeadings(const HeadingProblem& p, const maps::FootprintChecker& checker, double step) {
  validate(p, step);
  const double rc = checker.footprint().circumscribedRadius();
  const std::vector<Vec>& pos = p.positions;
  const std::size_t N = pos.size() - 1;
  HeadingProfile out;
  std::vector<std::vector<double>> candidates;
  std::vector<double> turns(N + 1, 0.0);
  double end_turn = kInf;  // kInf: the shorter way onto the goal
  if (p.mode == HeadingMode::Fixed || N == 0) {
    candidates.push_back(std::vector<double>(N + 1, p.start_yaw));
  } else if (p.mode == HeadingMode::Tangent) {
    std::vector<double> yaw(N + 1);
    double prev = p.start_yaw;
    for (std::size_t k = 0; k <= N; ++k) {
      const Vec d = pos[std::min(k + 1, N)] - pos[std::min(k, N - 1)];
      const double step_turn = angleDiff(std::atan2(d.y(), d.x()), prev);
      prev += step_turn;
      yaw[k] = prev;
      if (k > 0 && rc * std::abs(step_turn) > p.spacing) turns[k] = step_turn;  // a corner: turn there
    }
    candidates.push_back(yaw);
  } else {
    // Long paths are searched on every stride-th position (at most ~150k position-heading
    // cells), the headings in between interpolated.
    const std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((N + 1) * 144.0 / 150000.0)));
    std::vector<std::size_t> at;
    for (std::size_t k = 0; k < N; k += stride) at.push_back(k);
    at.push_back(N);
    HeadingProblem sub = p;
    sub.positions.clear();
    for (std::size_t k : at) sub.positions.push_back(pos[k]);
    sub.spacing = p.spacing * static_cast<double>(stride);
    Search search(sub, checker, step, pos, at);
    std::vector<double> sub_turns;
    const std::vector<double> sub_yaw = search.run(out.flips, sub_turns);
    std::vector<double> yaw;
    std::vector<std::size_t> flip_nodes;
    if (!sub_yaw.empty()) {
      yaw.assign(N + 1, 0.0);
      for (std::size_t l = 0; l < at.size(); ++l) {
        yaw[at[l]] = sub_yaw[l];
        turns[at[l]] = sub_turns[l];
        if (l + 1 == at.size()) break;
        const double from = sub_yaw[l], to = sub_yaw[l + 1] - sub_turns[l + 1];
        for (std::size_t k = at[l] + 1; k < at[l + 1]; ++k)
          yaw[k] = from + (to - from) * static_cast<double>(k - at[l]) / static_cast<double>(at[l + 1] - at[l]);
      }
      for (std::size_t l : search.flipNodes()) flip_nodes.push_back(at[l]);
    }
    if (search.timedOut()) {
      out.failed_at = pos.size();
      out.message = "heading search: time limit";
      return out;
    }
    if (yaw.empty()) {
      out.failed_at = at[std::min(search.failedAt(), at.size() - 1)];
      std::ostringstream os;
      os << "no collision-free heading profile reaches position " << out.failed_at << " ("
         << pos[out.failed_at].x() << ", " << pos[out.failed_at].y() << ")";
      out.message = os.str();
      return out;
    }
    out.failed_at = pos.size();
    end_turn = search.endTurn();
    if (end_turn == 0.0) {
      // Ramp onto the goal heading over the last steps.
      const double e = angleDiff(p.goal_yaw, yaw[N]);
      const std::size_t M = std::min<std::size_t>(N, 20);
      for (std::size_t k = N - M + 1; k <= N; ++k) yaw[k] += e * static_cast<double>(k - (N - M)) / static_cast<double>(M);
    }
    candidates.push_back(smoothedWhereFree(yaw, turns, flip_nodes, pos, checker, step));
    candidates.push_back(yaw);
  }
  for (const auto& yaw : candidates) {
    const double turn = end_turn == kInf || end_turn == 0.0 ? angleDiff(p.goal_yaw, yaw[N]) : end_turn;
    std::vector<Pose2> poses = emit(pos, yaw, turns, p.start_yaw, p.goal_yaw, turn, p.spacing, rc);
    std::size_t bad = 0;
    if (posesFree(checker, poses, step, &bad)) {
      out.ok = true;
      out.message.clear();
      out.poses = std::move(poses);
      out.turns_in_place = countTurnsInPlace(out.poses);
      return out;
    }
    std::ostringstream os;
    os << "heading '" << toString(p.mode) << "': the footprint collides at (" << poses[bad].x << ", "
       << poses[bad].y << ", " << poses[bad].yaw << ")";
    out.message = os.str();
  }
  return out;
}

}  // namespace fourws::planning
