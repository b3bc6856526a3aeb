// A* in one heading's slice of the configuration space, then greedy string pulling.
#include "fixed_heading_path.hpp"

#include "grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fourws::planning::detail {

std::vector<Eigen::Vector2d> fixedHeadingWaypoints(const maps::FootprintChecker& checker, const Eigen::Vector2d& start,
                                                   const Eigen::Vector2d& goal, double heading, double step,
                                                   std::size_t max_cells, const std::function<bool()>& stop) {
  const int w = checker.width(), h = checker.height();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (n > max_cells || !(step > 0.0)) return {};
  const double res = checker.resolution();
  const Eigen::Vector2d o = checker.origin();
  const auto freeAt = [&](const Eigen::Vector2d& p) { return checker.isFree({p.x(), p.y(), heading}); };
  const auto centre = [&](std::size_t c) {
    return Eigen::Vector2d(o.x() + res * (static_cast<double>(c % w) + 0.5), o.y() + res * (static_cast<double>(c / w) + 0.5));
  };
  const auto cellOf = [&](const Eigen::Vector2d& p) -> long long {
    const long long i = static_cast<long long>(std::floor((p.x() - o.x()) / res));
    const long long j = static_cast<long long>(std::floor((p.y() - o.y()) / res));
    if (i < 0 || j < 0 || i >= w || j >= h) return -1;
    return j * w + i;
  };
  const long long s = cellOf(start), g = cellOf(goal);
  if (s < 0 || g < 0 || !freeAt(start) || !freeAt(goal)) return {};
  // Straight sight at `step`: every sampled origin free at the heading.
  const auto sight = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 1; k <= pieces; ++k) {
      if (!freeAt(a + (b - a) * (static_cast<double>(k) / pieces))) return false;
    }
    return true;
  };
  if (s == g) return sight(start, goal) ? std::vector<Eigen::Vector2d>{start, goal} : std::vector<Eigen::Vector2d>{};

  std::vector<std::uint8_t> free(n);
  for (std::size_t c = 0; c < n; ++c) {
    if (c % static_cast<std::size_t>(w) == 0 && stop && stop()) return {};  // a row at a time
    free[c] = freeAt(centre(c)) ? 1 : 0;
  }
  free[static_cast<std::size_t>(s)] = free[static_cast<std::size_t>(g)] = 1;
  if (stop && stop()) return {};

  const std::vector<std::uint32_t> cells =
      gridShortestChain(free, w, h, static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(g), true, stop);
  if (cells.empty()) return {};

  std::vector<Eigen::Vector2d> chain;
  for (const std::uint32_t c : cells) chain.push_back(centre(c));
  chain.front() = start;
  chain.back() = goal;

  std::vector<Eigen::Vector2d> out{chain.front()};
  std::size_t i = 0;
  const std::size_t last = chain.size() - 1;
  while (i < last) {
    if (stop && stop()) return {};
    // Doubling then bisection for the farthest k in sight (sight is not monotone in k; any k
    // found is in sight, which is all the result needs).
    std::size_t good = i + 1, span = 1;
    if (!sight(chain[i], chain[good])) return {};  // a chain link out of sight: the slice is too coarse here
    while (good + span <= last && sight(chain[i], chain[good + span])) {
      good += span;
      span *= 2;
    }
    std::size_t bad = std::min(last + 1, good + span);
    while (bad - good > 1) {
      const std::size_t mid = good + (bad - good) / 2;
      if (mid <= last && sight(chain[i], chain[mid])) {
        good = mid;
      } else {
        bad = mid;
      }
    }
    out.push_back(chain[good]);
    i = good;
  }
  return out;
}

}  // namespace fourws::planning::detail
