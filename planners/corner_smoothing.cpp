#include "fourws/planning/corner_smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "fourws/angles.hpp"

namespace fourws::planning {
namespace {

using Vec = Eigen::Vector2d;

void requirePositive(const char* name, double v) {
  if (!std::isfinite(v) || !(v > 0.0)) {
    std::ostringstream os;
    os << name << " = " << v << ": must be finite and > 0";
    throw std::invalid_argument(os.str());
  }
}

// Some heading among n equally spaced ones leaves the footprint free at `p`.
bool someHeadingFree(const maps::FootprintChecker& checker, const Vec& p, double step) {
  const int n = std::max(1, static_cast<int>(std::ceil(2.0 * kPi / step)));
  for (int k = 0; k < n; ++k)
    if (checker.isFree({p.x(), p.y(), -kPi + 2.0 * kPi * k / n})) return true;
  return false;
}

void appendLine(std::vector<Vec>& out, const Vec& to, double spacing) {
  const Vec from = out.back();
  const double len = (to - from).norm();
  if (len < 1e-9) return;
  const int n = std::max(1, static_cast<int>(std::ceil(len / spacing - 1e-9)));
  for (int i = 1; i <= n; ++i) out.push_back(from + (to - from) * (static_cast<double>(i) / n));
}

struct Arc {
  Vec t1, t2, centre;
  double radius = 0.0, sweep = 0.0;  // sweep signed (anticlockwise positive)
};

Vec arcPoint(const Arc& a, double u) {
  const Vec r0 = a.t1 - a.centre;
  const double ang = u * a.sweep, c = std::cos(ang), s = std::sin(ang);
  return a.centre + Vec(c * r0.x() - s * r0.y(), s * r0.x() + c * r0.y());
}

int arcPieces(const Arc& a, double spacing) {
  return std::max(1, static_cast<int>(std::ceil(a.radius * std::abs(a.sweep) / spacing - 1e-9)));
}

// The corner at inner vertex i of `pts`: unit legs, their lengths, the signed turn.
struct Corner {
  bool ok = false;  // false: straight or a cusp
  Vec u_in, u_out;
  double l_in = 0.0, l_out = 0.0, turn = 0.0, half_tan = 0.0;
};

Corner cornerAt(const std::vector<Vec>& pts, std::size_t i) {
  Corner c;
  const Vec in = pts[i] - pts[i - 1], out = pts[i + 1] - pts[i];
  c.l_in = in.norm();
  c.l_out = out.norm();
  if (c.l_in < 1e-9 || c.l_out < 1e-9) return c;
  c.u_in = in / c.l_in;
  c.u_out = out / c.l_out;
  const double cross = c.u_in.x() * c.u_out.y() - c.u_in.y() * c.u_out.x();
  c.turn = std::atan2(cross, c.u_in.dot(c.u_out));  // signed, (-pi, pi]
  c.half_tan = std::tan(0.5 * std::abs(c.turn));
  c.ok = std::abs(c.turn) >= 1e-6 && std::abs(c.turn) <= kPi - 1e-3;
  return c;
}

// Whether travel along `moved` keeps the wheels of a body held at `heading` on the same side of
// the steering range's ends (+-90 deg) as travel along `was` (either side when `was` is at an
// end), and no nearer to them than 10 deg unless `was` already was.
bool sameRangeSide(const Vec& moved, const Vec& was, double heading) {
  const auto offEnd = [&](const Vec& d) {  // signed: > 0 inside (-90, 90) deg, < 0 reversed
    return 0.5 * kPi - std::abs(angleDiff(std::atan2(d.y(), d.x()), heading));
  };
  const double a = offEnd(moved), b = offEnd(was);
  constexpr double kEnd = 10.0 * kPi / 180.0;
  constexpr double kAtEnd = 0.5 * kPi / 180.0;  // at the end (a crab along a wall): either side
  return ((a > 0.0) == (b > 0.0) || std::abs(b) < kAtEnd) && std::abs(a) >= std::min(std::abs(b), kEnd);
}

// The arc of radius R tangent to both legs of corner c at vertex v.
Arc arcAt(const Vec& v, const Corner& c, double R) {
  Arc a;
  const double d = R * c.half_tan;
  const Vec normal = c.turn > 0.0 ? Vec(-c.u_in.y(), c.u_in.x()) : Vec(c.u_in.y(), -c.u_in.x());
  a.t1 = v - c.u_in * d;
  a.t2 = v + c.u_out * d;
  a.centre = a.t1 + normal * R;
  a.radius = R;
  a.sweep = c.turn;
  return a;
}

}  // namespace

std::vector<Eigen::Vector2d> smoothCorners(const std::vector<Eigen::Vector2d>& polyline,
                                           const maps::FootprintChecker& checker,
                                           const CornerSmoothingOptions& o) {
  return roundCorners(polyline, checker, o, {}).points;
}

RoundedPath roundCorners(const std::vector<Eigen::Vector2d>& polyline, const maps::FootprintChecker& checker,
                         const CornerSmoothingOptions& o, const std::vector<double>& caps) {
  requirePositive("spacing", o.spacing);
  requirePositive("max_radius", o.max_radius);
  requirePositive("min_radius", o.min_radius);
  requirePositive("heading_step", o.heading_step);
  if (!std::isfinite(o.wide_radius) || o.wide_radius < 0.0) {
    std::ostringstream os;
    os << "wide_radius = " << o.wide_radius << ": must be finite and >= 0";
    throw std::invalid_argument(os.str());
  }
  if (o.held_heading && !std::isfinite(*o.held_heading)) {
    std::ostringstream os;
    os << "held_heading = " << *o.held_heading << ": must be finite";
    throw std::invalid_argument(os.str());
  }
  std::vector<Vec> pts;
  for (const Vec& p : polyline) {
    if (!pts.empty() && (p - pts.back()).norm() < 1e-9) continue;
    // Drop the middle of three collinear points going the same way.
    if (pts.size() >= 2) {
      const Vec a = pts[pts.size() - 1] - pts[pts.size() - 2], b = p - pts.back();
      if (std::abs(a.x() * b.y() - a.y() * b.x()) < 1e-9 * a.norm() * b.norm() && a.dot(b) > 0.0) pts.back() = p;
      else pts.push_back(p);
    } else {
      pts.push_back(p);
    }
  }
  RoundedPath rp;
  rp.radius.assign(pts.size(), 0.0);
  if (pts.empty()) return rp;
  std::vector<Vec>& out = rp.points;
  out.push_back(pts.front());
  const auto mark = [&](int c) { rp.corner.resize(out.size(), c); };
  mark(-1);
  if (pts.size() < 3) {
    if (pts.size() == 2) appendLine(out, pts.back(), o.spacing);
    mark(-1);
    return rp;
  }
  const auto fits = [&](const Vec& p) {
    return o.held_heading ? checker.isFree({p.x(), p.y(), *o.held_heading}) : someHeadingFree(checker, p, o.heading_step);
  };
  const auto arcFree = [&](const Arc& a) {
    const int n = arcPieces(a, o.spacing);
    for (int k = 0; k <= n; ++k)
      if (!fits(arcPoint(a, static_cast<double>(k) / n))) return false;
    return true;
  };
  const auto lineFree = [&](const Vec& a, const Vec& b) {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / o.spacing)));
    for (int k = 0; k <= n; ++k)
      if (!fits(a + (b - a) * (static_cast<double>(k) / n))) return false;
    return true;
  };
  // The largest free arc at inner vertex i (radius 0: none), of at most `limit`.
  const auto bestArc = [&](std::size_t i, double limit) {
    const Corner c = cornerAt(pts, i);
    if (!c.ok) return Arc{};
    const double d_max = std::min(i == 1 ? c.l_in : 0.5 * c.l_in, i + 2 == pts.size() ? c.l_out : 0.5 * c.l_out);
    for (double R = std::min(limit, d_max / c.half_tan); R >= o.min_radius; R *= 0.5) {
      const Arc a = arcAt(pts[i], c, R);
      if (arcFree(a)) return a;
    }
    return Arc{};
  };
  // Taut corners moved outward (wide_radius): the vertex B goes to B + e (the outward
  // bisector) times R (1 / cos(turn / 2) - 1), so that the arc of radius R tangent to the moved
  // legs passes through B. A move stays when the two moved legs and the arc admit a free
  // heading everywhere; the next corner then sees the moved vertex.
  std::vector<double> moved_radius(pts.size(), 0.0);  // the arc a moved corner was moved for
  if (o.wide_radius > 0.0 && o.max_radius >= o.min_radius) {
    for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
      const double cap = i < caps.size() ? caps[i] : o.max_radius;
      const double limit = std::min({o.max_radius, cap, o.wide_radius});
      const Arc inside = bestArc(i, limit);
      if (inside.radius >= limit) continue;
      const Corner c = cornerAt(pts, i);
      if (!c.ok) continue;
      const Vec outward = (c.u_in - c.u_out).normalized();
      for (double R = limit; R >= o.min_radius && R > inside.radius; R *= 0.5) {
        const Vec moved = pts[i] + outward * (R * (1.0 / std::cos(0.5 * std::abs(c.turn)) - 1.0));
        std::vector<Vec> trial(pts.begin() + static_cast<std::ptrdiff_t>(i) - 1, pts.begin() + static_cast<std::ptrdiff_t>(i) + 2);
        trial[1] = moved;
        const Corner m = cornerAt(trial, 1);
        if (!m.ok) continue;
        const double d = R * m.half_tan;
        if (d > (i == 1 ? m.l_in : 0.5 * m.l_in) || d > (i + 2 == pts.size() ? m.l_out : 0.5 * m.l_out)) continue;
        // Held at one heading, the wheels point along the path: a moved leg may not take them
        // to the steering range's other side, nor nearer its end (within 10 deg) than before.
        if (o.held_heading && (!sameRangeSide(trial[1] - trial[0], pts[i] - pts[i - 1], *o.held_heading) ||
                               !sameRangeSide(trial[2] - trial[1], pts[i + 1] - pts[i], *o.held_heading))) {
          continue;
        }
        const Arc a = arcAt(moved, m, R);
        if (!arcFree(a) || !lineFree(pts[i - 1], a.t1) || !lineFree(a.t2, pts[i + 1])) continue;
        pts[i] = moved;
        moved_radius[i] = R;
        break;
      }
    }
  }
  // One arc (or none) per inner vertex.
  std::vector<Arc> arcs(pts.size());
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const double limit = moved_radius[i] > 0.0 ? moved_radius[i] : std::min(o.max_radius, i < caps.size() ? caps[i] : o.max_radius);
    arcs[i] = bestArc(i, limit);
  }
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const Arc& a = arcs[i];
    rp.radius[i] = a.radius;
    if (a.radius <= 0.0) {
      appendLine(out, pts[i], o.spacing);
      mark(-1);
      rp.corner.back() = static_cast<int>(i);
      continue;
    }
    appendLine(out, a.t1, o.spacing);
    mark(-1);
    const int n = arcPieces(a, o.spacing);
    for (int k = 1; k <= n; ++k) out.push_back(arcPoint(a, static_cast<double>(k) / n));
    mark(static_cast<int>(i));
  }
  appendLine(out, pts.back(), o.spacing);
  mark(-1);
  out.back() = pts.back();
  return rp;
}

}  // namespace fourws::planning
