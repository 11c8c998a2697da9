#pragma once
// Re-orders the solvent arrays by (unshifted) cell, row by row, so that the
// particles of one cell sit together in memory and the cell sums of the
// collision stay in cache. A stable counting sort: the order it produces is
// unique, so it is the same on any number of threads.
#include <vector>

#include "core/Box.h"
#include "solvent/SolventParticles.h"

namespace clogsim {

class CellSort {
 public:
  explicit CellSort(const Box& box) : box_(box) {}
  void sort(SolventParticles& p);
  std::size_t bytesPerParticle() const { return sizeof(double); }  // the scratch array

 private:
  Box box_;
  std::vector<std::uint32_t> start_;
  std::vector<double> scratch_;
};

}  // namespace clogsim
