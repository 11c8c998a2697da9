#pragma once
// The SRD collision written as plainly as it can be: one cell at a time, every
// sum spelled out, no tiles, no chunks, no vector tricks. It is the definition
// that the fast kernel in SrdCollision.h must reproduce to rounding, with the
// same random numbers:
//
//  * cell of a particle: column floor(x + sx) (Lx + 1 columns with walls, the
//    first and last cut by a wall; wrapped mod Lx when x is periodic), row
//    floor(y + sy) mod Ly, index row * columns + column;
//  * rotation sign: bit 0 of word 0 of the Philox block
//    (Collision, step, cell, 0): set means +alpha;
//  * wall-cut cells (with solvent.virtual_wall_particles): virtual particles
//    from fillWallCell (WallFiller.h) drawn with Rng(seed, WallFill, step,
//    cell); the mirror rule's reference fluid is the wall cells of the
//    solvent.wall_mirror_rows rows on either side, the cell's own row left out;
//  * thermostat (every solvent.thermostat_interval steps): the relative
//    kinetic energy E of the real particles about the cell's centre-of-mass
//    velocity u is replaced by kT g, g a Gamma draw: in a bulk cell of
//    2 <= n <= 8 particles, g = -log of the product of n - 1 uniforms taken
//    from words 1 to 7 of the blocks (Collision, step, cell, 0) and
//    (..., 1); in a wall-cut cell (shape n (1 - 1/(n + n_virtual))) or a cell
//    of more than 8 particles, g comes from Rng(seed, Collision, step, cell, 2).
//
// Slow (it keeps a member list per cell); used by the tests only.
#include <cstdint>

#include "geometry/Channel.h"
#include "solvent/CellList.h"
#include "solvent/SolventParams.h"
#include "solvent/SolventParticles.h"

namespace clogsim {

/// Collides every particle of `p` once on the grid shifted by `shift`.
void referenceCollision(const Channel& channel, const SolventParams& params, SolventParticles& p,
                        const GridShift& shift, std::uint64_t seed, std::uint64_t step);

}  // namespace clogsim
