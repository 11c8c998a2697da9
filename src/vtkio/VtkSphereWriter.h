#pragma once
// The 3-D slot's sphere series for ParaView: <run>/spheres.pvd indexing
// <run>/spheres/spheres_<step>.vtu, one file every output.vtk_interval steps
// (with colloids on). Each .vtu is an unstructured grid of one point per
// sphere centre (x, y, z; float64) and one VTK_VERTEX cell per point, in the
// order of the sphere arrays. POINT data (instantaneous):
//   radius       sigma/2, a0 (float32; Glyph with "Scale by" radius)
//   velocity     (V_x, V_y, V_z), a0/t0 (float32)
//   force        (F_x, F_y, F_z), kT/a0 (float32)
//   state        int: 0 free, 1 on a wall, 2 in a deposit connected to a wall
//                (deposits/SphereDeposits.h)
//   cluster_id   int: id of the cluster's first sphere (bond graph)
//   attach_time  t0 at which it stuck to a sticky wall; -1 never (float64)
//   id           int: stable identity (insertion order)
// Field data: TimeValue (t0), Step, Program, Config, Units; binary appended,
// zlib, written to a temporary name and renamed.
#include <cstdint>
#include <string>

#include "colloids/Spheres.h"
#include "deposits/SphereDeposits.h"
#include "sim/Config.h"

namespace clogsim {

void writeSphereFile(const Spheres& s, const SphereDepositSummary& d, const Config& config, std::uint64_t step,
                     const std::string& path);

}  // namespace clogsim
