#include "colloids/ColloidDynamics.h"

#include <sstream>
#include <cstring>

#include <algorithm>
#include <cmath>

#include "solvent/Streaming.h"

namespace clogsim {

ColloidDynamics::ColloidDynamics(const Config& config)
    : box_(config.box),
      lx_(config.box.lx),
      ly_(config.box.ly),
      walls_(config.box.walls()),
      dtc_(config.solvent.dt),
      h_(config.solvent.dt / config.colloids.mdSteps),
      g_(config.solvent.bodyForce),
      mSolvent_(config.solvent.mass),
      nmd_(config.colloids.mdSteps),
      inner_(config.colloids.pairSubsteps),
      epsCC_(config.colloids.epsCC),
      pair_(config.makePairPotential()),
      cs_(config.colloids.epsCS, config.colloids.sigmaCS),
      wall_(config.colloids.wall, 0.5 * config.colloids.diameter, config.colloids.epsCS, pair_) {
  sliding_ = walls_ && config.colloids.wall == WallMode::StickySliding;
  externalForce_ = config.colloids.externalForce;
  subLength_ = config.colloids.sigmaCS / 48.0;  // sub-cycling: the repulsion's length scale
  gateSlack_ = 0.5 * std::fabs(g_) * h_ * h_ + subLength_;
  const double t = skinCap_ - 0.5 * std::fabs(g_) * dtc_ * dtc_;
  fastTravel2_ = t > 0.0 ? t * t : 0.0;
  cellStart_.assign(static_cast<std::size_t>(lx_) * ly_ + 1, 0);
  const double cut = pair_.cutoff();
  ccx_ = std::max(1, static_cast<int>(lx_ / cut));
  ccy_ = std::max(1, static_cast<int>(ly_ / cut));
  brute_ = ccy_ < 3 || (!walls_ && ccx_ < 3);
}

void ColloidDynamics::beginInterval(const Colloids& c) {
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
  // Reach lists: counting pass, then fill (entries in colloid order).
  const double R = cs_.reach() + margin_ + skinCap_;
  const std::size_t ncell = static_cast<std::size_t>(lx_) * ly_;
  std::fill(cellStart_.begin(), cellStart_.end(), 0u);
  auto forCells = [&](std::size_t i, auto&& f) {
    const int x0 = static_cast<int>(std::floor(c.x[i] - R)), x1 = static_cast<int>(std::floor(c.x[i] + R));
    const int y0 = static_cast<int>(std::floor(c.y[i] - R)), y1 = static_cast<int>(std::floor(c.y[i] + R));
    for (int ix = x0; ix <= x1; ++ix) {
      int cx = ix;
      if (walls_) {
        if (cx < 0 || cx >= lx_) continue;
      } else {
        cx = ((cx % lx_) + lx_) % lx_;
      }
      // distance from the centre to the cell's x range
      const double ddx = std::max({0.0, ix - c.x[i], c.x[i] - (ix + 1)});
      for (int iy = y0; iy <= y1; ++iy) {
        const double ddy = std::max({0.0, iy - c.y[i], c.y[i] - (iy + 1)});
        if (ddx * ddx + ddy * ddy > R * R) continue;
        const int cy = ((iy % ly_) + ly_) % ly_;
        f(static_cast<std::size_t>(cy) * static_cast<std::size_t>(lx_) + static_cast<std::size_t>(cx));
      }
    }
  };
  for (std::size_t i = 0; i < n; ++i) forCells(i, [&](std::size_t k) { ++cellStart_[k + 1]; });
  for (std::size_t k = 0; k < ncell; ++k) cellStart_[k + 1] += cellStart_[k];
  entries_.resize(cellStart_[ncell]);
  cellFill_.assign(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    forCells(i, [&](std::size_t k) { entries_[cellFill_[k]++] = static_cast<std::uint32_t>(i); });
}

bool ColloidDynamics::isNearSlow(double x, double y, double speed) const {
  const double travel = speed * dtc_ + 0.5 * std::fabs(g_) * dtc_ * dtc_;
  const double reach = cs_.reach() + margin_ + travel;
  const double r2 = reach * reach;
  const Colloids& c = *listed_;
  auto close = [&](std::size_t i) {
    double dx, dy;
    separation(x, y, c.x[i], c.y[i], dx, dy);
    return dx * dx + dy * dy < r2;
  };
  if (travel > skinCap_) {
    for (std::size_t i = 0; i < c.size(); ++i)
      if (close(i)) return true;
    return false;
  }
  const std::size_t k = cellIndex(x, y);
  for (std::uint32_t e = cellStart_[k]; e < cellStart_[k + 1]; ++e)
    if (close(entries_[e])) return true;
  return false;
}

void ColloidDynamics::colloidPairForces(const Colloids& c) {
  const std::size_t n = c.size();
  auto pairForce = [&](std::size_t i, std::size_t j) {
    double dx, dy;
    separation(c.x[i], c.y[i], c.x[j], c.y[j], dx, dy);
    const double f = pair_.forceOverR(dx * dx + dy * dy);
    fastX_[i] += f * dx;
    fastY_[i] += f * dy;
  };
  if (brute_) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) pairForce(i, j);
    return;
  }
  // Linked cells of side >= the cut-off; every pair is visited from both
  // ends, each end adding its own force (f_ji = -f_ij exactly).
  const double wx = static_cast<double>(lx_) / ccx_, wy = static_cast<double>(ly_) / ccy_;
  head_.assign(static_cast<std::size_t>(ccx_) * ccy_, -1);
  next_.resize(n);
  auto cellOf = [&](std::size_t i, int& cx, int& cy) {
    cx = std::clamp(static_cast<int>(c.x[i] / wx), 0, ccx_ - 1);
    cy = std::clamp(static_cast<int>(c.y[i] / wy), 0, ccy_ - 1);
  };
  for (std::size_t i = n; i-- > 0;) {  // reverse: lists come out in index order
    int cx, cy;
    cellOf(i, cx, cy);
    const std::size_t k = static_cast<std::size_t>(cy) * ccx_ + cx;
    next_[i] = head_[k];
    head_[k] = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < n; ++i) {
    int cx, cy;
    cellOf(i, cx, cy);
    for (int ddy = -1; ddy <= 1; ++ddy) {
      const int ny = (cy + ddy + ccy_) % ccy_;
      for (int ddx = -1; ddx <= 1; ++ddx) {
        int nx = cx + ddx;
        if (walls_ || ccx_ < 3) {
          if (nx < 0 || nx >= ccx_) continue;
        } else {
          nx = (nx + ccx_) % ccx_;
        }
        for (int j = head_[static_cast<std::size_t>(ny) * ccx_ + nx]; j >= 0; j = next_[j])
          if (static_cast<std::size_t>(j) != i) pairForce(i, static_cast<std::size_t>(j));
      }
    }
  }
}

void ColloidDynamics::computeFastForces(const Colloids& c) {
  const std::size_t n = c.size();
  fastX_.assign(n, 0.0);
  fastY_.assign(n, 0.0);
  colloidPairForces(c);
  if (externalForce_ != 0.0)
    for (std::size_t i = 0; i < n; ++i) fastY_[i] += externalForce_;
  if (walls_) {
    const double reach = wall_.reach();
    for (std::size_t i = 0; i < n; ++i) {
      const double h0 = c.x[i], h1 = lx_ - c.x[i];
      if (h0 < reach) fastX_[i] += wall_.force(h0);
      if (h1 < reach) fastX_[i] -= wall_.force(h1);
    }
  }
}

void ColloidDynamics::computeSlowForces(const Colloids& c) {
  slowX_.assign(c.size(), 0.0);
  slowY_.assign(c.size(), 0.0);
  const std::size_t ns = sx_.size();
  const double rc2 = cs_.reach2();
  for (std::size_t j = 0; j < ns; ++j) {
    double fx = 0.0, fy = 0.0, rmin2 = 1e300, phi = 0.0;
    forListedColloids(c, sx_[j], sy_[j], [&](std::uint32_t i, double dx, double dy, double r2) {
      rmin2 = std::min(rmin2, r2);
      if (r2 >= rc2) return;
      double en;
      const double f = cs_.forceOverR(r2, en);
      phi += en;
      fx += f * dx;
      fy += f * dy;
      slowX_[i] -= f * dx;
      slowY_[i] -= f * dy;
    });
    sfx_[j] = fx;
    sfy_[j] = fy;
    srmin2_[j] = rmin2;
    sphi_[j] = phi;
  }
}

void ColloidDynamics::pairImpulse(const Colloids& c, double x, double y, double w, double& fx, double& fy) {
  fx = fy = 0.0;
  const double rc2 = cs_.reach2();
  forListedColloids(c, x, y, [&](std::uint32_t i, double dx, double dy, double r2) {
    if (r2 >= rc2) return;
    const double f = cs_.forceOverR(r2);
    fx += f * dx;
    fy += f * dy;
    dpx_[i] += w * (f * dx);
    dpy_[i] += w * (f * dy);
  });
}

int ColloidDynamics::substepsFor(const Colloids& c, double x, double y, double vx, double vy, double phi,
                                 double gate2) const {
  // Collision energy per unit mass in the frame of the colloids it may meet this
  // step (those within the gate): the largest relative speed u, and phi.
  double u2 = 0.0;
  forListedColloids(c, x, y, [&](std::uint32_t i, double, double, double r2) {
    if (r2 >= gate2) return;
    const double rvx = vx - c.vx[i], rvy = vy - c.vy[i];
    u2 = std::max(u2, rvx * rvx + rvy * rvy);
  });
  const double travel = std::sqrt(u2 + 2.0 * phi / mSolvent_) * h_;  // per MD step
  if (travel <= subLength_) return 1;
  const double want = std::ceil(kSubstepsPerLength * travel / subLength_);
  return want <= 1.0 ? 1 : (want >= maxSubsteps_ ? maxSubsteps_ : static_cast<int>(want));
}

void ColloidDynamics::blowUp(const Colloids& c, std::uint32_t particle, double x, double y, double vx, double vy,
                             std::int64_t mdStep) const {
  std::size_t nearest = 0;
  double best = 1e300;
  for (std::size_t i = 0; i < c.size(); ++i) {
    double dx, dy;
    separation(x, y, c.x[i], c.y[i], dx, dy);
    if (dx * dx + dy * dy < best) {
      best = dx * dx + dy * dy;
      nearest = i;
    }
  }
  std::ostringstream os;
  os << "numerical blow-up at MD step " << mdStep << ": solvent particle " << particle << " at (" << x << ", " << y
     << ") has speed " << std::sqrt(vx * vx + vy * vy) << " a0/t0";
  if (c.size() > 0)
    os << "; nearest colloid " << c.id[nearest] << " at (" << c.x[nearest] << ", " << c.y[nearest] << "), distance "
       << std::sqrt(best) << ", state " << static_cast<int>(c.state[nearest]);
  os << ". The MD step is too long for the colloid-solvent repulsion here: raise colloids.md_steps";
  throw std::runtime_error(os.str());
}

void ColloidDynamics::integrate(Colloids& c, SolventParticles& p, const std::vector<std::uint32_t>& near,
                                std::int64_t mdStep) {
  const std::size_t n = c.size(), ns = near.size();
  sx_.resize(ns);
  sy_.resize(ns);
  svx_.resize(ns);
  svy_.resize(ns);
  sfx_.resize(ns);
  sfy_.resize(ns);
  srmin2_.resize(ns);
  sphi_.resize(ns);
  cand_.resize(ns);
  ksub_.assign(ns, 1);
  dpx_.assign(n, 0.0);
  dpy_.assign(n, 0.0);
  fast_.clear();
  for (std::size_t j = 0; j < ns; ++j) {
    const std::uint32_t i = near[j];
    sx_[j] = p.x[i];
    sy_[j] = p.y[i];
    svx_[j] = p.vx[i];
    svy_[j] = p.vy[i];
  }
  const double h = h_, hh = 0.5 * h_, invm = 1.0 / mSolvent_, gy = g_ * hh;
  const StreamParams drift{h, 0.0};
  const double lx = lx_, ly = ly_;
  const bool sticky = walls_ && (wall_.mode() == WallMode::Sticky || sliding_);
  const double touch = wall_.touchDistance();
  const double hIn = h_ / inner_, hhIn = 0.5 * hIn;
  // Sticky capture: a free disc within the touch distance of a wall is bound
  // for good. The wall takes its normal momentum; on the sliding reading it
  // keeps its velocity along the wall.
  auto capture = [&](std::size_t i, std::int64_t when) {
    if (sticky && c.state[i] == ColloidState::Free && (c.x[i] < touch || lx - c.x[i] < touch)) {
      c.state[i] = ColloidState::Wall;
      c.attachStep[i] = when;
      c.vx[i] = 0.0;
      if (!sliding_) c.vy[i] = 0.0;
    }
  };
  // A bound disc on the sliding reading moves along y only: the wall takes the x components.
  auto kick = [&](const std::vector<double>& fx, const std::vector<double>& fy, double dt) {
    for (std::size_t i = 0; i < n; ++i) {
      const double a = dt / c.mass[i];
      if (c.state[i] == ColloidState::Free) {
        c.vx[i] += a * fx[i];
        c.vy[i] += a * fy[i];
      } else if (sliding_) {
        c.vy[i] += a * fy[i];
      }
    }
  };
  // Half a substep of a particle sub-cycled k times (the same expression everywhere).
  auto subHalf = [&](int k) { return 0.5 * (h / k); };
  // Sub-cycling of the coming MD step, from the velocities and forces now (see the
  // header). Pre-filter, in a loop the compiler vectorises (the common path): with
  // U = |v| + (fastest colloid), a particle with U^2 + 2 phi / m <= u_s^2
  // (u_s = l / h) or farther than r_c + U h + slack from every colloid has
  // w h <= l, k = 1. Then the exact rule for the few candidates, and the first end
  // of their impulse correction (f_0 at the positions the next step starts from).
  double vColloid = 0.0;
  auto colloidSpeeds = [&] {
    double v2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) v2 = std::max(v2, c.vx[i] * c.vx[i] + c.vy[i] * c.vy[i]);
    vColloid = std::sqrt(v2);
  };
  const double rc = cs_.reach(), us = subLength_ / h, us2 = us * us;
  auto gateOf = [&](double U) { return rc + U * h + gateSlack_; };
  auto flagAll = [&] {
    {
      // local copies: a byte store may alias anything reached through this
      const double *vx = svx_.data(), *vy = svy_.data(), *ph = sphi_.data(), *r2 = srmin2_.data();
      std::uint8_t* cand = cand_.data();
      // No square root (it would stop the vectorisation): |v| <= (v^2 / u_s + u_s) / 2,
      // so U^2 <= v^2 (1 + vc / u_s) + vc u_s + vc^2, both tight where |v| ~ u_s.
      const double vc = vColloid, a = rc + gateSlack_ + h * (vc + 0.5 * us), b = 0.5 * h / us;
      const double q = 1.0 + vc / us, q0 = vc * us + vc * vc, twoOverM = 2.0 / mSolvent_, u2 = us2;
      const std::size_t count = ns;
      for (std::size_t j = 0; j < count; ++j) {
        const double v2 = vx[j] * vx[j] + vy[j] * vy[j];
        const double gate = a + b * v2;
        cand[j] = static_cast<std::uint8_t>((q * v2 + q0 + twoOverM * ph[j] > u2) & (r2[j] < gate * gate));
      }
    }
    for (std::size_t j = 0; j < ns; ++j) {
      if ((j & 7) == 0 && j + 8 <= ns) {  // skip 8 non-candidates at a time
        std::uint64_t word;
        std::memcpy(&word, cand_.data() + j, 8);
        if (word == 0) {
          j += 7;
          continue;
        }
      }
      if (!cand_[j]) continue;
      const double gate = gateOf(std::sqrt(svx_[j] * svx_[j] + svy_[j] * svy_[j]) + vColloid);
      const int k = substepsFor(c, sx_[j], sy_[j], svx_[j], svy_[j], sphi_[j], gate * gate);
      if (k == 1) continue;
      ksub_[j] = k;
      fast_.push_back(static_cast<std::uint32_t>(j));
      double fx, fy;
      pairImpulse(c, sx_[j], sy_[j], hh - subHalf(k), fx, fy);
      subParticleSteps_ += 1;
      subSteps_ += k;
      maxK_ = std::max(maxK_, k);
    }
  };
  computeFastForces(c);
  computeSlowForces(c);
  colloidSpeeds();
  flagAll();
  for (int s = 0; s < nmd_; ++s) {
    kick(slowX_, slowY_, hh);
    for (int q = 0; q < inner_; ++q) {  // the colloids' own stiff forces, in steps of dt_MD / pair_substeps
      kick(fastX_, fastY_, hhIn);
      for (std::size_t i = 0; i < n; ++i) {
        if (c.state[i] != ColloidState::Free) {
          if (sliding_) c.y[i] = Box::wrap(c.y[i] + hIn * c.vy[i], ly);
          continue;
        }
        c.x[i] += hIn * c.vx[i];
        c.y[i] = Box::wrap(c.y[i] + hIn * c.vy[i], ly);
        c.x[i] = walls_ ? std::clamp(c.x[i], 1e-9, lx - 1e-9) : Box::wrap(c.x[i], lx);
      }
      computeFastForces(c);
      kick(fastX_, fastY_, hhIn);
      if (q + 1 < inner_)
        for (std::size_t i = 0; i < n; ++i) capture(i, mdStep + s + 1);
    }
    for (std::size_t j = 0; j < ns; ++j) {
      if (ksub_[j] > 1) {
        substep(c, j, near[j], mdStep + s);
        continue;
      }
      svx_[j] += hh * invm * sfx_[j];
      svy_[j] += hh * invm * sfy_[j] + gy;
      // A particle this fast has been driven into a colloid core: stop with the facts
      // instead of bouncing across the channel forever.
      if (!(svx_[j] * svx_[j] + svy_[j] * svy_[j] < kBlowUpSpeed2)) blowUp(c, near[j], sx_[j], sy_[j], svx_[j], svy_[j], mdStep + s);
      streamParticle(sx_[j], sy_[j], svx_[j], svy_[j], box_, drift);
    }
    computeSlowForces(c);
    const bool anyFast = !fast_.empty();
    if (anyFast) {
      // The other end of the sub-cycled particles' impulse correction, at the new positions.
      for (const std::uint32_t j : fast_) {
        double fx, fy;
        pairImpulse(c, sx_[j], sy_[j], hh - subHalf(ksub_[j]), fx, fy);
      }
      for (std::size_t i = 0; i < n; ++i) {
        if (c.state[i] == ColloidState::Free) {
          c.vx[i] += dpx_[i] / c.mass[i];
          c.vy[i] += dpy_[i] / c.mass[i];
        } else if (sliding_) {
          c.vy[i] += dpy_[i] / c.mass[i];
        }
        dpx_[i] = dpy_[i] = 0.0;
      }
    }
    kick(slowX_, slowY_, hh);
    for (std::size_t i = 0; i < n; ++i) capture(i, mdStep + s + 1);
    for (std::size_t j = 0; j < ns; ++j) {
      svx_[j] += hh * invm * sfx_[j];
      svy_[j] += hh * invm * sfy_[j] + gy;
    }
    if (anyFast) {
      // A sub-cycled particle's last half-kick is half a substep, not h/2.
      for (const std::uint32_t j : fast_) {
        const double w = subHalf(ksub_[j]) - hh;
        svx_[j] += w * invm * sfx_[j];
        svy_[j] += w * invm * sfy_[j] + g_ * w;
        ksub_[j] = 1;
      }
      fast_.clear();
    }
    if (s + 1 < nmd_) {
      colloidSpeeds();
      flagAll();
    }
  }
  for (std::size_t i = 0; i < n; ++i) {  // the total force, for output
    c.fx[i] = fastX_[i] + slowX_[i];
    c.fy[i] = fastY_[i] + slowY_[i];
  }
  for (std::size_t j = 0; j < ns; ++j) {
    const std::uint32_t i = near[j];
    p.x[i] = sx_[j];
    p.y[i] = sy_[j];
    p.vx[i] = svx_[j];
    p.vy[i] = svy_[j];
  }
  // The margin promised in beginInterval must have held.
  for (std::size_t i = 0; i < n; ++i) {
    double dx, dy;
    separation(c.x[i], c.y[i], x0_[i], y0_[i], dx, dy);
    if (dx * dx + dy * dy > margin_ * margin_) ++violations_;
  }
  ++intervals_;
  nearSum_ += static_cast<std::int64_t>(ns);
}

void ColloidDynamics::substep(const Colloids& c, std::size_t j, std::uint32_t particle, std::int64_t mdStep) {
  // k velocity-Verlet substeps of d = h/k against the colloids held at their
  // new positions. The first half-kick uses the force of the step start
  // (sfx_), the last one (done by integrate after computeSlowForces) the force at
  // the end; the interior kicks are booked, with opposite sign, on the colloids.
  const int k = ksub_[j];
  const double d = h_ / k, dh = 0.5 * d, invm = 1.0 / mSolvent_;
  const StreamParams drift{d, 0.0};
  double& x = sx_[j];
  double& y = sy_[j];
  double& vx = svx_[j];
  double& vy = svy_[j];
  vx += dh * invm * sfx_[j];
  vy += dh * invm * sfy_[j] + g_ * dh;
  for (int m = 1;; ++m) {
    if (!(vx * vx + vy * vy < kBlowUpSpeed2)) blowUp(c, particle, x, y, vx, vy, mdStep);
    streamParticle(x, y, vx, vy, box_, drift);
    if (m == k) break;
    double fx, fy;
    pairImpulse(c, x, y, -d, fx, fy);
    vx += d * invm * fx;
    vy += d * invm * fy + g_ * d;
  }
}

double ColloidDynamics::colloidEnergy(const Colloids& c) const {
  double e = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    for (std::size_t j = i + 1; j < c.size(); ++j) {
      double dx, dy;
      separation(c.x[i], c.y[i], c.x[j], c.y[j], dx, dy);
      e += pair_.energy(std::sqrt(dx * dx + dy * dy));
    }
    if (walls_) e += wall_.energy(c.x[i]) + wall_.energy(lx_ - c.x[i]);
  }
  return e;
}

double ColloidDynamics::couplingEnergy(const Colloids& c, const SolventParticles& p) const {
  double e = 0.0;
  for (std::size_t j = 0; j < p.size(); ++j)
    for (std::size_t i = 0; i < c.size(); ++i) {
      double dx, dy;
      separation(p.x[j], p.y[j], c.x[i], c.y[i], dx, dy);
      e += cs_.energy(dx * dx + dy * dy);
    }
  return e;
}

}  // namespace clogsim
