#pragma once
// The microscope view of a 3-D slot: the brightfield picture seen looking
// along z, through the whole depth, as the experiment's microscope looks
// through the 50 um depth of the real slot.
//
// The model (every length in a0; um_per_a0 only sets the scale bar):
//   * each sphere of radius R centred at (x, y, z) absorbs along its chord
//     (Beer-Lambert integrated along z): optical density
//       OD(b) = mu 2 sqrt(R^2 - b^2)
//     at distance b from its centre in the image plane, mu = chordDensity per
//     a0 of path (0.4: a 3 a0 sphere is 1.2 across its diameter, the 2-D
//     view's disc), times depositFactor for a sphere on a wall (state 1, or a
//     deposit, 2); spheres overlapping in projection add their OD;
//   * depth of field: each sphere's OD is blurred by its own normalised
//     Gaussian (render/SphereShadow.h) of standard deviation
//       sigma(z) = sqrt(sigma0^2 + (|z - Z| tan(asin NA) / 2)^2),
//     Z the focal plane (focusZ; default Lz/2), NA = 0.25 (the study's 10x
//     objective, tan(asin NA) = 0.258), sigma0 = MicroscopeOptions::defocus
//     (0.35 a0, the 2-D view's in-focus blur). |dz| tan(asin NA) is the
//     radius of the geometric blur disc (the same in um as in a0: it is a
//     ratio of lengths), and a uniform disc of radius rho has rho / 2 as its
//     standard deviation along each axis. A sphere 10 a0 (20 um) out of focus
//     is blurred by sigma = 1.34 a0, close to its own radius, against 0.35 a0
//     in focus. Per sphere, not binned into depth layers: exact at every
//     depth. A sphere costs ~(R + 4 sigma)^2 sigma pixel operations: the
//     command draws 150 spheres in a 30 x 60 x 12 a0 slot at 1280 x 720 in
//     1.5 s focused at mid-depth, 2.6 s focused on the wall (2 cores);
//   * blurring each sphere's OD rather than its transmitted light keeps its
//     integrated OD at every depth; T = T_glass exp(-sum OD);
//   * the x walls are the glass band of the 2-D view (in focus: the glass
//     spans the whole depth, so some of it is always in the focal plane),
//     blurred by sigma0; the z walls are the slide and cover glass the light
//     crosses: uniform, their (small) loss is part of the brightness I0;
//   * vignette, grain, scale bar and time stamp as the 2-D view
//     (MicroscopeView.h); the same axes: screen x along the slot (y), screen y
//     across it (x). Spheres near the ends are drawn with their periodic
//     images along y.
#include <limits>
#include <string>

#include "DiscSet.h"
#include "MicroscopeView.h"

namespace clogsim::render {

struct SlotFocus {
  double focusZ = std::numeric_limits<double>::quiet_NaN();  ///< a0: the focal plane; NaN = mid-depth
  double numericalAperture = 0.25;                          ///< the study's 10x objective
  double chordDensity = 0.4;                                ///< OD per a0 of path through a free sphere
};

/// The micrograph of `spheres` in a slot of lx x ly x lz a0, width x height
/// pixels. Throws std::invalid_argument for a bad box, size, window or sphere
/// set, or a focal plane outside [0, lz].
Micrograph slotMicrograph(double lx, double ly, double lz, const SphereSet& spheres, const MicroscopeOptions& options,
                          const SlotFocus& focus, int width, int height);

/// The `clogsim render --focus-z` check: std::invalid_argument, one line,
/// unless `view` is the microscope, the run is 3-D (lz > 0) and 0 <= focusZ <= lz.
void checkFocusOption(double focusZ, double lz, const std::string& view);

/// "   focus z = 6 of 12 a0": the note after a 3-D micrograph's time stamp.
std::string focusNote(const SlotFocus& focus, double lz);

}  // namespace clogsim::render
