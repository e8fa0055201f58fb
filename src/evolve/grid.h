// The toroidal population grid of SPEC section 10.
#pragma once

#include <vector>

namespace flyer {

/// A W x H grid whose edges wrap (a torus). Cells are numbered row by row.
class Grid {
 public:
  /// Both sides at least 5, so that the rings of 8 and 16 never overlap.
  Grid(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  int size() const { return width_ * height_; }
  /// The cell at column x, row y, wrapped.
  int cell(int x, int y) const;
  /// The 8 cells around `cell` (Chebyshev distance 1).
  const std::vector<int>& ring1(int cell) const { return ring1_[cell]; }
  /// The 16 cells of the next ring (Chebyshev distance 2).
  const std::vector<int>& ring2(int cell) const { return ring2_[cell]; }

 private:
  int width_, height_;
  std::vector<std::vector<int>> ring1_, ring2_;
};

}  // namespace flyer
