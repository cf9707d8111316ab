#include "core/neighbour_grid.h"

#include <cmath>
#include <stdexcept>

namespace roadcast::core {

NeighbourGrid::NeighbourGrid(const std::vector<Eigen::Vector2d>& points, double cell_m) : points_(points), cell_m_(cell_m) {
  if (!(cell_m > 0)) throw std::invalid_argument("NeighbourGrid: cell size must be positive");
  cells_.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    cells_[key(cell_of(points[i].x()), cell_of(points[i].y()))].push_back(static_cast<int>(i));
  }
}

std::size_t NeighbourGrid::min_pairs_within_cell() const {
  std::size_t pairs = 0;
  for (const auto& [k, members] : cells_) {
    const std::size_t n = members.size();
    if (n > 4) pairs += n * (n - 4) / 8;
  }
  return pairs;
}

std::int64_t NeighbourGrid::cell_of(double v) const { return static_cast<std::int64_t>(std::floor(v / cell_m_)); }

}  // namespace roadcast::core
