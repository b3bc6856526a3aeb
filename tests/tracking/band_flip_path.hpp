#pragma once
// A path whose second leg starts with a forced flip while a second wheel of the same side is
// only within the flip hysteresis past the steering range's end (test_reference_trajectory,
// test_trackers).

#include <cmath>
#include <vector>

#include "fourws/angles.hpp"
#include "fourws/geometry.hpp"
#include "fourws/pose.hpp"

namespace fourws::test {

// A crab at 80 deg (heading 0) for 1 m, then 1 m of a motion whose left wheels roll past
// +90 deg: the rear one by 10 deg (it must flip), the front one by 1.5 deg (the default
// hysteresis is 3 deg).
inline std::vector<Pose2> bandFlipPath(const RobotGeometry& g) {
  const double a = 0.5 * g.L(), b = 0.5 * g.W();  // half wheelbase and half track
  // Left wheels (y = b): w_x = vx - omega b = -dx, w_y = vy +- omega a.
  const double dx = 0.02, rear = dx / std::tan(degToRad(10.0)), front = dx / std::tan(degToRad(1.5));
  const double omega = (front - rear) / (2.0 * a), vy = 0.5 * (front + rear), vx = omega * b - dx;
  std::vector<Pose2> p{{0, 0, 0}};
  for (int k = 1; k <= 100; ++k)
    p.push_back({0.01 * k * std::cos(degToRad(80.0)), 0.01 * k * std::sin(degToRad(80.0)), 0.0});
  const double h = 0.01 / std::hypot(vx, vy);
  for (int k = 0; k < 100; ++k) p.push_back(integrate(p.back(), Twist{vx, vy, omega}, h));
  return p;
}

}  // namespace fourws::test
