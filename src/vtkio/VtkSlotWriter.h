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
#include <cstdint>
#include <string>

#include "sim/Config.h"
#include "sim/SlotRun.h"

namespace clogsim {

void writeSlotFieldFile(const SlotFields& f, const Config& config, std::uint64_t step, const std::string& path);

}  // namespace clogsim
