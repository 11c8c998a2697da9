#include "colloids/SphereDynamics.h"

#include <omp.h>

#include <exception>

#include "colloids/NearSolvent.h"
#include "colloids/ReachBound.h"
#include "core/ExactSum.h"
#include "core/ParallelErrors.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace clogsim {
namespace {

/// |v|^2 above which a near solvent particle is taken as a numerical blow-up, (a0/t0)^2.
constexpr double kBlowUp2 = 1.0e4;
/// Substeps per repulsion length s/48 of travel, once sub-cycled.
constexpr double kSubstepsPerLength = 2.0;

}  // namespace

SphereDynamics::SphereDynamics(const Slot& slot, const SolventParams& solvent, const ColloidParams& colloids,
                               double bodyForce)
    : slot_(slot),
      dtc_(solvent.dt),
      h_(solvent.dt / colloids.mdSteps),
      g_(bodyForce),
      mSolvent_(solvent.mass),
      nmd_(colloids.mdSteps),
      inner_(colloids.pairSubsteps),
      epsCC_(colloids.epsCC),
      binds_((slot.wallsX() || slot.wallsZ()) && colloids.stickyWall()),
      pair_(pairPotential(colloids)),
      cs_(colloids.epsCS, colloids.sigmaCS),
      wall_(colloids.wall, 0.5 * colloids.diameter, colloids.epsCS, pair_),
      fast_(slot, pair_, wall_, colloids.externalForce),
      reach_(slot),
      length_(colloids.sigmaCS / 48.0) {
  const double t = skinCap_ - 0.5 * std::fabs(g_) * dtc_ * dtc_;
  fastTravel2_ = t > 0.0 ? t * t : 0.0;
}

void SphereDynamics::beginInterval(const Spheres& s) {
  double vmax = 0.0, mmin = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i) {
    vmax = std::max(vmax, std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]));
    mmin = std::min(mmin, s.mass[i]);
  }
  margin_ = s.size() ? std::max(0.05, dtc_ * (vmax + std::sqrt(4.0 * epsCC_ / mmin) + 0.5)) : 0.05;
  x0_ = s.x;
  y0_ = s.y;
  z0_ = s.z;
  listed_ = &s;
  reach_.build(s, cs_.reach() + margin_ + skinCap_);
}

bool SphereDynamics::isNearSlow(double x, double y, double z, double speed) const {
  const double travel = speed * dtc_ + 0.5 * std::fabs(g_) * dtc_ * dtc_;
  const double reach = cs_.reach() + margin_ + travel, r2 = reach * reach;
  const Spheres& s = *listed_;
  if (travel > skinCap_) {  // faster than the lists' skin: every sphere
    for (std::size_t i = 0; i < s.size(); ++i)
      if (slot_.distance2(x, y, z, s.x[i], s.y[i], s.z[i]) < r2) return true;
    return false;
  }
  bool close = false;
  reach_.forEach(s, x, y, z, [&](std::uint32_t, double, double, double, double d2) { close = close || d2 < r2; });
  return close;
}

void SphereDynamics::collectNear(const SolventParticles3& p, std::vector<std::uint8_t>& flags,
                                 std::vector<std::uint32_t>& index) const {
  const std::size_t n = p.size();
  flags.assign(n, 0);
  index.clear();
  if (!listed_ || listed_->size() == 0) return;
  // As the 2-D ColloidDynamics::markNear: a particle is a candidate if its
  // cell's distance bound says it may reach a listed sphere (ReachBound.h),
  // or it is faster than the lists' skin; the exact test decides.
  const float* nearest = reach_.nearestDistance();
  const double dt2 = dtc_ * dtc_, fast2 = fastTravel2_;
  const double off = reachbound::offset(cs_.reach(), margin_, g_, dtc_);
  const auto sn = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < sn; ++i) {
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    if (!reachbound::mayReach(nearest[reach_.cellOf(p.x[i], p.y[i], p.z[i])], off, v2 * dt2) && v2 * dt2 <= fast2)
      continue;
    flags[i] = static_cast<std::uint8_t>(isNearSlow(p.x[i], p.y[i], p.z[i], std::sqrt(v2)));
  }
  for (std::size_t i = 0; i < n; ++i)
    if (flags[i]) index.push_back(static_cast<std::uint32_t>(i));
}

void SphereDynamics::integrate(Spheres& s, SolventParticles3& p, const std::vector<std::uint32_t>& near,
                               std::int64_t mdStep) {
  NearSolvent3& q = near_;
  const std::size_t nn = near.size(), ns = s.size();
  for (auto* a : {&q.x, &q.y, &q.z, &q.vx, &q.vy, &q.vz, &q.fx, &q.fy, &q.fz, &q.rmin2, &q.phi}) a->resize(nn);
  for (std::size_t j = 0; j < nn; ++j) {
    const std::uint32_t i = near[j];
    q.x[j] = p.x[i], q.y[j] = p.y[i], q.z[j] = p.z[i];
    q.vx[j] = p.vx[i], q.vy[j] = p.vy[i], q.vz[j] = p.vz[i];
  }
  k_.assign(nn, 1);
  sums_.assign(12 * ns, 0);
  parts_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  for (auto& part : parts_) part.assign(12 * ns, 0);
  subLists_.resize(parts_.size());
  fast_.compute(s, fastX_, fastY_, fastZ_);
  computeSlowForces(s);
  reduceSums(ns, false);
  chooseSubsteps(s);
  const double hh = 0.5 * h_;
  for (int m = 0; m < nmd_; ++m) {
    const std::int64_t done = mdStep + m + 1;  // MD steps done at the end of this one
    kick(slowX_, slowY_, slowZ_, hh, s);
    innerSteps(s, done);
    advanceNear(s, near, mdStep + m);
    computeSlowForces(s);
    bookCloseImpulses(s);
    reduceSums(ns, true);
    applyImpulses(s);
    kick(slowX_, slowY_, slowZ_, hh, s);
    capture(s, done);
    const auto snn = static_cast<std::ptrdiff_t>(nn);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t j = 0; j < snn; ++j) kickNear(static_cast<std::size_t>(j), hh);
    for (const std::uint32_t j : subcycled_) {  // their last half-kick is half a substep, not h/2
      kickNear(j, 0.5 * h_ / k_[j] - hh);
      k_[j] = 1;
    }
    subcycled_.clear();
    if (m + 1 < nmd_) chooseSubsteps(s);
  }
  for (std::size_t i = 0; i < ns; ++i) {
    s.fx[i] = fastX_[i] + slowX_[i];
    s.fy[i] = fastY_[i] + slowY_[i];
    s.fz[i] = fastZ_[i] + slowZ_[i];
  }
  for (std::size_t j = 0; j < nn; ++j) {
    const std::uint32_t i = near[j];
    p.x[i] = q.x[j], p.y[i] = q.y[j], p.z[i] = q.z[j];
    p.vx[i] = q.vx[j], p.vy[i] = q.vy[j], p.vz[i] = q.vz[j];
  }
  checkMargin(s);
  ++intervals_;
  nearSum_ += static_cast<std::int64_t>(nn);
}

void SphereDynamics::kick(const std::vector<double>& fx, const std::vector<double>& fy, const std::vector<double>& fz,
                          double dt, Spheres& s) const {
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.state[i] != ColloidState::Free) continue;  // immobilised on a sticky wall
    const double a = dt / s.mass[i];
    s.vx[i] += a * fx[i];
    s.vy[i] += a * fy[i];
    s.vz[i] += a * fz[i];
  }
}

void SphereDynamics::innerSteps(Spheres& s, std::int64_t done) {
  // The spheres' own stiff forces, in pair_substeps velocity-Verlet steps of dt_MD / pair_substeps.
  const double hIn = h_ / inner_, hhIn = 0.5 * hIn;
  for (int q = 0; q < inner_; ++q) {
    kick(fastX_, fastY_, fastZ_, hhIn, s);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.state[i] != ColloidState::Free) continue;
      s.x[i] = slot_.keepInsideX(s.x[i] + hIn * s.vx[i]);
      s.y[i] = Box::wrap(s.y[i] + hIn * s.vy[i], slot_.ly());
      s.z[i] = slot_.keepInsideZ(s.z[i] + hIn * s.vz[i]);
    }
    fast_.compute(s, fastX_, fastY_, fastZ_);
    kick(fastX_, fastY_, fastZ_, hhIn, s);
    if (q + 1 < inner_) capture(s, done);
  }
}

void SphereDynamics::capture(Spheres& s, std::int64_t when) const {
  if (!binds_) return;
  const double touch = wall_.touchDistance();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.state[i] != ColloidState::Free) continue;
    const bool x = slot_.wallsX() && (s.x[i] < touch || slot_.lx() - s.x[i] < touch);
    const bool z = slot_.wallsZ() && (s.z[i] < touch || slot_.lz() - s.z[i] < touch);
    if (!x && !z) continue;
    s.state[i] = ColloidState::Wall;
    s.attachStep[i] = when;
    s.vx[i] = s.vy[i] = s.vz[i] = 0.0;
  }
}

template <class F>
void SphereDynamics::onThreads(std::size_t n, F&& f) {
  // Each thread's particles book into its own exact sums (parts_), which
  // reduceSums adds up: the same bits on any number of threads.
  const auto sn = static_cast<std::ptrdiff_t>(n);
  ParallelErrors errors;
#pragma omp parallel
  {
    std::int64_t* acc = parts_[static_cast<std::size_t>(omp_get_thread_num())].data();
#pragma omp for schedule(static)
    for (std::ptrdiff_t j = 0; j < sn; ++j) errors.run(j, [&] { f(static_cast<std::size_t>(j), acc); });
  }
  errors.rethrow();
}

void SphereDynamics::computeSlowForces(const Spheres& s) {
  for (auto& part : parts_) std::fill(part.begin(), part.begin() + static_cast<std::ptrdiff_t>(6 * s.size()), 0);
  const double rc2 = cs_.reach2();
  onThreads(near_.size(), [&](std::size_t j, std::int64_t* acc) { slowForcesOn(s, j, rc2, acc); });
}

void SphereDynamics::slowForcesOn(const Spheres& s, std::size_t j, double rc2, std::int64_t* acc) {
  NearSolvent3& q = near_;
  double fx = 0.0, fy = 0.0, fz = 0.0, rmin2 = 1e300, phi = 0.0;
  reach_.forEach(s, q.x[j], q.y[j], q.z[j], [&](std::uint32_t i, double dx, double dy, double dz, double r2) {
    rmin2 = std::min(rmin2, r2);
    if (r2 >= rc2) return;
    double e;
    const double f = cs_.forceOverR(r2, e);
    phi += e;
    fx += f * dx;
    fy += f * dy;
    fz += f * dz;
    addExact(acc + 6 * i, -(f * dx), -(f * dy), -(f * dz), i);
  });
  q.fx[j] = fx, q.fy[j] = fy, q.fz[j] = fz;
  q.rmin2[j] = rmin2;
  q.phi[j] = phi;
}

void SphereDynamics::addExact(std::int64_t* acc, double tx, double ty, double tz, std::uint32_t sphere) const {
  const std::uint32_t id = listed_->id[sphere];
  addExactTerm(acc, tx, id);
  addExactTerm(acc + 2, ty, id);
  addExactTerm(acc + 4, tz, id);
}

void SphereDynamics::reduceSums(std::size_t ns, bool impulses) {
  // The threads' sums, then the processes'; the threads' impulses start again from zero.
  const std::size_t n = (impulses ? 12 : 6) * ns;
  for (std::size_t k = 0; k < n; ++k) {
    std::int64_t t = 0;
    for (const auto& part : parts_) t += part[k];
    sums_[k] = t;
  }
  if (impulses)
    for (auto& part : parts_) std::fill(part.begin() + static_cast<std::ptrdiff_t>(6 * ns), part.end(), 0);
  if (reduce_) reduce_(sums_.data(), n);
  for (auto* a : {&slowX_, &slowY_, &slowZ_}) a->resize(ns);
  for (std::size_t i = 0; i < ns; ++i) {
    slowX_[i] = exact::value(&sums_[6 * i]);
    slowY_[i] = exact::value(&sums_[6 * i + 2]);
    slowZ_[i] = exact::value(&sums_[6 * i + 4]);
  }
}

void SphereDynamics::advanceNear(const Spheres& s, const std::vector<std::uint32_t>& near, std::int64_t mdStep) {
  // Half-kick and drift of velocity Verlet, or the k substeps of a sub-cycled particle.
  NearSolvent3& q = near_;
  onThreads(q.size(), [&](std::size_t j, std::int64_t* acc) {
    if (k_[j] > 1) {
      substep(s, j, near[j], mdStep, acc);
      return;
    }
    kickNear(j, 0.5 * h_);
    if (!(q.vx[j] * q.vx[j] + q.vy[j] * q.vy[j] + q.vz[j] * q.vz[j] < kBlowUp2)) blowUp(s, near[j], j, mdStep);
    slot_.stream(q.x[j], q.y[j], q.z[j], q.vx[j], q.vy[j], q.vz[j], h_, 0.0);
  });
}

void SphereDynamics::checkMargin(const Spheres& s) {
  for (std::size_t i = 0; i < s.size(); ++i)
    if (slot_.distance2(s.x[i], s.y[i], s.z[i], x0_[i], y0_[i], z0_[i]) > margin_ * margin_) ++violations_;
}

// ---- sub-cycling ---------------------------------------------------------------

void SphereDynamics::chooseSubsteps(const Spheres& s) {
  double vmax2 = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    vmax2 = std::max(vmax2, s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i]);
  const double vc = std::sqrt(vmax2), us = length_ / h_, slack = 0.5 * std::fabs(g_) * h_ * h_ + length_;
  const NearSolvent3& q = near_;
  for (auto& list : subLists_) list.clear();
  onThreads(q.size(), [&](std::size_t j, std::int64_t* acc) {
    // A bound first: (|v| + fastest sphere)^2 + 2 phi / m against (l / h)^2, and a distance gate.
    const double v = std::sqrt(q.vx[j] * q.vx[j] + q.vy[j] * q.vy[j] + q.vz[j] * q.vz[j]);
    const double gate = cs_.reach() + (v + vc) * h_ + slack;
    if ((v + vc) * (v + vc) + 2.0 * q.phi[j] / mSolvent_ <= us * us || q.rmin2[j] >= gate * gate) return;
    const int k = substepRule(s, j, gate * gate);
    if (k == 1) return;
    k_[j] = k;
    subLists_[static_cast<std::size_t>(omp_get_thread_num())].push_back(static_cast<std::uint32_t>(j));
    double f[3];
    bookImpulse(s, q.x[j], q.y[j], q.z[j], 0.5 * h_ - 0.5 * h_ / k, f, acc);
  });
  // In thread order, which is particle order (a static schedule): the order
  // matters for nothing but the counters.
  for (const auto& list : subLists_) {
    for (const std::uint32_t j : list) maxK_ = std::max(maxK_, k_[j]);
    subParticles_ += static_cast<std::int64_t>(list.size());
    subcycled_.insert(subcycled_.end(), list.begin(), list.end());
  }
}

int SphereDynamics::substepRule(const Spheres& s, std::size_t j, double gate2) const {
  const NearSolvent3& q = near_;
  double u2 = 0.0;
  reach_.forEach(s, q.x[j], q.y[j], q.z[j], [&](std::uint32_t i, double, double, double, double r2) {
    if (r2 >= gate2) return;
    const double rx = q.vx[j] - s.vx[i], ry = q.vy[j] - s.vy[i], rz = q.vz[j] - s.vz[i];
    u2 = std::max(u2, rx * rx + ry * ry + rz * rz);
  });
  const double travel = std::sqrt(u2 + 2.0 * q.phi[j] / mSolvent_) * h_;  // per MD step
  if (travel <= length_) return 1;
  const double want = std::ceil(kSubstepsPerLength * travel / length_);
  return want <= 1.0 ? 1 : (want >= maxSubsteps_ ? maxSubsteps_ : static_cast<int>(want));
}

void SphereDynamics::bookImpulse(const Spheres& s, double x, double y, double z, double w, double f[3],
                                 std::int64_t* acc) const {
  f[0] = f[1] = f[2] = 0.0;
  const double rc2 = cs_.reach2();
  std::int64_t* dp = acc + 6 * s.size();
  reach_.forEach(s, x, y, z, [&](std::uint32_t i, double dx, double dy, double dz, double r2) {
    if (r2 >= rc2) return;
    const double a = cs_.forceOverR(r2);
    f[0] += a * dx;
    f[1] += a * dy;
    f[2] += a * dz;
    addExact(dp + 6 * i, w * (a * dx), w * (a * dy), w * (a * dz), i);
  });
}

void SphereDynamics::substep(const Spheres& s, std::size_t j, std::uint32_t particle, std::int64_t mdStep,
                             std::int64_t* acc) {
  // k velocity-Verlet substeps of d = h/k: the first half-kick with the step
  // start's force, the interior kicks booked with opposite sign on the
  // spheres, the last half-kick given by the caller at the end positions.
  const int k = k_[j];
  const double d = h_ / k;
  NearSolvent3& q = near_;
  kickNear(j, 0.5 * d);
  for (int m = 1;; ++m) {
    if (!(q.vx[j] * q.vx[j] + q.vy[j] * q.vy[j] + q.vz[j] * q.vz[j] < kBlowUp2)) blowUp(s, particle, j, mdStep);
    slot_.stream(q.x[j], q.y[j], q.z[j], q.vx[j], q.vy[j], q.vz[j], d, 0.0);
    if (m == k) break;
    double f[3];
    bookImpulse(s, q.x[j], q.y[j], q.z[j], -d, f, acc);
    const double a = d / mSolvent_;
    q.vx[j] += a * f[0];
    q.vy[j] += a * f[1] + g_ * d;
    q.vz[j] += a * f[2];
  }
}

void SphereDynamics::bookCloseImpulses(const Spheres& s) {
  // The end positions' share of the correction.
  const NearSolvent3& q = near_;
  onThreads(subcycled_.size(), [&](std::size_t n, std::int64_t* acc) {
    const std::uint32_t j = subcycled_[n];
    double f[3];
    bookImpulse(s, q.x[j], q.y[j], q.z[j], 0.5 * h_ - 0.5 * h_ / k_[j], f, acc);
  });
}

void SphereDynamics::applyImpulses(Spheres& s) {
  // Every sphere receives its correction (summed over the threads and the
  // processes by reduceSums), even where this process sub-cycled nothing:
  // the others may have.
  const std::int64_t* dp = &sums_[6 * s.size()];
  for (std::size_t i = 0; i < s.size(); ++i, dp += 6) {
    if (s.state[i] != ColloidState::Free) continue;
    s.vx[i] += exact::value(dp) / s.mass[i];
    s.vy[i] += exact::value(dp + 2) / s.mass[i];
    s.vz[i] += exact::value(dp + 4) / s.mass[i];
  }
}

void SphereDynamics::blowUp(const Spheres& s, std::uint32_t particle, std::size_t j, std::int64_t mdStep) const {
  const NearSolvent3& q = near_;
  std::size_t nearest = 0;
  double best = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double d2 = slot_.distance2(q.x[j], q.y[j], q.z[j], s.x[i], s.y[i], s.z[i]);
    if (d2 < best) best = d2, nearest = i;
  }
  std::ostringstream os;
  os << "numerical blow-up at MD step " << mdStep << ": solvent particle " << particle << " at (" << q.x[j] << ", "
     << q.y[j] << ", " << q.z[j] << ") has speed "
     << std::sqrt(q.vx[j] * q.vx[j] + q.vy[j] * q.vy[j] + q.vz[j] * q.vz[j]) << " a0/t0";
  if (s.size() > 0)
    os << "; nearest sphere " << s.id[nearest] << " at distance " << std::sqrt(best) << ", state "
       << static_cast<int>(s.state[nearest]);
  os << ". The MD step is too long for the colloid-solvent repulsion here: raise colloids.md_steps";
  throw std::runtime_error(os.str());
}

double SphereDynamics::couplingEnergy(const Spheres& s, const SolventParticles3& p) const {
  double e = 0.0;
  for (std::size_t j = 0; j < p.size(); ++j)
    for (std::size_t i = 0; i < s.size(); ++i)
      e += cs_.energy(slot_.distance2(p.x[j], p.y[j], p.z[j], s.x[i], s.y[i], s.z[i]));
  return e;
}

}  // namespace clogsim
