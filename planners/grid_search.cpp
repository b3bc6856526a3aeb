// A* on an occupancy mask, 8- or 16-connected.
#include "grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <queue>
#include <tuple>

namespace fourws::planning::detail {

std::vector<std::uint32_t> gridShortestChain(const std::vector<std::uint8_t>& free, int w, int h, std::uint32_t s,
                                             std::uint32_t g, bool knight_moves, const std::function<bool()>& stop) {
  static constexpr int kMoves[16][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},  {1, 1},  {1, -1}, {-1, 1},  {-1, -1},
                                        {2, 1}, {2, -1}, {-2, 1}, {-2, -1}, {1, 2}, {1, -2}, {-1, 2}, {-1, -2}};
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const int moves = knight_moves ? 16 : 8;
  const int gx = static_cast<int>(g % w), gy = static_cast<int>(g / w);
  const auto heuristic = [&](std::size_t c) {
    const double dx = std::abs(static_cast<int>(c % w) - gx), dy = std::abs(static_cast<int>(c / w) - gy);
    return knight_moves ? std::hypot(dx, dy) : std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy);
  };
  const auto isFree = [&](int i, int j) { return i >= 0 && j >= 0 && i < w && j < h && free[static_cast<std::size_t>(j) * w + i]; };
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::vector<float> cost(n, std::numeric_limits<float>::infinity());
  std::vector<std::uint32_t> parent(n, kNone);
  using Item = std::tuple<double, float, std::uint32_t>;  // (cost + heuristic, cost, cell)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  cost[s] = 0.0f;
  open.push({heuristic(s), 0.0f, s});
  bool found = false;
  std::size_t pops = 0;
  while (!open.empty()) {
    const auto [f, gu, u] = open.top();
    open.pop();
    if (u == g) {
      found = true;
      break;
    }
    if (gu > cost[u]) continue;  // stale entry
    if ((++pops & 4095u) == 0 && stop && stop()) return {};
    const int ui = static_cast<int>(u % w), uj = static_cast<int>(u / w);
    for (int k = 0; k < moves; ++k) {
      const int di = kMoves[k][0], dj = kMoves[k][1];
      const int vi = ui + di, vj = uj + dj;
      if (!isFree(vi, vj)) continue;
      if (di != 0 && dj != 0) {
        if (!isFree(vi, uj) || !isFree(ui, vj)) continue;
        if (std::abs(di) == 2 && (!isFree(ui + di / 2, uj) || !isFree(ui + di / 2, vj))) continue;
        if (std::abs(dj) == 2 && (!isFree(ui, uj + dj / 2) || !isFree(vi, uj + dj / 2))) continue;
      }
      const std::size_t v = static_cast<std::size_t>(vj) * w + vi;
      const float step = k < 4 ? 1.0f : k < 8 ? 1.41421356f : 2.23606798f;
      const float gv = gu + step;
      if (gv >= cost[v]) continue;
      cost[v] = gv;
      parent[v] = u;
      open.push({gv + heuristic(v), gv, static_cast<std::uint32_t>(v)});
    }
  }
  if (!found) return {};
  std::vector<std::uint32_t> chain;
  for (std::uint32_t c = g; c != kNone; c = parent[c]) {
    chain.push_back(c);
    if (c == s) break;
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

}  // namespace fourws::planning::detail
