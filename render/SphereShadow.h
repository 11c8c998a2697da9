#pragma once
// The transmitted-light picture of spheres in a slot, for the 3-D microscope
// view: light crosses the slot along z, and each sphere absorbs along its
// chord (Beer-Lambert), so its optical depth at distance b from its centre
// in the image plane is
//   tau(b) = mu 2 sqrt(R^2 - b^2)          (mu: optical depth per a0 of path)
// and the picture is T = exp(-sum of every sphere's tau, each blurred by the
// objective's depth of field at the sphere's depth). A sphere whose centre is
// dz from the focal plane is blurred by a Gaussian of standard deviation
//   sigma(dz) = sqrt(sigma0^2 + (dz tan(asin NA) / 2)^2)
// (sigma0: the in-focus resolution; the second term: the geometric blur disc
// of radius dz tan(asin NA), whose Gaussian has half that radius as sigma).
// Blurring the optical depth, not the transmitted light, keeps Beer-Lambert
// exact in focus and conserves each sphere's integrated optical depth,
// mu (4/3) pi R^3, at every depth (the kernels are normalised).
//
// The grid: nx x ny pixels of side 1 / pixelsPerA0; pixel (i, j) is centred at
// (x0 + (i + 1/2) / pixelsPerA0, y0 + (j + 1/2) / pixelsPerA0), row-major in j.
#include <vector>

namespace clogsim::render {

struct ShadowSphere {
  double x, y, z;  ///< centre, a0 (z along the light)
  double radius;   ///< a0
  double mu;       ///< optical depth per a0 of path through it
};

struct DepthOfField {
  double focusZ = 0.0;          ///< a0: the focal plane
  double numericalAperture = 0.25;  ///< the study's 10x objective
  double sigma0 = 0.0;          ///< a0: blur in focus (0: none, Beer-Lambert at pixel centres)
  /// Standard deviation of the blur of a sphere centred at z, a0.
  double sigma(double z) const;
};

struct ShadowGrid {
  int nx = 0, ny = 0;
  double x0 = 0.0, y0 = 0.0;
  double pixelsPerA0 = 1.0;
};

/// Optical depth of every pixel (row-major, nx * ny). Throws
/// std::invalid_argument for an empty grid, a non-positive scale or radius,
/// a negative mu, or a numerical aperture outside (0, 1).
std::vector<double> opticalDepth(const std::vector<ShadowSphere>& spheres, const ShadowGrid& grid,
                                 const DepthOfField& dof);

/// exp(-tau) of every pixel: the transmitted fraction of the light.
std::vector<double> transmittance(const std::vector<double>& opticalDepth);

}  // namespace clogsim::render
