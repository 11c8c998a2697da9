#include "parallel/SlabDecomposition.h"

#include <algorithm>

#include "core/Errors.h"

namespace clogsim {

void checkSlabs(const Config& config, int ranks, int halo, bool bandMustFit) {
  if (!config.solvent.exactSums)
    throw ConfigError("an MPI run needs solvent.exact_sums = true (its sums must not depend on the decomposition)");
  if (ranks < 2) return;
  const SlabDecomposition slabs(config.box.ly, ranks);
  const int need = std::max(2, halo);
  bool fits = slabs.thinnest() >= need;
  for (int r = 0; bandMustFit && r < ranks; ++r) fits = fits && slabs.rowsOf(r) + 2 * halo <= config.box.ly;
  if (fits) return;
  std::string why = "box.ly = " + std::to_string(config.box.ly) + " over " + std::to_string(ranks) +
                    " MPI ranks leaves slabs of " + std::to_string(slabs.thinnest()) + " rows; each needs at least " +
                    std::to_string(need) + " rows";
  if (bandMustFit && halo > 0)
    why += ", and " + std::to_string(2 * halo) +
           " rows beyond it (the mirror wall fill's solvent.wall_mirror_rows on either side)";
  else if (halo > 2)
    why += " (the mirror wall fill's solvent.wall_mirror_rows)";
  throw ConfigError(why + ": use fewer ranks or a longer box");
}

}  // namespace clogsim
