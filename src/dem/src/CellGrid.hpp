/**
 * @file CellGrid.hpp
 * @brief Uniform cell grid over the bounding box of a point set (broad search), CSR by cell.
 */
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "dem/System.hpp"

namespace dem {

struct CellGrid {
  Vec3 lo = Vec3::Zero();
  double cs = 1, invCs = 1;
  std::array<int, 3> nc = {1, 1, 1};
  std::vector<int> start;   ///< CSR offsets, size nCells + 1
  std::vector<int> items;   ///< point indices cell by cell
  std::vector<int> cellOf;  ///< cell of each point
  std::vector<int> fill;    ///< scratch of build()

  /// Bin the points with (at least) the given cell size.
  void build(const std::vector<Vec3>& x, double cellSize);

  int coord(double v, int d) const {
    const int c = int(std::floor((v - lo[d]) * invCs));
    return std::min(std::max(c, 0), nc[d] - 1);
  }
  int cellIndex(const Vec3& p) const {
    return (coord(p[2], 2) * nc[1] + coord(p[1], 1)) * nc[0] + coord(p[0], 0);
  }
};

}  // namespace dem
