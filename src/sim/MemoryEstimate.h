#pragma once
// What a run of a config will hold in memory, estimated from the config
// alone (nothing is allocated): the solvent arrays and their sort scratch,
// the collision and sort cells, the averaged fields of the VTK output, the
// colloids and the solvent near them. Checked against the machine's
// available memory before a run allocates its box (io/ConfigValidation.h).
#include "sim/Config.h"

namespace clogsim {

struct MemoryEstimate {
  double solvent = 0.0;   ///< particle arrays and sort scratch, bytes
  double cells = 0.0;     ///< collision sums, rotations, sort starts, bytes
  double fields = 0.0;    ///< averaged VTK fields (output.vtk_interval > 0), bytes
  double colloids = 0.0;  ///< discs, their MD arrays and near solvent, bytes
  double total() const { return solvent + cells + fields + colloids; }
};

MemoryEstimate estimateMemory(const Config& c);

}  // namespace clogsim
