#include "colloids/SolventSubcycling.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace clogsim {

SolventSubcycling::SolventSubcycling(const Channel& channel, const SolventRepulsion& cs, double h, double g,
                                     double mSolvent, double lengthScale, bool exact)
    : channel_(channel), cs_(cs), h_(h), g_(g), mSolvent_(mSolvent), length_(lengthScale), exact_(exact) {
  gateSlack_ = 0.5 * std::fabs(g_) * h_ * h_ + length_;
}

void SolventSubcycling::beginInterval(std::size_t nearCount, std::size_t colloids) {
  k_.assign(nearCount, 1);
  candidate_.resize(nearCount);
  dpx_.assign(colloids, 0.0);
  dpy_.assign(colloids, 0.0);
  dpExact_.assign(exact_ ? 4 * colloids : 0, 0);
  fast_.clear();
}

void SolventSubcycling::choose(const Colloids& c, const ReachList& reach, const NearSolvent& s) {
  const std::size_t n = c.size(), ns = s.size();
  const double h = h_, hh = 0.5 * h_;
  double vmax2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) vmax2 = std::max(vmax2, c.vx[i] * c.vx[i] + c.vy[i] * c.vy[i]);
  const double vColloid = std::sqrt(vmax2);
  const double rc = cs_.reach(), us = length_ / h, us2 = us * us;
  {
    // Pre-filter, vectorised (the common path). Local copies: a byte store may
    // alias anything reached through this. No square root (it would stop the
    // vectorisation): |v| <= (v^2 / u_s + u_s) / 2, so
    // U^2 <= v^2 (1 + vc / u_s) + vc u_s + vc^2, both tight where |v| ~ u_s.
    const double *vx = s.vx.data(), *vy = s.vy.data(), *ph = s.phi.data(), *r2 = s.rmin2.data();
    std::uint8_t* cand = candidate_.data();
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
      std::memcpy(&word, candidate_.data() + j, 8);
      if (word == 0) {
        j += 7;
        continue;
      }
    }
    if (!candidate_[j]) continue;
    const double gate = rc + (std::sqrt(s.vx[j] * s.vx[j] + s.vy[j] * s.vy[j]) + vColloid) * h + gateSlack_;
    const int k = exactRule(c, reach, s.x[j], s.y[j], s.vx[j], s.vy[j], s.phi[j], gate * gate);
    if (k == 1) continue;
    k_[j] = k;
    fast_.push_back(static_cast<std::uint32_t>(j));
    double fx, fy;
    bookImpulse(c, reach, s.x[j], s.y[j], hh - subHalf(k), fx, fy);
    particleSteps_ += 1;
    substeps_ += k;
    maxK_ = std::max(maxK_, k);
  }
}

int SolventSubcycling::exactRule(const Colloids& c, const ReachList& reach, double x, double y, double vx, double vy,
                                 double phi, double gate2) const {
  // The largest speed relative to a colloid within the gate, and phi: the
  // collision energy per unit mass in that colloid's frame.
  double u2 = 0.0;
  reach.forEach(c, x, y, [&](std::uint32_t i, double, double, double r2) {
    if (r2 >= gate2) return;
    const double rvx = vx - c.vx[i], rvy = vy - c.vy[i];
    u2 = std::max(u2, rvx * rvx + rvy * rvy);
  });
  const double travel = std::sqrt(u2 + 2.0 * phi / mSolvent_) * h_;  // per MD step
  if (travel <= length_) return 1;
  const double want = std::ceil(kSubstepsPerLength * travel / length_);
  return want <= 1.0 ? 1 : (want >= maxSubsteps_ ? maxSubsteps_ : static_cast<int>(want));
}

template <bool Exact>
void SolventSubcycling::bookImpulseInto(const Colloids& c, const ReachList& reach, double x, double y, double w,
                                        double& fx, double& fy) {
  fx = fy = 0.0;
  const double rc2 = cs_.reach2();
  reach.forEach(c, x, y, [&](std::uint32_t i, double dx, double dy, double r2) {
    if (r2 >= rc2) return;
    const double f = cs_.forceOverR(r2);
    fx += f * dx;
    fy += f * dy;
    if constexpr (Exact) {
      addExactTerm(&dpExact_[4 * i], w * (f * dx), c.id[i]);
      addExactTerm(&dpExact_[4 * i + 2], w * (f * dy), c.id[i]);
    } else {
      dpx_[i] += w * (f * dx);
      dpy_[i] += w * (f * dy);
    }
  });
}

void SolventSubcycling::advance(const Colloids& c, const ReachList& reach, NearSolvent& s, std::size_t j,
                                std::uint32_t particle, std::int64_t mdStep) {
  // k velocity-Verlet substeps of d = h/k. The first half-kick uses the force
  // of the step start (s.fx), the last one (done by the caller after the slow
  // forces) the force at the end; the interior kicks are booked, with
  // opposite sign, on the colloids.
  const int k = k_[j];
  const double d = h_ / k, dh = 0.5 * d, invm = 1.0 / mSolvent_;
  double& x = s.x[j];
  double& y = s.y[j];
  double& vx = s.vx[j];
  double& vy = s.vy[j];
  vx += dh * invm * s.fx[j];
  vy += dh * invm * s.fy[j] + g_ * dh;
  for (int m = 1;; ++m) {
    if (!(vx * vx + vy * vy < kBlowUpSpeed2)) reportBlowUp(channel_, c, particle, x, y, vx, vy, mdStep);
    channel_.stream(x, y, vx, vy, d, 0.0);
    if (m == k) break;
    double fx, fy;
    bookImpulse(c, reach, x, y, -d, fx, fy);
    vx += d * invm * fx;
    vy += d * invm * fy + g_ * d;
  }
}

void SolventSubcycling::closeImpulses(const Colloids& c, const ReachList& reach, const NearSolvent& s) {
  const double hh = 0.5 * h_;
  for (const std::uint32_t j : fast_) {
    double fx, fy;
    bookImpulse(c, reach, s.x[j], s.y[j], hh - subHalf(k_[j]), fx, fy);
  }
}

void SolventSubcycling::clearCorrections() {
  std::fill(dpx_.begin(), dpx_.end(), 0.0);
  std::fill(dpy_.begin(), dpy_.end(), 0.0);
  std::fill(dpExact_.begin(), dpExact_.end(), 0);
}

void SolventSubcycling::finishStep(NearSolvent& s) {
  const double hh = 0.5 * h_, invm = 1.0 / mSolvent_;
  for (const std::uint32_t j : fast_) {
    const double w = subHalf(k_[j]) - hh;
    s.vx[j] += w * invm * s.fx[j];
    s.vy[j] += w * invm * s.fy[j] + g_ * w;
    k_[j] = 1;
  }
  fast_.clear();
}

}  // namespace clogsim
