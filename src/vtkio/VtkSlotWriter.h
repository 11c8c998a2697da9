#pragma once
// The 3-D slot's field series for ParaView: <run>/fields.pvd indexing
// <run>/fields/fields_<step>.vti, as in 2-D (VtkFieldWriter.h), but 3-D image
// data of Lx x Ly x Lz unit cells (points at integer coordinates, so the
// bounds are the slot). CELL data, averaged over the samples since the
// previous file (sim/SlotRun.h):
//   velocity     (u_x, u_y, u_z), a0/t0
//   speed        |u|, a0/t0
//   density      particles per a0^3
//   temperature  kT
// Field data: TimeValue (t0), Step, Samples, Program, Config, Units; float32
// arrays, binary appended, zlib, written to a temporary name and renamed.
// An MPI run of two or more ranks writes each rank's piece
// (fields_<step>_p<rank>.vti, its block of rows and layers) and a
// fields_<step>.pvti naming them, which the index lists.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/Config.h"
#include "sim/SlotRun.h"

namespace clogsim {

/// Writes `f` (the whole grid, or an MPI rank's piece: f.row0 and f.layer0
/// give its extent in the slot) to `path`. Throws IoError.
void writeSlotFieldFile(const SlotFields& f, const Config& config, std::uint64_t step, const std::string& path);
/// The text of an MPI run's fields_<step>.pvti naming the ranks' pieces
/// (vtkseries::pieceName, in rank order) of the blocks `pieces`.
std::string slotPvti(const Config& config, const std::vector<SlotFieldRegion>& pieces, std::uint64_t step);

}  // namespace clogsim
