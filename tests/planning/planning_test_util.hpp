#pragma once
// Helpers for the planning tests.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "fourws/angles.hpp"
#include "fourws/maps/map_loader.hpp"
#include "fourws/planning/path_planner.hpp"

namespace fourws::planning::test {

inline maps::OccupancyGrid projectMap(const std::string& name) {
  return maps::loadMap(std::filesystem::path(FOURWS_PROJECT_MAPS_DIR) / (name + ".yaml"));
}

/// 10 m x 10 m, 0.1 m cells, a closed 3 m x 3 m box (walls 0.2 m) around (7, 7): a goal inside
/// cannot be reached, so only the budget (or a cancel) ends the search.
inline maps::OccupancyGrid boxMap() {
  std::vector<std::int8_t> v(100 * 100, 0);
  for (int iy = 0; iy < 100; ++iy) {
    for (int ix = 0; ix < 100; ++ix) {
      const bool in_outer = ix >= 55 && ix < 85 && iy >= 55 && iy < 85;
      const bool in_inner = ix >= 57 && ix < 83 && iy >= 57 && iy < 83;
      if (in_outer && !in_inner) v[static_cast<std::size_t>(iy * 100 + ix)] = 100;
    }
  }
  return maps::OccupancyGrid(100, 100, 0.1, {0.0, 0.0}, v);
}

/// Re-checks a planned path independently of OMPL: every pose and 1 cm linear SE(2) steps
/// between consecutive poses (rotation at 1 cm of the circumscribed radius) must be free for
/// the body footprint; consecutive poses at most `spacing` apart (and rotation bounded).
inline ::testing::AssertionResult pathIsFree(const maps::FootprintChecker& body, const PlanResult& r,
                                             const Pose2& start, const Pose2& goal, double spacing) {
  if (r.path.size() < 2) return ::testing::AssertionFailure() << "path has " << r.path.size() << " poses";
  const auto near = [](const Pose2& a, const Pose2& b) {
    return std::hypot(a.x - b.x, a.y - b.y) < 1e-6 && std::abs(angleDiff(a.yaw, b.yaw)) < 1e-6;
  };
  if (!near(r.path.front(), start)) return ::testing::AssertionFailure() << "does not begin at the start";
  if (!near(r.path.back(), goal)) return ::testing::AssertionFailure() << "does not end at the goal";
  const double rc = body.footprint().circumscribedRadius();
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const Pose2& a = r.path[i - 1];
    const Pose2& b = r.path[i];
    const double dyaw = angleDiff(b.yaw, a.yaw);
    const double step = std::hypot(b.x - a.x, b.y - a.y);
    if (step > spacing + 1e-9 || rc * std::abs(dyaw) > spacing + 1e-9) {
      return ::testing::AssertionFailure() << "poses " << i - 1 << "-" << i << " too far apart: " << step;
    }
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(step, rc * std::abs(dyaw)) / 0.01)));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const Pose2 p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.yaw + t * dyaw};
      if (!body.isFree(p)) {
        return ::testing::AssertionFailure() << "collision between poses " << i - 1 << " and " << i << " at (" << p.x
                                             << ", " << p.y << ", " << p.yaw << ")";
      }
    }
  }
  return ::testing::AssertionSuccess();
}

/// Brute force, sharing no code with maps::FootprintChecker: the footprint rectangle at `p`
/// against every blocked cell square (occupied, or unknown) by the separating-axis test, and its
/// corners strictly inside the map.
inline bool rectangleFree(const maps::OccupancyGrid& g, const maps::Footprint& fp, const Pose2& p) {
  const double a = fp.halfLength(), b = fp.halfWidth(), c = std::cos(p.yaw), s = std::sin(p.yaw);
  const double r = g.resolution(), x0 = g.origin().x(), y0 = g.origin().y();
  const double ex = std::abs(c) * a + std::abs(s) * b, ey = std::abs(s) * a + std::abs(c) * b;
  if (p.x - ex <= x0 || p.y - ey <= y0 || p.x + ex >= x0 + g.width() * r || p.y + ey >= y0 + g.height() * r)
    return false;
  const int i0 = static_cast<int>(std::floor((p.x - ex - x0) / r)), i1 = static_cast<int>(std::floor((p.x + ex - x0) / r));
  const int j0 = static_cast<int>(std::floor((p.y - ey - y0) / r)), j1 = static_cast<int>(std::floor((p.y + ey - y0) / r));
  for (int j = std::max(0, j0); j <= std::min(g.height() - 1, j1); ++j) {
    for (int i = std::max(0, i0); i <= std::min(g.width() - 1, i1); ++i) {
      if (g.value(i, j) == 0) continue;
      // Cell centre relative to the pose, projected on the body axes; the square's half
      // projection on a body axis is (|c| + |s|) r / 2.
      const double cx = x0 + (i + 0.5) * r - p.x, cy = y0 + (j + 0.5) * r - p.y;
      const double h = 0.5 * r * (std::abs(c) + std::abs(s));
      const bool sep = std::abs(cx) > ex + 0.5 * r || std::abs(cy) > ey + 0.5 * r ||
                       std::abs(c * cx + s * cy) > a + h || std::abs(-s * cx + c * cy) > b + h;
      if (!sep) return false;
    }
  }
  return true;
}

/// Every pose and 1 cm linear SE(2) steps between consecutive poses (rotation at 1 cm of the
/// circumscribed radius) free by rectangleFree().
inline ::testing::AssertionResult posesFreeBruteForce(const maps::OccupancyGrid& g, const maps::Footprint& fp,
                                                      const std::vector<Pose2>& poses) {
  const double rc = fp.circumscribedRadius();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose2& a = poses[i == 0 ? 0 : i - 1];
    const Pose2& b = poses[i];
    const double dyaw = angleDiff(b.yaw, a.yaw);
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(std::hypot(b.x - a.x, b.y - a.y), rc * std::abs(dyaw)) / 0.01)));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const Pose2 p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.yaw + t * dyaw};
      if (!rectangleFree(g, fp, p))
        return ::testing::AssertionFailure() << "collision near pose " << i << " at (" << p.x << ", " << p.y << ", " << p.yaw << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace fourws::planning::test
