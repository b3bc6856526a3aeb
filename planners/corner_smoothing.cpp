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
  // One arc (or none) per inner vertex.
  std::vector<Arc> arcs(pts.size());
  for (std::size_t i = 1; i + 1 < pts.size(); ++i) {
    const Vec in = pts[i] - pts[i - 1], out = pts[i + 1] - pts[i];
    const double l_in = in.norm(), l_out = out.norm();
    const Vec u_in = in / l_in, u_out = out / l_out;
    const double cross = u_in.x() * u_out.y() - u_in.y() * u_out.x();
    const double turn = std::atan2(cross, u_in.dot(u_out));  // signed, (-pi, pi]
    const double half_tan = std::tan(0.5 * std::abs(turn));
    if (std::abs(turn) < 1e-6 || std::abs(turn) > kPi - 1e-3) continue;  // straight or a cusp
    const double d_max = std::min(i == 1 ? l_in : 0.5 * l_in, i + 2 == pts.size() ? l_out : 0.5 * l_out);
    const Vec normal = turn > 0.0 ? Vec(-u_in.y(), u_in.x()) : Vec(u_in.y(), -u_in.x());
    const double cap = i < caps.size() ? caps[i] : o.max_radius;
    for (double R = std::min({o.max_radius, cap, d_max / half_tan}); R >= o.min_radius; R *= 0.5) {
      Arc a;
      const double d = R * half_tan;
      a.t1 = pts[i] - u_in * d;
      a.t2 = pts[i] + u_out * d;
      a.centre = a.t1 + normal * R;
      a.radius = R;
      a.sweep = turn;
      const int n = arcPieces(a, o.spacing);
      bool ok = true;
      for (int k = 0; k <= n && ok; ++k) ok = someHeadingFree(checker, arcPoint(a, static_cast<double>(k) / n), o.heading_step);
      if (ok) {
        arcs[i] = a;
        break;
      }
    }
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
