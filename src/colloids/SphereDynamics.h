#pragma once
// MD of the spheres of the 3-D slot and of the solvent particles near them,
// over one SRD collision interval dt_c in N_MD steps of dt_MD = dt_c / N_MD:
// the 3-D counterpart of ColloidDynamics.h, with the same scheme and the same
// guarantees, one more axis.
//
// * Forces: the double-Yukawa pair force and the wall force on every walled
//   side (SphereForces.h) are "fast" and take colloids.pair_substeps inner
//   velocity-Verlet steps per MD step (r-RESPA); the Padding-Louis 48-24
//   colloid-solvent repulsion of reach r_cs = 2^(1/24) s is "slow": it kicks
//   the spheres for dt_MD / 2 at the start and the end of each MD step and
//   moves the near solvent by plain velocity Verlet (with the body force g
//   along +y and bounce-back at every wall). Every pair force acts on both
//   partners with exactly opposite signs: sphere + solvent momentum is
//   exchanged exactly.
// * The near solvent: a particle is near when, at the start of the interval,
//   its distance to some sphere is below r_cs + margin + d_j, where
//   d_j = |v_j| dt_c + |g| dt_c^2 / 2 bounds its free path and `margin`
//   bounds a sphere's displacement over the interval (an energy bound,
//   dt_c (V_max + sqrt(4 eps_cc / M) + 0.5), at least 0.05 a0; checked after
//   every interval, an excess is counted in marginViolations()). Every other
//   particle streams freely and can never enter a shell unseen. Near
//   particles are found through per-cell lists of the spheres whose ball of
//   r_cs + margin + 1 a0 overlaps the cell (SphereReach.h); faster particles
//   are checked against every sphere.
// * Sub-cycling of fast near particles: at each MD step a near particle gets
//   k = 1, or ceil(2 w h / l) (at most 64) when w h > l, where l = s/48 is the
//   48-24 wall's length scale, h = dt_MD and w = sqrt(u^2 + 2 phi / m) its
//   collision energy per mass in the frame of the spheres it may reach (u the
//   largest relative speed, phi the 48-24 energy). It then takes k velocity-
//   Verlet substeps of h/k against the spheres held where this MD step left
//   them; the difference between the impulse it receives and the -(h/2)(f_0 +
//   f_k) of the spheres' half-kicks is given to the spheres with the end
//   half-kick of the same MD step, so momentum stays exact at every MD step.
// * Sticky walls: a free sphere whose centre comes within the touch distance
//   of any walled side (WallPotential::touchDistance) is immobilised for good
//   (state Wall, attachStep the MD step, v = 0); the wall takes its momentum.
//   Coated and repulsive walls bind nothing.
// * Sums over the near solvent: the 48-24 forces and the sub-cycling
//   impulses a sphere receives are added in the order-independent fixed
//   point of core/ExactSum.h (to 2^-52 per term), so they are the same
//   whichever order the near particles come in. That is what lets MPI ranks
//   share the solvent (parallel/DistributedSlot.h): each rank runs this MD
//   on its own near particles, with the spheres replicated, and the
//   per-sphere sums are added over the ranks (setSumReduction) once per MD
//   step; every sphere update then is the same arithmetic on every rank.
// The near solvent's part of the MD runs on every thread (each particle on
// one, its sums into that thread's exact sums); the spheres' own steps run
// on one. The result is the same on any number of threads: deterministic.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "colloids/ColloidParams.h"
#include "colloids/DoubleYukawa.h"
#include "colloids/SolventRepulsion.h"
#include "colloids/SphereForces.h"
#include "colloids/SphereReach.h"
#include "colloids/Spheres.h"
#include "colloids/WallPotential.h"
#include "core/ExactSum.h"
#include "core/PhaseClock.h"
#include "geometry/Slot.h"
#include "solvent/SolventParams.h"
#include "solvent/Srd3d.h"

namespace clogsim {

/// The near solvent gathered for the MD, with the force from the spheres at
/// the last evaluation, the squared distance to the closest listed sphere and
/// the 48-24 energy there.
struct NearSolvent3 {
  std::vector<double> x, y, z, vx, vy, vz, fx, fy, fz, rmin2, phi;
  std::size_t size() const { return x.size(); }
};

class SphereDynamics {
 public:
  static constexpr int kMaxSubsteps = 64;
  using SumReduction = exact::SumReduction;  ///< none in one process

  SphereDynamics(const Slot& slot, const SolventParams& solvent, const ColloidParams& colloids, double bodyForce);

  const DoubleYukawa& pair() const { return pair_; }
  const SolventRepulsion& solventRepulsion() const { return cs_; }
  const WallPotential& wall() const { return wall_; }
  double dtMd() const { return h_; }
  /// How far a sphere may move in this interval (beginInterval sets it), a0.
  double margin() const { return margin_; }

  /// Start of a collision interval: the margin and the reach lists.
  void beginInterval(const Spheres& s);
  /// The near particles of `p`: flags (one per particle, 0 or 1) and their indices in order.
  void collectNear(const SolventParticles3& p, std::vector<std::uint8_t>& flags,
                   std::vector<std::uint32_t>& index) const;
  /// N_MD steps of the spheres and the near particles `near` of p. `mdStep`: MD steps done before.
  void integrate(Spheres& s, SolventParticles3& p, const std::vector<std::uint32_t>& near, std::int64_t mdStep);

  /// Pair and wall energy of the spheres, kT.
  double colloidEnergy(const Spheres& s) const { return fast_.energy(s); }
  /// Sphere-solvent energy over every pair (for tests), kT.
  double couplingEnergy(const Spheres& s, const SolventParticles3& p) const;

  std::int64_t marginViolations() const { return violations_; }
  double meanNear() const { return intervals_ ? static_cast<double>(nearSum_) / static_cast<double>(intervals_) : 0; }
  std::int64_t substeppedParticles() const { return subParticles_; }
  int maxSubstepsUsed() const { return maxK_; }
  /// Cap on k; 1 switches sub-cycling off (for tests).
  void setMaxSubsteps(int k) { maxSubsteps_ = k < 1 ? 1 : k; }
  /// The near solvent is shared between processes: their per-sphere sums are added by `r`.
  void setSumReduction(SumReduction r) { reduce_ = std::move(r); }

 private:
  bool isNearSlow(double x, double y, double z, double speed) const;
  void kick(const std::vector<double>& fx, const std::vector<double>& fy, const std::vector<double>& fz, double dt,
            Spheres& s) const;
  void innerSteps(Spheres& s, std::int64_t done);
  void capture(Spheres& s, std::int64_t when) const;
  void computeSlowForces(const Spheres& s);
  /// f(j, acc) for j in [0, n) over the threads, acc the thread's exact sums (parts_); rethrows the first error.
  template <class F>
  void onThreads(std::size_t n, F&& f);
  /// The slow force on near particle j (into near_) and its share of the spheres' (into the thread's acc).
  void slowForcesOn(const Spheres& s, std::size_t j, double rc2, std::int64_t* acc);
  /// The per-sphere sums added over the processes (with the impulses when
  /// `impulses`), then the slow forces read from them.
  void reduceSums(std::size_t ns, bool impulses);
  /// Adds (tx, ty, tz) to the sum at acc (three hi/lo pairs); a term out of range is a blow-up.
  void addExact(std::int64_t* acc, double tx, double ty, double tz, std::uint32_t sphere) const;
  void advanceNear(const Spheres& s, const std::vector<std::uint32_t>& near, std::int64_t mdStep);
  /// The near particle j's velocity kick by its force and g over dt.
  void kickNear(std::size_t j, double dt) {
    const double a = dt / mSolvent_;
    near_.vx[j] += a * near_.fx[j];
    near_.vy[j] += a * near_.fy[j] + g_ * dt;
    near_.vz[j] += a * near_.fz[j];
  }
  void checkMargin(const Spheres& s);
  // Sub-cycling.
  void chooseSubsteps(const Spheres& s);
  int substepRule(const Spheres& s, std::size_t j, double vColloid) const;
  /// The force at (x, y, z) into f; books w times each pair's into the spheres' impulses of acc.
  void bookImpulse(const Spheres& s, double x, double y, double z, double w, double f[3], std::int64_t* acc) const;
  void substep(const Spheres& s, std::size_t j, std::uint32_t particle, std::int64_t mdStep, std::int64_t* acc);
  void bookCloseImpulses(const Spheres& s);
  void applyImpulses(Spheres& s);
  [[noreturn]] void blowUp(const Spheres& s, std::uint32_t particle, std::size_t j, std::int64_t mdStep) const;

  Slot slot_;
  double dtc_, h_, g_, mSolvent_;
  int nmd_, inner_;
  double epsCC_;
  bool binds_;
  DoubleYukawa pair_;
  SolventRepulsion cs_;
  WallPotential wall_;
  SphereForces fast_;
  SphereReach reach_;
  double skinCap_ = 1.0, margin_ = 0.05, fastTravel2_ = 0.0, length_;
  const Spheres* listed_ = nullptr;
  std::vector<double> x0_, y0_, z0_;
  std::vector<double> fastX_, fastY_, fastZ_, slowX_, slowY_, slowZ_;
  /// Per sphere i, exact sums (ExactSum.h pairs): the slow force at [6 i, 6 i + 6),
  /// the impulse correction of the sub-cycling at [6 ns + 6 i, 6 ns + 6 i + 6).
  std::vector<std::int64_t> sums_;
  std::vector<std::vector<std::int64_t>> parts_;      ///< each thread's share of sums_, the same layout
  std::vector<std::vector<std::uint32_t>> subLists_;  ///< each thread's sub-cycled particles of this MD step
  SumReduction reduce_;
  NearSolvent3 near_;
  std::vector<int> k_;
  std::vector<std::uint32_t> subcycled_;
  int maxSubsteps_ = kMaxSubsteps, maxK_ = 1;
  std::int64_t violations_ = 0, intervals_ = 0, nearSum_ = 0, subParticles_ = 0;
};

}  // namespace clogsim
