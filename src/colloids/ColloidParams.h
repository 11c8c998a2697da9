#pragma once
// Parameters of the MD colloids (docs/MODEL.md section 3, "Colloids"). Units: a0 = m =
// kT = 1, time t0 = a0 sqrt(m/kT). Colloids are off unless area_fraction or
// count is set.
#include <cstddef>
#include <cstdint>

#include "solvent/SolventParams.h"

namespace clogsim {

/// How a colloid interacts with the walls at x = 0 and x = Lx.
enum class WallMode {
  Sticky,     ///< touching the wall immobilises it for good (eps_cw = -infinity)
  /// Touching the wall binds it for good in the normal direction (an
  /// infinitely deep well) while it stays free to slide along the wall under
  /// the solvent, pair and external forces.
  StickySliding,
  Coated,     ///< mirror image of the pair well: phi_cw(x) = phi_cc(2x)
  Repulsive,  ///< steep 48-24 repulsion only (reference runs)
};

struct ColloidParams {
  double areaFraction = 0.0;  ///< disc area / box area, dimensionless; 0 with count = 0: no colloids
  int count = 0;              ///< exact number of discs (> 0 overrides areaFraction)
  double diameter = 3.0;      ///< sigma_cc, a0
  double mass = 0.0;          ///< M, m; 0 = matched to the displaced fluid, rho pi sigma^2 / 4
  double epsCC = 10.0;        ///< depth of the pair well eps_cc, kT
  double wellGap = 0.1;       ///< r_m - sigma: position of the minimum beyond contact, a0
  double kRepulsive = 12.0;   ///< k_R, screening of the repulsive Yukawa, 1/a0
  double kAttractive = 6.0;   ///< k_A, screening of the attractive Yukawa, 1/a0 (k_A < k_R)
  double cutoff = 4.5;        ///< pair cut-off (potential shifted to zero there), a0
  double epsCS = 2.5;         ///< eps_cs of the colloid-solvent 48-24 repulsion, kT
  double sigmaCS = 1.3;       ///< s of the colloid-solvent repulsion, a0
  int mdSteps = 10;           ///< N_MD: velocity-Verlet steps per SRD collision (dt_MD = dt_c / N_MD)
  int pairSubsteps = 4;       ///< inner steps of the colloid pair and wall forces per MD step (dt_MD / this)
  WallMode wall = WallMode::Sticky;
  int coverageSegments = 45;  ///< segments along y for the wall coverage
  double insertGap = 0.5;     ///< minimum surface gap between inserted discs and to the walls, a0
  double externalForce = 0.0; ///< constant force on every disc along +y, kT/a0 (0 = none)

  bool enabled() const { return count > 0 || areaFraction > 0.0; }
  /// Whether touching a wall binds a disc for good (both sticky readings).
  bool stickyWall() const { return wall == WallMode::Sticky || wall == WallMode::StickySliding; }
};

/// colloids.count, else area_fraction * area / (pi sigma^2 / 4), rounded; area in a0^2.
std::size_t discCount(const ColloidParams& p, double area);
/// M: colloids.mass, else the mass of the displaced fluid, rho pi sigma^2 / 4 (rho = M_f m).
double discMass(const ColloidParams& p, const SolventParams& solvent);

}  // namespace clogsim
