#pragma once
// MD of the colloids and of the solvent particles near them, over one SRD
// collision interval dt_c, in N_MD velocity-Verlet steps of dt_MD = dt_c / N_MD:
//   V += F/M dt/2,  X += V dt,  F = F(X),  V += F/M dt/2
// for every free colloid and every "near" solvent particle (which also
// feels the body force g along y and is bounced back at the walls like the
// free streamers). A sticky wall binds a disc that comes within its touch
// distance for good; the wall takes the normal momentum. On the immobilised
// reading (colloids.wall = sticky) a bound disc never moves again; on the
// sliding reading (sticky_sliding: an infinitely deep well in x, nothing in
// y) it keeps its x and moves along y under the y components of every force,
// so bound discs drift with the flow until they meet a deposit
// (WallBinding.h). Forces: the double-Yukawa pair potential between colloids
// and the wall potential (PairForces.h), and the 48-24 colloid-solvent
// repulsion of reach r_cs = 2^(1/24) s. Pair forces are applied with exactly opposite
// signs, so momentum is exchanged exactly between colloids and solvent.
//
// Two time scales (r-RESPA, Tuckerman-Berne-Martyna). The pair well and the
// wall are far stiffer than the coupling: two discs falling into a 20 kT well
// hit the k_R = 12 core with h omega ~ 0.24 at dt_MD = 0.01, where velocity
// Verlet changes the energy of the pair by a few per cent per encounter and
// leaves an offset of ~1e-3 per bond formed. So the colloids' own forces
// (pairs and walls, "fast") are integrated in colloids.pair_substeps inner
// velocity-Verlet steps of dt_MD / pair_substeps, inside one outer step of
// dt_MD that kicks the colloids with the colloid-solvent forces ("slow") for
// dt_MD / 2 at its start and end:
//   V += F_slow/M dt/2,  [V += F_fast/M dt'/2, X += V dt', F_fast(X), V += F_fast/M dt'/2] x k,
//   F_slow(X, x), V += F_slow/M dt/2.
// The solvent keeps plain velocity Verlet with dt_MD. Every force is still
// applied with exactly opposite signs to both partners, so momentum stays
// exact; the scheme is symplectic and time reversible like plain Verlet,
// which it is for pair_substeps = 1.
//
// Which solvent particles are near (the skin). A particle that is not near
// streams freely for the whole interval and travels at most
//   d_j = |v_j| dt_c + |g| dt_c^2 / 2
// (bounce-back keeps the path length). A colloid moves at most `margin` (an
// energy bound: dt_c (V_max + sqrt(4 eps_cc / M) + 0.5), at least 0.05 a0;
// the actual displacement is checked after every interval and any excess is
// counted in marginViolations()). So a particle is made near when its
// distance to some colloid at the start of the interval is below
//   r_cs + margin + d_j,
// a per-particle skin: exact, and the near set is rebuilt every collision.
// Nothing can then enter a colloid's shell unseen, and the 48-24 wall (400 kT
// at r = 1.2) keeps solvent out of the core.
//
// The look-up uses the fixed unit cells of the solvent's cell list, each
// listing every colloid whose disc of radius r_cs + margin + skinCap overlaps
// the cell (ReachList.h) (skinCap = 1 a0, i.e. a
// speed of 10 a0/t0; faster particles, never seen in practice, are checked
// against every colloid). The same lists serve the colloid-solvent forces
// during the interval. Everything here runs on one thread in a fixed order,
// so it is deterministic; it takes a few thousand particles per interval.
//
// Sub-cycling of fast solvent particles (SolventSubcycling.h). The 48-24 wall has the length scale
// l = s/48 (0.027 a0): a particle meeting it at relative speed u oscillates
// at omega ~ u / l, and velocity Verlet needs h omega < 2 (at dt_MD = 0.01,
// u < ~5 a0/t0; beyond, the particle is shot into the core and the run blows
// up). So at the start of every MD step each near particle gets a k from its
// collision energy per mass in the colloids' frame,
//   w = sqrt(u^2 + 2 phi / m)    (u: largest speed relative to a colloid it
//                                  may reach this step, phi: 48-24 energy now)
//   k = 1 if w h <= l, else ceil(2 w h / l), capped at kMaxSubsteps = 64,
// i.e. the particles a plain step would move more than l, with hardly any
// collision among them at h = 0.01 (w > 2.7 a0/t0, the Maxwell tail), take k
// velocity-Verlet substeps of h/k: 2 per l of travel, so omega h/k <~ 0.5.
// w is constant through a collision (energy), so k does not change in mid-
// collision (a change of step length in the wall costs energy: the shadow
// Hamiltonian jumps). "May reach" is a distance gate, r < r_cs + u h + l +
// |g| h^2/2. The common path stays cheap: computeSlowForces also keeps each
// particle's phi and distance to the closest colloid, and a vectorised pass
// marks as candidates only the particles whose bound (|v| + fastest colloid
// speed)^2 + 2 phi/m exceeds (l/h)^2 and that are within the gate; only those
// get the exact rule (a loop over the colloids of their cell).
// The substeps see the colloids held at their positions after this MD
// step's drift, feel g, and are bounced back at the walls (streamParticle
// over h/k). Impulse bookkeeping, exact: with f_0 (step start), f_1..f_{k-1}
// (substeps) and f_k (step end) the pair forces on the particle, it receives
//   J = (h/2k)(f_0 + f_k) + (h/k) sum_m f_m,
// while the colloid's two half-kicks already give it -(h/2)(f_0 + f_k)
// through the slow force (f_0 at the step start's half-kick, f_k at the end's). The
// difference, (h/2 - h/2k)(f_0 + f_k) - (h/k) sum_m f_m per pair, is added to
// the colloid's velocity (divided by M) together with the end half-kick of
// the same MD step: colloid + solvent momentum is conserved to round-off at
// every MD step, and nothing is carried over to the next one (the slow
// force, which also serves the next step's first half-kick, stays the plain force).
// Sub-cycling only changes how near particles move inside the interval. The
// skin argument above is about the particles that are not near, which still
// stream freely, so d_j still bounds their path; and the reach lists serve
// any point a near particle reaches, substep positions included (every
// colloid within r_cs of it has moved at most `margin` from a start position
// within r_cs + margin, so it is listed in that point's cell).
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "colloids/ColloidParams.h"
#include "colloids/Colloids.h"
#include "colloids/DoubleYukawa.h"
#include "colloids/NearSolvent.h"
#include "colloids/PairForces.h"
#include "colloids/ReachBound.h"
#include "colloids/ReachList.h"
#include "colloids/SolventRepulsion.h"
#include "colloids/SolventSubcycling.h"
#include "colloids/WallBinding.h"
#include "colloids/WallPotential.h"
#include "core/ExactSum.h"
#include "core/PhaseClock.h"
#include "geometry/Channel.h"
#include "solvent/CellList.h"
#include "solvent/SolventParams.h"

namespace clogsim {

class ColloidDynamics {
 public:
  using SumReduction = exact::SumReduction;

  /// `bodyForce`: the acceleration g along +y that the near solvent feels, a0/t0^2.
  ColloidDynamics(const Channel& channel, const SolventParams& solvent, const ColloidParams& colloids,
                  double bodyForce);

  const DoubleYukawa& pair() const { return pair_; }
  const SolventRepulsion& solventRepulsion() const { return cs_; }
  const WallPotential& wall() const { return wall_; }
  double dtMd() const { return h_; }

  /// Start of a collision interval: sets the margin and the reach lists from
  /// the current colloid positions and velocities.
  void beginInterval(const Colloids& c);
  /// True if the solvent particle may come within reach of a colloid during
  /// the interval (then it must be integrated by integrate()).
  bool isNear(double x, double y, double vx, double vy) const {
    const double v2 = vx * vx + vy * vy;
    if (reach_.none(x, y) && v2 * dtc_ * dtc_ <= fastTravel2_) return false;  // the common case
    return isNearSlow(x, y, std::sqrt(v2));
  }
  /// isNear() for particles [0, n) of the arrays into near[i] (0 or 1): a
  /// vectorised pass rules out the common case, the rest take isNearSlow().
  /// A particle is a candidate if it is faster than the lists' skin, or if
  /// its cell's distance bound says it may reach a listed colloid
  /// (ReachBound.h). Every particle isNearSlow() would take passes, so the
  /// near set is exactly isNear()'s.
  void markNear(const double* __restrict x, const double* __restrict y, const double* __restrict vx,
                const double* __restrict vy, std::size_t n, std::uint8_t* __restrict near) const {
    // Locals only and pointers that do not alias: the byte stores to `near`
    // could otherwise alias any member, and GCC left the loop scalar (to
    // 2026-12-25).
    const float* __restrict nearest = reach_.nearestDistance();
    const double dt = dtc_, dt2 = dtc_ * dtc_, fast2 = fastTravel2_;
    const double off = reachbound::offset(cs_.reach(), margin_, g_, dt);
    const int lx = reach_.columns(), ly = reach_.rows();
    for (std::size_t i = 0; i < n; ++i) {  // vectorised: the cell as selects, and a gather
      const double v2 = vx[i] * vx[i] + vy[i] * vy[i];
      const std::size_t cell = CellList::fixedCellIn(x[i], y[i], lx, ly);
      near[i] = static_cast<std::uint8_t>(reachbound::mayReach(nearest[cell], off, v2 * dt2) | (v2 * dt * dt > fast2));
    }
    for (std::size_t i = 0; i < n; ++i)
      if (near[i]) near[i] = static_cast<std::uint8_t>(isNearSlow(x[i], y[i], std::sqrt(vx[i] * vx[i] + vy[i] * vy[i])));
  }
  /// N_MD steps of the colloids and the near solvent particles `near`
  /// (indices into p). `mdStep`: MD steps done before.
  void integrate(Colloids& c, SolventParticles& p, const std::vector<std::uint32_t>& near, std::int64_t mdStep);

  /// Potential energy of the colloids: pairs and walls, kT.
  double colloidEnergy(const Colloids& c) const { return fast_.energy(c); }
  /// Colloid-solvent potential energy, all pairs (for tests), kT.
  double couplingEnergy(const Colloids& c, const SolventParticles& p) const;

  std::int64_t marginViolations() const { return violations_; }
  std::int64_t intervals() const { return intervals_; }
  double meanNear() const { return intervals_ ? static_cast<double>(nearSum_) / static_cast<double>(intervals_) : 0; }
  double margin() const { return margin_; }
  /// Sub-cycled particle-steps (near solvent particles advanced in k > 1
  /// substeps in one MD step), the substeps they took, and the largest k.
  std::int64_t substeppedParticles() const { return subcycling_.particleSteps(); }
  std::int64_t substeps() const { return subcycling_.totalSubsteps(); }
  int maxSubstepsUsed() const { return subcycling_.largestK(); }
  /// Cap on k (default kMaxSubsteps); 1 switches sub-cycling off (for tests).
  void setMaxSubsteps(int k) { subcycling_.setMaxSubsteps(k); }
  static constexpr int kMaxSubsteps = SolventSubcycling::kMaxSubsteps;
  /// With exact sums only: the near solvent is shared between processes,
  /// whose per-colloid force and correction sums `r` adds (DistributedSolvent).
  void setSumReduction(SumReduction r) { reduce_ = std::move(r); }

  /// Where the MD's wall time goes (accumulated over every interval):
  /// colloid-solvent forces and the near solvent's own steps (sub-cycling
  /// included); the colloids' pair and wall forces with their inner r-RESPA
  /// steps; and the bookkeeping (reach lists, gather and scatter, kicks,
  /// capture, margin check).
  enum MdPhase : std::size_t { kNearSolvent, kPairs, kBookkeeping, kMdPhases };
  const PhaseClock& times() const { return clock_; }

 private:
  bool isNearSlow(double x, double y, double speed) const;
  // The steps of one MD step, in order (integrate() is the recipe).
  void kickColloids(const std::vector<double>& fx, const std::vector<double>& fy, double dt, Colloids& c) const;
  void innerSteps(Colloids& c, std::int64_t mdStep);
  void advanceNearSolvent(const Colloids& c, const std::vector<std::uint32_t>& near, std::int64_t mdStep);
  void applyImpulseCorrections(Colloids& c);
  void halfKickNearSolvent();
  /// Colloid-solvent forces: on the near solvent (into near_) and on the
  /// colloids (slowX_, slowY_; with exact sums into slowExact_, read by reduceSums).
  void computeSlowForces(const Colloids& c) {
    if (exact_)
      slowForces<true>(c);
    else
      slowForces<false>(c);
  }
  template <bool Exact>
  void slowForces(const Colloids& c);
  /// Exact sums: the colloids' sums added over the processes (the sub-cycling
  /// corrections too when `corrections`), then slowX_, slowY_ read from them.
  void reduceSums(std::size_t n, bool corrections);
  void checkMargin(const Colloids& c);

  Channel channel_;
  double dtc_, h_, g_, mSolvent_;
  int nmd_, inner_;
  double epsCC_;
  DoubleYukawa pair_;
  SolventRepulsion cs_;
  WallPotential wall_;
  WallBinding binding_;
  PairForces fast_;
  CellList cells_;
  ReachList reach_;
  SolventSubcycling subcycling_;
  double skinCap_ = 1.0, margin_ = 0.05, fastTravel2_ = 0.0;
  const Colloids* listed_ = nullptr;  // colloids of the reach lists
  std::vector<double> x0_, y0_;       // colloid positions at the start of the interval
  std::vector<double> fastX_, fastY_, slowX_, slowY_;  // colloid forces: pairs + walls, solvent
  bool exact_;                                         // solvent.exact_sums: order-free force sums
  std::vector<std::int64_t> slowExact_, reduced_;      // 4 per colloid (x, y as ExactSum pairs); the buffer
  SumReduction reduce_;
  NearSolvent near_;
  PhaseClock clock_{kMdPhases};
  std::int64_t violations_ = 0, intervals_ = 0, nearSum_ = 0;
};

}  // namespace clogsim
