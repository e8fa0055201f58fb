#include "evolve/grid.h"

#include <algorithm>
#include <cstdlib>

namespace flyer {

Grid::Grid(int width, int height) : width_(width), height_(height) {
  ring1_.resize(size());
  ring2_.resize(size());
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const int c = cell(x, y);
      for (int dy = -2; dy <= 2; ++dy) {
        for (int dx = -2; dx <= 2; ++dx) {
          const int d = std::max(std::abs(dx), std::abs(dy));
          if (d == 1) ring1_[c].push_back(cell(x + dx, y + dy));
          if (d == 2) ring2_[c].push_back(cell(x + dx, y + dy));
        }
      }
    }
  }
}

int Grid::cell(int x, int y) const {
  x %= width_;
  y %= height_;
  if (x < 0) x += width_;
  if (y < 0) y += height_;
  return y * width_ + x;
}

}  // namespace flyer
