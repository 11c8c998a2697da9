#include "colloids/ColloidDynamics.h"

#include <algorithm>
#include <cmath>

namespace clogsim {

ColloidDynamics::ColloidDynamics(const Channel& channel, const SolventParams& solvent, const ColloidParams& colloids,
                                 double bodyForce)
    : channel_(channel),
      dtc_(solvent.dt),
      h_(solvent.dt / colloids.mdSteps),
      g_(bodyForce),
      mSolvent_(solvent.mass),
      nmd_(colloids.mdSteps),
      inner_(colloids.pairSubsteps),
      epsCC_(colloids.epsCC),
      pair_(pairPotential(colloids)),
      cs_(colloids.epsCS, colloids.sigmaCS),
      wall_(colloids.wall, 0.5 * colloids.diameter, colloids.epsCS, pair_),
      binding_(channel, colloids.wall, wall_.touchDistance()),
      fast_(channel, pair_, wall_, colloids.externalForce),
      cells_(channel),
      reach_(cells_),
      // the sub-cycling's length scale: the repulsion's, s/48
      subcycling_(channel, cs_, h_, g_, solvent.mass, colloids.sigmaCS / 48.0, solvent.exactSums),
      exact_(solvent.exactSums) {
  const double t = skinCap_ - 0.5 * std::fabs(g_) * dtc_ * dtc_;
  fastTravel2_ = t > 0.0 ? t * t : 0.0;
}

void ColloidDynamics::beginInterval(const Colloids& c) {
  clock_.start();
  const std::size_t n = c.size();
  double vmax = 0.0, mmin = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    vmax = std::max(vmax, std::hypot(c.vx[i], c.vy[i]));
    mmin = std::min(mmin, c.mass[i]);
  }
  margin_ = n ? std::max(0.05, dtc_ * (vmax + std::sqrt(4.0 * epsCC_ / mmin) + 0.5)) : 0.05;
  x0_.assign(c.x.begin(), c.x.end());
  y0_.assign(c.y.begin(), c.y.end());
  listed_ = &c;
  reach_.build(c, cs_.reach() + margin_ + skinCap_);
  clock_.lap(kBookkeeping);
}

bool ColloidDynamics::isNearSlow(double x, double y, double speed) const {
  const double travel = speed * dtc_ + 0.5 * std::fabs(g_) * dtc_ * dtc_;
  const double reach = cs_.reach() + margin_ + travel;
  const double r2 = reach * reach;
  const Colloids& c = *listed_;
  if (travel > skinCap_) {  // faster than the skin of the lists: every colloid
    for (std::size_t i = 0; i < c.size(); ++i)
      if (channel_.distance2(x, y, c.x[i], c.y[i]) < r2) return true;
    return false;
  }
  bool close = false;
  reach_.forEach(c, x, y, [&](std::uint32_t, double, double, double d2) { close = close || d2 < r2; });
  return close;
}

void ColloidDynamics::integrate(Colloids& c, SolventParticles& p, const std::vector<std::uint32_t>& near,
                                std::int64_t mdStep) {
  clock_.start();
  near_.gather(p, near);
  subcycling_.beginInterval(near.size(), c.size());
  clock_.lap(kBookkeeping);
  fast_.compute(c, fastX_, fastY_);
  clock_.lap(kPairs);
  computeSlowForces(c);
  if (exact_) reduceSums(c.size(), false);
  subcycling_.choose(c, reach_, near_);
  clock_.lap(kNearSolvent);
  const double hh = 0.5 * h_;
  for (int s = 0; s < nmd_; ++s) {
    const std::int64_t done = mdStep + s + 1;  // MD steps done at the end of this one
    kickColloids(slowX_, slowY_, hh, c);
    clock_.lap(kBookkeeping);
    innerSteps(c, done);
    clock_.lap(kPairs);
    advanceNearSolvent(c, near, mdStep + s);
    computeSlowForces(c);
    // With exact sums always: another process may have sub-cycled, and the slow forces are reduced there.
    if (exact_ || subcycling_.any()) applyImpulseCorrections(c);
    clock_.lap(kNearSolvent);
    kickColloids(slowX_, slowY_, hh, c);
    binding_.captureAll(c, done);
    clock_.lap(kBookkeeping);
    halfKickNearSolvent();
    if (subcycling_.any()) subcycling_.finishStep(near_);
    if (s + 1 < nmd_) subcycling_.choose(c, reach_, near_);
    clock_.lap(kNearSolvent);
  }
  for (std::size_t i = 0; i < c.size(); ++i) {  // the total force, for output
    c.fx[i] = fastX_[i] + slowX_[i];
    c.fy[i] = fastY_[i] + slowY_[i];
  }
  near_.scatter(p, near);
  checkMargin(c);
  ++intervals_;
  nearSum_ += static_cast<std::int64_t>(near.size());
  clock_.lap(kBookkeeping);
}

void ColloidDynamics::kickColloids(const std::vector<double>& fx, const std::vector<double>& fy, double dt,
                                   Colloids& c) const {
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double a = dt / c.mass[i];
    switch (binding_.motion(c, i)) {
      case WallBinding::Motion::Free:
        c.vx[i] += a * fx[i];
        c.vy[i] += a * fy[i];
        break;
      case WallBinding::Motion::AlongWall: c.vy[i] += a * fy[i]; break;
      case WallBinding::Motion::Fixed: break;
    }
  }
}

void ColloidDynamics::innerSteps(Colloids& c, std::int64_t done) {
  // The colloids' own stiff forces, in pair_substeps velocity-Verlet steps of dt_MD / pair_substeps.
  const double hIn = h_ / inner_, hhIn = 0.5 * hIn;
  for (int q = 0; q < inner_; ++q) {
    kickColloids(fastX_, fastY_, hhIn, c);
    for (std::size_t i = 0; i < c.size(); ++i) {
      const WallBinding::Motion m = binding_.motion(c, i);
      if (m == WallBinding::Motion::Fixed) continue;
      if (m == WallBinding::Motion::Free) c.x[i] += hIn * c.vx[i];
      c.y[i] = Box::wrap(c.y[i] + hIn * c.vy[i], channel_.ly());
      if (m == WallBinding::Motion::Free) c.x[i] = channel_.keepInside(c.x[i]);
    }
    fast_.compute(c, fastX_, fastY_);
    kickColloids(fastX_, fastY_, hhIn, c);
    if (q + 1 < inner_) binding_.captureAll(c, done);
  }
}

void ColloidDynamics::advanceNearSolvent(const Colloids& c, const std::vector<std::uint32_t>& near,
                                         std::int64_t mdStep) {
  // Half-kick and drift of velocity Verlet, or the k substeps of a sub-cycled particle.
  const double hh = 0.5 * h_, invm = 1.0 / mSolvent_, gy = g_ * hh;
  NearSolvent& s = near_;
  for (std::size_t j = 0; j < s.size(); ++j) {
    if (subcycling_.substeps(j) > 1) {
      subcycling_.advance(c, reach_, s, j, near[j], mdStep);
      continue;
    }
    s.vx[j] += hh * invm * s.fx[j];
    s.vy[j] += hh * invm * s.fy[j] + gy;
    // A particle this fast has been driven into a colloid core: stop with the
    // facts instead of bouncing across the channel forever.
    if (!(s.vx[j] * s.vx[j] + s.vy[j] * s.vy[j] < kBlowUpSpeed2))
      reportBlowUp(channel_, c, near[j], s.x[j], s.y[j], s.vx[j], s.vy[j], mdStep);
    channel_.stream(s.x[j], s.y[j], s.vx[j], s.vy[j], h_, 0.0);
  }
}

void ColloidDynamics::applyImpulseCorrections(Colloids& c) {
  // The other end of the sub-cycled particles' impulse correction, at the new positions.
  subcycling_.closeImpulses(c, reach_, near_);
  if (exact_) reduceSums(c.size(), true);
  for (std::size_t i = 0; i < c.size(); ++i) {
    switch (binding_.motion(c, i)) {
      case WallBinding::Motion::Free:
        c.vx[i] += subcycling_.correctionX(i) / c.mass[i];
        c.vy[i] += subcycling_.correctionY(i) / c.mass[i];
        break;
      case WallBinding::Motion::AlongWall: c.vy[i] += subcycling_.correctionY(i) / c.mass[i]; break;
      case WallBinding::Motion::Fixed: break;
    }
  }
  subcycling_.clearCorrections();
}

void ColloidDynamics::halfKickNearSolvent() {
  const double hh = 0.5 * h_, invm = 1.0 / mSolvent_, gy = g_ * hh;
  NearSolvent& s = near_;
  for (std::size_t j = 0; j < s.size(); ++j) {
    s.vx[j] += hh * invm * s.fx[j];
    s.vy[j] += hh * invm * s.fy[j] + gy;
  }
}

template <bool Exact>
void ColloidDynamics::slowForces(const Colloids& c) {
  if constexpr (Exact) {
    slowExact_.assign(4 * c.size(), 0);
  } else {
    slowX_.assign(c.size(), 0.0);
    slowY_.assign(c.size(), 0.0);
  }
  const double rc2 = cs_.reach2();
  NearSolvent& s = near_;
  for (std::size_t j = 0; j < s.size(); ++j) {
    double fx = 0.0, fy = 0.0, rmin2 = 1e300, phi = 0.0;
    reach_.forEach(c, s.x[j], s.y[j], [&](std::uint32_t i, double dx, double dy, double r2) {
      rmin2 = std::min(rmin2, r2);
      if (r2 >= rc2) return;
      double en;
      const double f = cs_.forceOverR(r2, en);
      phi += en;
      fx += f * dx;
      fy += f * dy;
      if constexpr (Exact) {
        addExactTerm(&slowExact_[4 * i], -(f * dx), c.id[i]);
        addExactTerm(&slowExact_[4 * i + 2], -(f * dy), c.id[i]);
      } else {
        slowX_[i] -= f * dx;
        slowY_[i] -= f * dy;
      }
    });
    s.fx[j] = fx;
    s.fy[j] = fy;
    s.rmin2[j] = rmin2;
    s.phi[j] = phi;
  }
}

void ColloidDynamics::reduceSums(std::size_t n, bool corrections) {
  if (reduce_ && !corrections) reduce_(slowExact_.data(), slowExact_.size());
  if (reduce_ && corrections) {  // one reduction for both
    std::vector<std::int64_t>& dp = subcycling_.exactCorrections();
    reduced_.assign(slowExact_.begin(), slowExact_.end());
    reduced_.insert(reduced_.end(), dp.begin(), dp.end());
    reduce_(reduced_.data(), reduced_.size());
    std::copy(reduced_.begin(), reduced_.begin() + static_cast<std::ptrdiff_t>(slowExact_.size()), slowExact_.begin());
    std::copy(reduced_.begin() + static_cast<std::ptrdiff_t>(slowExact_.size()), reduced_.end(), dp.begin());
  }
  slowX_.resize(n);
  slowY_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    slowX_[i] = exact::value(&slowExact_[4 * i]);
    slowY_[i] = exact::value(&slowExact_[4 * i + 2]);
  }
}

void ColloidDynamics::checkMargin(const Colloids& c) {
  // The margin promised in beginInterval must have held.
  for (std::size_t i = 0; i < c.size(); ++i)
    if (channel_.distance2(c.x[i], c.y[i], x0_[i], y0_[i]) > margin_ * margin_) ++violations_;
}

double ColloidDynamics::couplingEnergy(const Colloids& c, const SolventParticles& p) const {
  double e = 0.0;
  for (std::size_t j = 0; j < p.size(); ++j)
    for (std::size_t i = 0; i < c.size(); ++i) e += cs_.energy(channel_.distance2(p.x[j], p.y[j], c.x[i], c.y[i]));
  return e;
}

}  // namespace clogsim
