#include "parallel/SlabDecomposition.h"

#include <algorithm>

#include "core/Errors.h"

namespace clogsim {

namespace {

void requireExactSums(const Config& config) {
  if (!config.solvent.exactSums)
    throw ConfigError("an MPI run needs solvent.exact_sums = true (its sums must not depend on the decomposition)");
}

// Why `ranks` slabs along y cannot run, or "" when they can.
std::string slabProblem(const Config& config, int ranks, int halo, bool bandMustFit) {
  if (ranks < 2) return "";
  const SlabDecomposition slabs(config.box.ly, ranks);
  const int need = std::max(2, halo);
  bool fits = slabs.thinnest() >= need;
  for (int r = 0; bandMustFit && r < ranks; ++r) fits = fits && slabs.rowsOf(r) + 2 * halo <= config.box.ly;
  if (fits) return "";
  std::string why = "box.ly = " + std::to_string(config.box.ly) + " over " + std::to_string(ranks) +
                    " MPI ranks leaves slabs of " + std::to_string(slabs.thinnest()) + " rows; each needs at least " +
                    std::to_string(need) + " rows";
  if (bandMustFit && halo > 0)
    why += ", and " + std::to_string(2 * halo) +
           " rows beyond it (the mirror wall fill's solvent.wall_mirror_rows on either side)";
  else if (halo > 2)
    why += " (the mirror wall fill's solvent.wall_mirror_rows)";
  return why + ": use fewer ranks or a longer box";
}

void checkLayers(int ranksZ, int layers) {
  if (ranksZ < 2) return;
  const SlabDecomposition z(layers, ranksZ);
  if (z.thinnest() < 2)
    throw ConfigError("run.decomposition: " + std::to_string(layers) + " cell layers along z over " +
                      std::to_string(ranksZ) + " ranks leaves slabs of " + std::to_string(z.thinnest()) +
                      " layers; each needs at least 2: fewer ranks along z");
}

}  // namespace

void checkSlabs(const Config& config, int ranks, int halo, bool bandMustFit) {
  requireExactSums(config);
  if (const std::string why = slabProblem(config, ranks, halo, bandMustFit); !why.empty()) throw ConfigError(why);
}

RankLayout chooseLayout(const Config& config, int ranks, int halo, bool slot, int layers) {
  requireExactSums(config);
  if (config.run.ranksY > 0) {  // forced
    const RankLayout l{config.run.ranksY, config.run.ranksZ};
    if (l.ranks() != ranks)
      throw ConfigError("run.decomposition = \"" + l.text() + "\" needs " + std::to_string(l.ranks()) +
                        " MPI ranks, this run has " + std::to_string(ranks) +
                        " (set run.decomposition = \"auto\", or start that many)");
    if (l.z > 1 && !slot)
      throw ConfigError("run.decomposition = \"" + l.text() +
                        "\": the 2-D capillary is split along y only (ranks along z need the 3-D slot)");
    checkSlabs(config, l.y, halo, slot);
    checkLayers(l.z, layers);
    return l;
  }
  const std::string alongY = slabProblem(config, ranks, halo, slot);
  if (alongY.empty()) return {ranks, 1};
  // The slot: the most ranks along y whose slabs fit, the rest along z.
  for (int y = ranks - 1; slot && y >= 1; --y) {
    const int z = ranks / y;
    if (ranks % y == 0 && slabProblem(config, y, halo, true).empty() && SlabDecomposition(layers, z).thinnest() >= 2)
      return {y, z};
  }
  throw ConfigError(alongY);
}

}  // namespace clogsim
