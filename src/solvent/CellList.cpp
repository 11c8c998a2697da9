#include "solvent/CellList.h"

namespace clogsim {

void CellList::sort(SolventParticles& p, std::vector<std::uint32_t>* ids) {
  const std::size_t n = p.size();
  const std::size_t ncell = fixedCellCount();
  start_.assign(ncell + 1, 0);
  // Pass 1: fixed cell of every particle (kept in p.cell) and the counts.
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<std::uint32_t>(fixedCellOf(p.x[i], p.y[i]));
    p.cell[i] = c;
    ++start_[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  // Pass 2: destination of every particle, stored over its cell index.
  for (std::size_t i = 0; i < n; ++i) p.cell[i] = start_[p.cell[i]]++;
  // Each start_[c] now holds the end of cell c, the start of c + 1: shift back.
  for (std::size_t c = ncell; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
  // Pass 3: permute each array through one scratch array.
  scratch_.resize(n);
  const auto sn = static_cast<std::ptrdiff_t>(n);
  for (std::vector<double>* a : {&p.x, &p.y, &p.vx, &p.vy}) {
    const double* src = a->data();
    double* dst = scratch_.data();
    const std::uint32_t* dest = p.cell.data();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < sn; ++i) dst[dest[i]] = src[i];
    a->swap(scratch_);
  }
  if (ids) {
    std::vector<std::uint32_t> sorted(n);
    for (std::size_t i = 0; i < n; ++i) sorted[p.cell[i]] = (*ids)[i];
    ids->swap(sorted);
  }
}

}  // namespace clogsim
