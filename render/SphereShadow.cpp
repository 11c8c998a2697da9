#include "SphereShadow.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace clogsim::render {

double DepthOfField::sigma(double z) const {
  const double tanAperture = numericalAperture / std::sqrt(1.0 - numericalAperture * numericalAperture);
  const double geometric = 0.5 * std::fabs(z - focusZ) * tanAperture;
  return std::sqrt(sigma0 * sigma0 + geometric * geometric);
}

namespace {

// A normalised Gaussian of standard deviation s pixels, sampled at -k..k.
std::vector<double> gaussianKernel(double s, int k) {
  std::vector<double> w(static_cast<std::size_t>(2 * k + 1));
  double sum = 0.0;
  for (int d = -k; d <= k; ++d) sum += w[static_cast<std::size_t>(d + k)] = std::exp(-0.5 * d * d / (s * s));
  for (double& v : w) v /= sum;
  return w;
}

// out = in convolved with `kern` (2k + 1 weights) along one axis of a w x h
// patch: `step` apart in memory (1 along a row, w along a column), `n` long;
// outside the patch counts as zero.
void convolve(const std::vector<double>& in, std::vector<double>& out, int w, int h, const std::vector<double>& kern,
              int step, int n) {
  const int k = static_cast<int>(kern.size() / 2);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const int pos = step == 1 ? i : j;  // index along the axis
      const std::size_t at = static_cast<std::size_t>(j) * w + i;
      double a = 0.0;
      for (int d = std::max(-k, -pos); d <= std::min(k, n - 1 - pos); ++d)
        a += kern[static_cast<std::size_t>(d + k)] * in[at + static_cast<std::ptrdiff_t>(d) * step];
      out[at] = a;
    }
}

// One sphere's optical depth, blurred, added into `tau`.
void addSphere(const ShadowSphere& s, const ShadowGrid& g, const DepthOfField& dof, std::vector<double>& tau) {
  const double ppa = g.pixelsPerA0;
  const double sigmaPx = dof.sigma(s.z) * ppa;
  const bool blur = sigmaPx >= 0.3;  // below a third of a pixel a kernel would be a single 1
  const int k = blur ? static_cast<int>(std::ceil(4.0 * sigmaPx)) : 0;
  // The sphere's centre in pixel coordinates (pixel i is centred at i), and the patch it reaches.
  const double cx = (s.x - g.x0) * ppa - 0.5, cy = (s.y - g.y0) * ppa - 0.5, rPx = s.radius * ppa;
  const int i0 = static_cast<int>(std::floor(cx - rPx)) - k, i1 = static_cast<int>(std::ceil(cx + rPx)) + k;
  const int j0 = static_cast<int>(std::floor(cy - rPx)) - k, j1 = static_cast<int>(std::ceil(cy + rPx)) + k;
  if (i1 < 0 || j1 < 0 || i0 >= g.nx || j0 >= g.ny) return;
  const int w = i1 - i0 + 1, h = j1 - j0 + 1;
  std::vector<double> patch(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0.0);
  const double r2 = s.radius * s.radius;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double dx = (i0 + i - cx) / ppa, dy = (j0 + j - cy) / ppa, b2 = dx * dx + dy * dy;
      if (b2 < r2) patch[static_cast<std::size_t>(j) * w + i] = 2.0 * s.mu * std::sqrt(r2 - b2);
    }
  if (blur) {  // separable: along x, then along y
    const std::vector<double> kern = gaussianKernel(sigmaPx, k);
    std::vector<double> tmp(patch.size());
    convolve(patch, tmp, w, h, kern, 1, w);
    convolve(tmp, patch, w, h, kern, w, h);
  }
  for (int j = std::max(0, j0); j <= std::min(g.ny - 1, j1); ++j)
    for (int i = std::max(0, i0); i <= std::min(g.nx - 1, i1); ++i)
      tau[static_cast<std::size_t>(j) * g.nx + i] += patch[static_cast<std::size_t>(j - j0) * w + (i - i0)];
}

}  // namespace

std::vector<double> opticalDepth(const std::vector<ShadowSphere>& spheres, const ShadowGrid& grid,
                                 const DepthOfField& dof) {
  if (grid.nx <= 0 || grid.ny <= 0)
    throw std::invalid_argument("shadow grid of " + std::to_string(grid.nx) + " x " + std::to_string(grid.ny) +
                                " pixels: it needs at least one");
  if (!(grid.pixelsPerA0 > 0.0)) throw std::invalid_argument("shadow grid: pixels per a0 must be positive");
  if (!(dof.numericalAperture > 0.0 && dof.numericalAperture < 1.0))
    throw std::invalid_argument("numerical aperture " + std::to_string(dof.numericalAperture) +
                                ": it must lie in (0, 1)");
  if (!(dof.sigma0 >= 0.0)) throw std::invalid_argument("the in-focus blur sigma0 must not be negative");
  std::vector<double> tau(static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny), 0.0);
  for (const ShadowSphere& s : spheres) {
    if (!(s.radius > 0.0)) throw std::invalid_argument("a sphere of radius " + std::to_string(s.radius) + " a0");
    if (!(s.mu >= 0.0)) throw std::invalid_argument("a sphere with optical depth per a0 " + std::to_string(s.mu));
    addSphere(s, grid, dof, tau);
  }
  return tau;
}

std::vector<double> transmittance(const std::vector<double>& opticalDepth) {
  std::vector<double> t(opticalDepth.size());
  std::transform(opticalDepth.begin(), opticalDepth.end(), t.begin(), [](double tau) { return std::exp(-tau); });
  return t;
}

}  // namespace clogsim::render
