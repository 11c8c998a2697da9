#include "SlotMicroscope.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "SphereShadow.h"

namespace clogsim::render {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

double focalPlane(const SlotFocus& focus, double lz) { return std::isnan(focus.focusZ) ? 0.5 * lz : focus.focusZ; }

// The spheres as absorbers on the frame's pixel grid: screen x is along the
// slot (y), screen y across it (x); each sphere with its images a period
// away along y (the ones that miss the picture cost nothing).
std::vector<ShadowSphere> shadowSpheres(const SphereSet& spheres, double ly, const MicroscopeOptions& o,
                                        const SlotFocus& focus) {
  const DiscSet& d = spheres.discs;
  std::vector<ShadowSphere> out;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const bool stuck = d.state[i] == 1 || d.state[i] == 2;  // on a wall, or in a deposit
    const double mu = focus.chordDensity * (stuck ? o.depositFactor : 1.0);
    for (double shift : {-ly, 0.0, ly}) out.push_back({d.y[i] + shift, d.x[i], spheres.z[i], d.radius[i], mu});
  }
  return out;
}

}  // namespace

Micrograph slotMicrograph(double lx, double ly, double lz, const SphereSet& spheres, const MicroscopeOptions& o,
                          const SlotFocus& focus, int width, int height) {
  spheres.check();
  if (!(lz > 0.0)) throw std::invalid_argument("slot micrograph: the slot's depth must be > 0 a0");
  const double zf = focalPlane(focus, lz);
  if (!(zf >= 0.0 && zf <= lz))
    throw std::invalid_argument("slot micrograph: the focal plane z = " + number(zf) +
                                " a0 is outside the slot's depth (0 to " + number(lz) + " a0)");
  if (!(focus.chordDensity >= 0.0))
    throw std::invalid_argument("slot micrograph: the optical density per a0 must not be negative");
  const MicrographFrame f = micrographFrame(lx, ly, o, width, height);
  std::vector<double> t = fieldTransmittance(glassDensity(f, lx, o), f, o);

  // The pixel grid of the frame in the shadow's coordinates: pixel (px, py)
  // is centred at y = windowStart + (px + 1/2 - fieldX0) / s along, x = (py + 1/2 - channelY0) / s across.
  ShadowGrid grid;
  grid.nx = width;
  grid.ny = height;
  grid.pixelsPerA0 = f.pixelsPerA0;
  grid.x0 = f.windowStart - f.fieldX0 / f.pixelsPerA0;
  grid.y0 = -f.channelY0 / f.pixelsPerA0;
  DepthOfField dof;
  dof.focusZ = zf;
  dof.numericalAperture = focus.numericalAperture;
  dof.sigma0 = o.defocus;
  const std::vector<double> tau = opticalDepth(shadowSpheres(spheres, ly, o, focus), grid, dof);
  // The spheres absorb inside the field only: the field stop stays dark beyond it.
  for (int py = 0; py < height; ++py)
    for (int px = 0; px < width; ++px)
      if (px + 0.5 >= f.fieldX0 && px + 0.5 <= f.fieldX0 + f.fieldWidth) {
        const std::size_t k = static_cast<std::size_t>(py) * width + px;
        t[k] *= std::exp(-tau[k]);
      }
  return finishMicrograph(t, f, o);
}

void checkFocusOption(double focusZ, double lz, const std::string& view) {
  if (view != "microscope")
    throw std::invalid_argument("--focus-z is for the microscope view of a 3-D slot (not --view " + view + ")");
  if (!(lz > 0.0))
    throw std::invalid_argument("--focus-z needs a 3-D run (box.lz > 0): this run is 2-D, it has no depth to focus in");
  if (!(focusZ >= 0.0 && focusZ <= lz))
    throw std::invalid_argument("--focus-z " + number(focusZ) + " is outside the slot's depth (0 to " + number(lz) +
                                " a0)");
}

std::string focusNote(const SlotFocus& focus, double lz) {
  return "   focus z = " + number(focalPlane(focus, lz)) + " of " + number(lz) + " a0";
}

}  // namespace clogsim::render
