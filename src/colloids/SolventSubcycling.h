#pragma once
// Sub-cycling of fast near solvent particles (the rule and its momentum
// bookkeeping; ColloidDynamics.h has the reasoning). At the start of every MD
// step each near particle gets a k from its collision energy per mass in the
// frame of the colloids it may meet this step:
//   w = sqrt(u^2 + 2 phi / m),   k = 1 if w h <= l, else ceil(2 w h / l) (at most 64),
// with l = s/48 the 48-24 wall's length scale and h = dt_MD. A particle with
// k > 1 takes k velocity-Verlet substeps of h/k against the colloids held at
// their positions after this step's drift. Its impulse from the pair forces
//   J = (h/2k)(f_0 + f_k) + (h/k) sum_m f_m
// differs from the -(h/2)(f_0 + f_k) that the colloids' half-kicks give back;
// the difference, booked here per colloid, is added to the colloid velocities
// with the end half-kick of the same MD step, so that colloid + solvent
// momentum is exact at every MD step.
//
// The common path stays cheap: a vectorised pre-filter marks as candidates
// only the particles whose bound (|v| + fastest colloid)^2 + 2 phi / m
// exceeds (l/h)^2 and that lie within the gate r_cs + U h + l + |g| h^2 / 2 of
// a colloid; only they get the exact rule.
//
// With exact sums (solvent.exact_sums, every MPI run) the corrections are
// added in the order-free fixed point of core/ExactSum.h, so that MPI ranks
// can add their shares (exactCorrections) and get the bits of one process.
#include <cstdint>
#include <vector>

#include "colloids/Colloids.h"
#include "colloids/NearSolvent.h"
#include "colloids/ReachList.h"
#include "colloids/SolventRepulsion.h"
#include "geometry/Channel.h"

namespace clogsim {

class SolventSubcycling {
 public:
  static constexpr int kMaxSubsteps = 64;
  /// Substeps per repulsion length s/48 of travel, once sub-cycled.
  static constexpr double kSubstepsPerLength = 2.0;

  /// h: the MD step dt_MD, t0; g: the body force on the solvent, a0/t0^2;
  /// mSolvent: m; lengthScale: l = s/48, a0.
  SolventSubcycling(const Channel& channel, const SolventRepulsion& cs, double h, double g, double mSolvent,
                    double lengthScale, bool exact);

  /// Cap on k; 1 switches sub-cycling off (for tests).
  void setMaxSubsteps(int k) { maxSubsteps_ = k < 1 ? 1 : k; }

  /// Start of an interval with `nearCount` near particles and `colloids` discs.
  void beginInterval(std::size_t nearCount, std::size_t colloids);
  /// Chooses k for every near particle for the coming MD step (velocities
  /// and forces of now), and books the first end of the impulse correction.
  void choose(const Colloids& c, const ReachList& reach, const NearSolvent& s);
  /// k of near particle j for the current MD step.
  int substeps(std::size_t j) const { return k_[j]; }
  bool any() const { return !fast_.empty(); }
  /// The sub-cycled MD step of near particle j (k > 1), up to its final
  /// half-kick; `particle` and `mdStep` name it in a blow-up report.
  void advance(const Colloids& c, const ReachList& reach, NearSolvent& s, std::size_t j, std::uint32_t particle,
               std::int64_t mdStep);
  /// The second end of the impulse correction, at the end positions (call
  /// after the slow forces there); then correction(i) holds colloid i's
  /// momentum correction for this MD step, m a0/t0.
  void closeImpulses(const Colloids& c, const ReachList& reach, const NearSolvent& s);
  double correctionX(std::size_t i) const { return exact_ ? exact::value(&dpExact_[4 * i]) : dpx_[i]; }
  double correctionY(std::size_t i) const { return exact_ ? exact::value(&dpExact_[4 * i + 2]) : dpy_[i]; }
  /// With exact sums: the corrections' integers, 4 per colloid (x, y as hi/lo pairs).
  std::vector<std::int64_t>& exactCorrections() { return dpExact_; }
  void clearCorrections();
  /// The last half-kick of a sub-cycled particle is half a substep, not h/2:
  /// corrects the plain half-kick just given, and resets every k to 1.
  void finishStep(NearSolvent& s);

  /// Sub-cycled particle-steps, the substeps they took, and the largest k.
  std::int64_t particleSteps() const { return particleSteps_; }
  std::int64_t totalSubsteps() const { return substeps_; }
  int largestK() const { return maxK_; }

 private:
  int exactRule(const Colloids& c, const ReachList& reach, double x, double y, double vx, double vy, double phi,
                double gate2) const;
  /// Force on a solvent particle at (x, y) from the listed colloids; books w
  /// times each pair's force on the particle into that colloid's correction.
  void bookImpulse(const Colloids& c, const ReachList& reach, double x, double y, double w, double& fx, double& fy) {
    if (exact_)
      bookImpulseInto<true>(c, reach, x, y, w, fx, fy);
    else
      bookImpulseInto<false>(c, reach, x, y, w, fx, fy);
  }
  template <bool Exact>
  void bookImpulseInto(const Colloids& c, const ReachList& reach, double x, double y, double w, double& fx,
                       double& fy);
  double subHalf(int k) const { return 0.5 * (h_ / k); }

  Channel channel_;
  SolventRepulsion cs_;
  double h_, g_, mSolvent_, length_, gateSlack_;
  int maxSubsteps_ = kMaxSubsteps, maxK_ = 1;
  std::vector<int> k_;
  std::vector<std::uint8_t> candidate_;
  std::vector<std::uint32_t> fast_;  // near particles with k > 1 this step
  bool exact_;
  std::vector<double> dpx_, dpy_;
  std::vector<std::int64_t> dpExact_;
  std::int64_t particleSteps_ = 0, substeps_ = 0;
};

}  // namespace clogsim
