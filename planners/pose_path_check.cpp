#include "fourws/planning/pose_path_check.hpp"

#include <algorithm>
#include <cmath>

#include "fourws/angles.hpp"

namespace fourws::planning {

int motionPieces(const Pose2& a, const Pose2& b, double rc, double step) {
  const double travel = std::hypot(b.x - a.x, b.y - a.y) + rc * std::abs(angleDiff(b.yaw, a.yaw));
  return std::max(1, static_cast<int>(std::ceil(travel / step - 1e-12)));
}

bool posesFree(const maps::FootprintChecker& checker, const std::vector<Pose2>& poses, double step,
               std::size_t* first_bad) {
  const double rc = checker.footprint().circumscribedRadius();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    bool ok = checker.isFree(poses[k]);
    if (ok && k > 0) {
      const Pose2& a = poses[k - 1];
      const Pose2& b = poses[k];
      const int n = motionPieces(a, b, rc, step);
      const double dyaw = angleDiff(b.yaw, a.yaw);
      for (int i = 1; i < n && ok; ++i) {
        const double t = static_cast<double>(i) / n;
        ok = checker.isFree({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.yaw + t * dyaw});
      }
    }
    if (!ok) {
      if (first_bad) *first_bad = k;
      return false;
    }
  }
  return true;
}

}  // namespace fourws::planning
