#include "colloids/SphereForces.h"

#include <algorithm>
#include <cmath>

namespace clogsim {
namespace {
/// Spheres from which the pair forces split over the threads (below, a team costs more than it saves).
constexpr std::ptrdiff_t kThreadedFrom = 512;
}  // namespace

SphereForces::SphereForces(const Slot& slot, const DoubleYukawa& pair, const WallPotential& wall,
                           double externalForce)
    : slot_(slot), pair_(pair), wall_(wall), externalForce_(externalForce) {
  const double L[3] = {slot.lx(), slot.ly(), slot.lz()};
  const bool periodic[3] = {!slot.wallsX(), true, !slot.wallsZ()};
  brute_ = false;
  for (int a = 0; a < 3; ++a) {
    nc_[a] = std::max(1, static_cast<int>(L[a] / pair_.cutoff()));
    // A periodic axis under 3 cells would visit a neighbour cell twice.
    if (periodic[a] && nc_[a] < 3) brute_ = true;
  }
}

void SphereForces::compute(const Spheres& s, std::vector<double>& fx, std::vector<double>& fy,
                           std::vector<double>& fz) {
  const std::size_t n = s.size();
  fx.assign(n, 0.0);
  fy.assign(n, externalForce_);
  fz.assign(n, 0.0);
  pairs(s, fx, fy, fz);
  const double reach = wall_.reach();
  for (std::size_t i = 0; i < n; ++i) {
    if (slot_.wallsX()) {
      const double h0 = s.x[i], h1 = slot_.lx() - s.x[i];
      if (h0 < reach) fx[i] += wall_.force(h0);
      if (h1 < reach) fx[i] -= wall_.force(h1);
    }
    if (slot_.wallsZ()) {
      const double h0 = s.z[i], h1 = slot_.lz() - s.z[i];
      if (h0 < reach) fz[i] += wall_.force(h0);
      if (h1 < reach) fz[i] -= wall_.force(h1);
    }
  }
}

template <class F>
void SphereForces::forEachNeighbourCell(int cx, int cy, int cz, F&& f) const {
  const int c[3] = {cx, cy, cz};
  const bool periodic[3] = {!slot_.wallsX(), true, !slot_.wallsZ()};
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = c[a] - 1;
    hi[a] = c[a] + 1;
    if (!periodic[a]) {
      lo[a] = std::max(lo[a], 0);
      hi[a] = std::min(hi[a], nc_[a] - 1);
    } else if (nc_[a] < 3) {  // only with brute force, never reached
      lo[a] = hi[a] = c[a];
    }
  }
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const int w[3] = {(i + nc_[0]) % nc_[0], (j + nc_[1]) % nc_[1], (k + nc_[2]) % nc_[2]};
        f(static_cast<std::size_t>((w[2] * nc_[1] + w[1]) * nc_[0] + w[0]));
      }
}

void SphereForces::pairs(const Spheres& s, std::vector<double>& fx, std::vector<double>& fy,
                         std::vector<double>& fz) {
  const std::size_t n = s.size();
  auto pairForce = [&](std::size_t i, std::size_t j) {
    double dx, dy, dz;
    slot_.separation(s.x[i], s.y[i], s.z[i], s.x[j], s.y[j], s.z[j], dx, dy, dz);
    const double f = pair_.forceOverR(dx * dx + dy * dy + dz * dz);
    fx[i] += f * dx;
    fy[i] += f * dy;
    fz[i] += f * dz;
  };
  // Each sphere's force is its own sum over its neighbours in a fixed order
  // (no pair is shared): the spheres split over the threads with the same bits.
  const auto sn = static_cast<std::ptrdiff_t>(n);
  if (brute_) {
#pragma omp parallel for schedule(static) if (sn >= kThreadedFrom)
    for (std::ptrdiff_t i = 0; i < sn; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (j != static_cast<std::size_t>(i)) pairForce(static_cast<std::size_t>(i), j);
    return;
  }
  const double w[3] = {slot_.lx() / nc_[0], slot_.ly() / nc_[1], slot_.lz() / nc_[2]};
  auto cellOf = [&](std::size_t i, int c[3]) {
    const double r[3] = {s.x[i], s.y[i], s.z[i]};
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(static_cast<int>(r[a] / w[a]), 0, nc_[a] - 1);
  };
  head_.assign(static_cast<std::size_t>(nc_[0]) * nc_[1] * nc_[2], -1);
  next_.resize(n);
  for (std::size_t i = n; i-- > 0;) {  // reverse: the lists come out in index order
    int c[3];
    cellOf(i, c);
    const std::size_t k = static_cast<std::size_t>((c[2] * nc_[1] + c[1]) * nc_[0] + c[0]);
    next_[i] = head_[k];
    head_[k] = static_cast<int>(i);
  }
#pragma omp parallel for schedule(static) if (sn >= kThreadedFrom)
  for (std::ptrdiff_t si = 0; si < sn; ++si) {
    const auto i = static_cast<std::size_t>(si);
    int c[3];
    cellOf(i, c);
    forEachNeighbourCell(c[0], c[1], c[2], [&](std::size_t k) {
      for (int j = head_[k]; j >= 0; j = next_[j])
        if (static_cast<std::size_t>(j) != i) pairForce(i, static_cast<std::size_t>(j));
    });
  }
}

double SphereForces::energy(const Spheres& s) const {
  double e = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = i + 1; j < s.size(); ++j)
      e += pair_.energy(std::sqrt(slot_.distance2(s.x[i], s.y[i], s.z[i], s.x[j], s.y[j], s.z[j])));
    if (slot_.wallsX()) e += wall_.energy(s.x[i]) + wall_.energy(slot_.lx() - s.x[i]);
    if (slot_.wallsZ()) e += wall_.energy(s.z[i]) + wall_.energy(slot_.lz() - s.z[i]);
  }
  return e;
}

}  // namespace clogsim
