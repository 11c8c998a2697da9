#include "sim/MemoryEstimate.h"

#include <cmath>
#include <algorithm>
#include <numbers>

#include "solvent/CellList.h"
#include "solvent/SolventParticles.h"
#include "solvent/Srd3d.h"
#include "solvent/SrdCollision.h"

namespace clogsim {
namespace {

// Doubles per cell of the field averager: 5 sums, 4 per chunk, 6 fields, and a
// copy of the 6 fields in the VTK image being written.
constexpr double kFieldDoublesPerCell = 5.0 + 4.0 * SrdCollision::kChunks + 6.0 + 6.0;
// Per disc: Colloids (8 doubles, state, id, attach step) and the MD's start
// positions and force splits (6 doubles).
constexpr double kBytesPerDisc = 14.0 * 8 + 2.0 * 4 + 8;
// Per near solvent particle: NearSolvent's 8 doubles and two index lists.
constexpr double kBytesPerNear = 8.0 * 8 + 2.0 * 4;

}  // namespace

MemoryEstimate estimateMemory(const Config& c) {
  MemoryEstimate m;
  const double particles = c.solvent.density * c.box.cells();
  const double fixedCells = c.box.cells();
  const double collisionCells = (c.box.lx + 1.0) * c.box.ly * (c.box.threeD() ? c.box.lz + 1.0 : 1.0);
  if (c.box.threeD()) {  // Srd3d.h: six doubles, a cell index, the sort's order and scratch
    m.solvent = particles * (static_cast<double>(SolventParticles3::bytesPerParticle()) + 12.0);
    m.cells = collisionCells * static_cast<double>(Srd3dSolvent::bytesPerCell()) + fixedCells * 4.0;
    // SlotRun.h: the averager's five sums per cell and, while a file is written, six averages.
    if (c.output.vtkInterval > 0) m.fields = fixedCells * 11.0 * 8.0;
    return m;
  }
  m.solvent = particles * static_cast<double>(SolventParticles::bytesPerParticle() + CellList::sortBytesPerParticle());
  m.cells = collisionCells * static_cast<double>(SrdCollision::bytesPerCell()) +
            fixedCells * static_cast<double>(CellList::sortBytesPerCell());
  if (c.output.vtkInterval > 0) m.fields = collisionCells * kFieldDoublesPerCell * 8.0;
  if (c.colloids.enabled()) {
    const double discs = static_cast<double>(colloidCount(c));
    // The solvent within a shell of a cell beyond the repulsion's reach of each disc, at most all of it.
    const double r = std::max(c.colloids.sigmaCS * 1.03, 0.5 * c.colloids.diameter) + 1.0;
    const double shell = std::numbers::pi * r * r;
    m.colloids = discs * kBytesPerDisc + std::min(particles, discs * shell * c.solvent.density) * kBytesPerNear;
  }
  return m;
}

}  // namespace clogsim
