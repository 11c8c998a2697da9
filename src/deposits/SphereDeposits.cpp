#include "deposits/SphereDeposits.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "colloids/DoubleYukawa.h"
#include "colloids/WallPotential.h"

namespace clogsim {

SphereDeposits::SphereDeposits(const Slot& slot, const ColloidParams& colloids)
    : slot_(slot), segments_(colloids.coverageSegments) {
  const DoubleYukawa pair = pairPotential(colloids);
  bondDistance_ = pair.bondDistance();
  touch_ = WallPotential(colloids.wall, 0.5 * colloids.diameter, colloids.epsCS, pair).touchDistance();
}

unsigned SphereDeposits::wallSides(const Spheres& s, std::size_t i) const {
  const double d[4] = {s.x[i], slot_.lx() - s.x[i], s.z[i], slot_.lz() - s.z[i]};
  const bool walled[4] = {slot_.wallsX(), slot_.wallsX(), slot_.wallsZ(), slot_.wallsZ()};
  unsigned sides = 0;
  int nearest = -1;
  for (int k = 0; k < 4; ++k) {
    if (!walled[k]) continue;
    if (d[k] < touch_) sides |= 1u << k;
    if (nearest < 0 || d[k] < d[nearest]) nearest = k;
  }
  if (s.state[i] == ColloidState::Wall && nearest >= 0) sides |= 1u << nearest;  // bound by a sticky wall
  return sides;
}

SphereDepositSummary SphereDeposits::analyse(const Spheres& s) const {
  const std::size_t n = s.size();
  SphereDepositSummary d;
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double b2 = bondDistance_ * bondDistance_;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (slot_.distance2(s.x[i], s.y[i], s.z[i], s.x[j], s.y[j], s.z[j]) >= b2) continue;
      ++d.bonds;
      const int a = find(static_cast<int>(i)), b = find(static_cast<int>(j));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<unsigned> sides(n), rootSides(n, 0u);
  std::vector<int> size(n, 0);
  d.cluster.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    sides[i] = wallSides(s, i);
    d.cluster[i] = find(static_cast<int>(i));
    ++size[d.cluster[i]];
    rootSides[d.cluster[i]] |= sides[i];
  }
  const unsigned all = (slot_.wallsX() ? 3u : 0u) | (slot_.wallsZ() ? 12u : 0u);
  d.state.assign(n, DepositState::Free);
  for (std::size_t i = 0; i < n; ++i) {
    const int r = d.cluster[i];
    if (sides[i]) {
      d.state[i] = DepositState::OnWall;
      ++d.onWall;
      for (int k = 0; k < 4; ++k) d.perWall[k] += (sides[i] >> k) & 1u;
    } else if (rootSides[r]) {
      d.state[i] = DepositState::InDeposit;
    }
    if (d.state[i] != DepositState::Free) ++d.deposited;
    if (static_cast<std::size_t>(r) == i) {
      ++d.clusters;
      d.largestCluster = std::max(d.largestCluster, size[r]);
      if (all != 0u && (rootSides[r] & all) == all) d.blocked = true;
    }
  }
  d.free = static_cast<int>(n) - d.deposited;
  openFraction(s, d);
  coverage(s, sides, d);
  return d;
}

void SphereDeposits::openFraction(const Spheres& s, SphereDepositSummary& d) const {
  const int nx = std::max(1, static_cast<int>(std::lround(slot_.lx() / kPixel)));
  const int nz = std::max(1, static_cast<int>(std::lround(slot_.lz() / kPixel)));
  const int planes = std::max(1, static_cast<int>(std::lround(slot_.ly() / kSectionSpacing)));
  const double px = slot_.lx() / nx, pz = slot_.lz() / nz, py = slot_.ly() / planes;
  std::vector<std::uint8_t> covered(static_cast<std::size_t>(planes) * nx * nz, 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (d.state[i] == DepositState::Free) continue;
    const double R = s.radius[i];
    for (int k = static_cast<int>(std::ceil((s.y[i] - R) / py - 0.5)); (k + 0.5) * py <= s.y[i] + R; ++k) {
      const double dy = (k + 0.5) * py - s.y[i], r2 = R * R - dy * dy;
      if (r2 <= 0.0) continue;
      const int plane = ((k % planes) + planes) % planes;
      std::uint8_t* img = covered.data() + static_cast<std::size_t>(plane) * nx * nz;
      // Only the pixels of the disc's bounding box (wrapped onto a periodic axis, clipped at a wall).
      const double r = std::sqrt(r2);
      const int x0 = static_cast<int>(std::floor((s.x[i] - r) / px)), x1 = static_cast<int>(std::floor((s.x[i] + r) / px));
      const int z0 = static_cast<int>(std::floor((s.z[i] - r) / pz)), z1 = static_cast<int>(std::floor((s.z[i] + r) / pz));
      for (int kz = z0; kz <= z1; ++kz) {
        const int iz = slot_.wallsZ() ? kz : ((kz % nz) + nz) % nz;
        if (iz < 0 || iz >= nz) continue;
        for (int kx = x0; kx <= x1; ++kx) {
          const int ix = slot_.wallsX() ? kx : ((kx % nx) + nx) % nx;
          if (ix < 0 || ix >= nx) continue;
          double dx, dyy, dz;
          slot_.separation((ix + 0.5) * px, s.y[i], (iz + 0.5) * pz, s.x[i], s.y[i], s.z[i], dx, dyy, dz);
          if (dx * dx + dz * dz < r2) img[static_cast<std::size_t>(iz) * nx + ix] = 1;
        }
      }
    }
  }
  d.openFraction = 1.0;
  for (int k = 0; k < planes; ++k) {
    const std::uint8_t* img = covered.data() + static_cast<std::size_t>(k) * nx * nz;
    const double open = 1.0 - static_cast<double>(std::count(img, img + nx * nz, 1)) / (nx * nz);
    if (open < d.openFraction) {
      d.openFraction = open;
      d.narrowestY = (k + 0.5) * py;
    }
  }
}

void SphereDeposits::coverage(const Spheres& s, const std::vector<unsigned>& sides, SphereDepositSummary& d) const {
  const int ny = std::max(segments_, static_cast<int>(std::lround(slot_.ly() / kPixel)));
  const double py = slot_.ly() / ny;
  for (int k = 0; k < 4; ++k) {
    if (!(k < 2 ? slot_.wallsX() : slot_.wallsZ())) continue;
    const double width = k < 2 ? slot_.lz() : slot_.lx();  // the wall's extent across the flow
    const int nw = std::max(1, static_cast<int>(std::lround(width / kPixel)));
    const double pw = width / nw;
    std::vector<std::uint8_t> img(static_cast<std::size_t>(ny) * nw, 0);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!((sides[i] >> k) & 1u)) continue;
      const double R = s.radius[i], across = k < 2 ? s.z[i] : s.x[i];
      for (int iy = static_cast<int>(std::floor((s.y[i] - R) / py)); iy * py <= s.y[i] + R; ++iy)
        for (int iw = std::max(0, static_cast<int>((across - R) / pw)); iw < nw && iw * pw <= across + R; ++iw) {
          const double dy = (iy + 0.5) * py - s.y[i], dw = (iw + 0.5) * pw - across;
          if (dy * dy + dw * dw < R * R) img[static_cast<std::size_t>(((iy % ny) + ny) % ny) * nw + iw] = 1;
        }
    }
    std::vector<double>& c = d.coverage[k];
    c.assign(static_cast<std::size_t>(segments_), 0.0);
    std::vector<double> pixels(static_cast<std::size_t>(segments_), 0.0);
    for (int iy = 0; iy < ny; ++iy) {
      const auto seg = static_cast<std::size_t>(std::min(segments_ - 1, static_cast<int>((iy + 0.5) * py / slot_.ly() * segments_)));
      c[seg] += static_cast<double>(std::count(img.begin() + static_cast<std::ptrdiff_t>(iy) * nw,
                                               img.begin() + static_cast<std::ptrdiff_t>(iy + 1) * nw, 1));
      pixels[seg] += nw;
    }
    for (std::size_t g = 0; g < c.size(); ++g) c[g] = pixels[g] > 0.0 ? c[g] / pixels[g] : 0.0;
  }
}

}  // namespace clogsim
