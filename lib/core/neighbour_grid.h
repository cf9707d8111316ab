// Uniform grid over 2-D points for fixed-radius neighbour search: building and querying cost
// O(N) at road densities (a bounded number of agents per cell), instead of O(N^2) pair tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace roadcast::core {

class NeighbourGrid {
 public:
  NeighbourGrid(const std::vector<Eigen::Vector2d>& points, double cell_m);

  // Calls f(i, j, distance_m) once for every unordered pair i < j closer than radius_m
  // (radius_m must not exceed the cell size), until f returns false; returns false then. It tests
  // at most 5 * sum(n_c^2) pairs over the cells' counts n_c.
  template <typename F>
  bool for_each_pair_within(double radius_m, F&& f) const;

  // A lower bound on the pairs closer than the cell size, from the cells' counts alone, in O(cells):
  // a cell's n points fall into its 4 quarters (diagonal 0.71 cell), each quarter's points all
  // closer than a cell to each other, so there are at least n (n - 4) / 8 such pairs. Above a
  // cost limit it refuses a frame before any pair is tested; below it, sum(n_c^2) stays within
  // 8 x the limit + 4 N.
  std::size_t min_pairs_within_cell() const;

 private:
  static std::int64_t key(std::int64_t cx, std::int64_t cy) { return (cx << 32) ^ (cy & 0xffffffff); }
  std::int64_t cell_of(double v) const;

  const std::vector<Eigen::Vector2d>& points_;
  double cell_m_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

template <typename F>
bool NeighbourGrid::for_each_pair_within(double radius_m, F&& f) const {
  const double r2 = radius_m * radius_m;
  for (const auto& [k, members] : cells_) {
    const std::int64_t cx = cell_of(points_[members.front()].x());
    const std::int64_t cy = cell_of(points_[members.front()].y());
    // Visit this cell and 4 of its 8 neighbours, so each pair of cells is seen once.
    static constexpr int kOffsets[5][2] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (const auto& off : kOffsets) {
      const auto it = cells_.find(key(cx + off[0], cy + off[1]));
      if (it == cells_.end()) continue;
      const bool same = off[0] == 0 && off[1] == 0;
      for (std::size_t a = 0; a < members.size(); ++a) {
        const int i = members[a];
        for (std::size_t b = same ? a + 1 : 0; b < it->second.size(); ++b) {
          const int j = it->second[b];
          const double d2 = (points_[i] - points_[j]).squaredNorm();
          if (d2 < r2 && !f(i < j ? i : j, i < j ? j : i, std::sqrt(d2))) return false;
        }
      }
    }
  }
  return true;
}

}  // namespace roadcast::core
