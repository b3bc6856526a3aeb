#pragma once
// Internal: A* over the free cells of a grid (the guide's and the held-heading search's).
// Only planners/*.cpp include it.

#include <cstdint>
#include <functional>
#include <vector>

namespace fourws::planning::detail {

/// The cells (row-major indices, from `start` to `goal`) of a shortest chain of moves between
/// free cells (`free[c]` nonzero) of a `width` x `height` grid, or empty when there is none or
/// `stop` (polled every 4096 expansions; may be empty) returns true.
/// Moves: the 8 neighbours, a diagonal only when both cells beside it are free (no corner
/// cutting), octile heuristic; with `knight_moves` also the 8 knight moves, each only when the
/// four cells it passes are free, Euclidean heuristic. Costs in cells. Deterministic.
std::vector<std::uint32_t> gridShortestChain(const std::vector<std::uint8_t>& free, int width, int height,
                                             std::uint32_t start, std::uint32_t goal, bool knight_moves,
                                             const std::function<bool()>& stop = {});

}  // namespace fourws::planning::detail
