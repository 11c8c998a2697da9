#pragma once
// The 3-D slot capillary: Lx x Ly x Lz cells (a0), periodic along y (the flow
// direction); across x and across z (the depth) either two no-slip walls
// (at 0 and L) or periodic, each pair on its own. It is the 3-D counterpart
// of Channel.h and keeps the same rules, one more axis:
//   * streaming with bounce-back: a particle that reaches a wall within its
//     streaming time has, at that instant, its whole velocity reversed and
//     streams on for the rest of the interval (the earliest wall first when
//     it reaches a corner); a body force g acts along +y; the periodic axes
//     are wrapped;
//   * the collision grid, shifted each step by (sx, sy, sz) in [0, 1)^3:
//     along a walled axis there are L + 1 cells, the first and the last cut by
//     a wall and holding fluid over 1 - s and s of their width; cell
//     (ix, iy, iz) has index (iz * Ly + iy) * columns + ix;
//   * the fixed grid of unit cells, for sorting and averages;
//   * the clean flow under g with kinematic viscosity nu: the duct's series
//     solution (DuctFlow.h) with walls on both pairs, the slit's parabola with
//     one pair, none in a periodic box.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/Box.h"
#include "geometry/DuctFlow.h"

namespace clogsim {

struct SlotBox {
  int lx = 30, ly = 180, lz = 12;  ///< cells across, along (flow) and through the depth
  bool wallsX = true;              ///< no-slip walls at x = 0 and x = Lx (else periodic)
  bool wallsZ = true;              ///< no-slip walls at z = 0 and z = Lz (else periodic)
  double volume() const { return static_cast<double>(lx) * ly * lz; }
};

struct GridShift3 {
  double sx = 0.0, sy = 0.0, sz = 0.0;  ///< a0, each in [0, 1)
};

class Slot {
 public:
  explicit Slot(const SlotBox& box)
      : box_(box), lx_(box.lx), ly_(box.ly), lz_(box.lz), ncx_(box.wallsX ? box.lx + 1 : box.lx),
        ncz_(box.wallsZ ? box.lz + 1 : box.lz) {}

  const SlotBox& box() const { return box_; }
  double lx() const { return lx_; }
  double ly() const { return ly_; }
  double lz() const { return lz_; }
  bool wallsX() const { return box_.wallsX; }
  bool wallsZ() const { return box_.wallsZ; }

  // ---- streaming -------------------------------------------------------------

  /// Streams one point particle for dt under the acceleration g along +y,
  /// with bounce-back at every wall it reaches.
  void stream(double& x, double& y, double& z, double& vx, double& vy, double& vz, double dt, double g) const {
    double t = dt;
    if (box_.wallsX || box_.wallsZ) {
      for (;;) {  // at most a few reflections: a particle never crosses the slot in dt
        double tc = t;
        int hit = -1;  // 0: an x wall, 1: a z wall
        if (box_.wallsX) crossing(x, vx, t, lx_, 0, tc, hit);
        if (box_.wallsZ) crossing(z, vz, t, lz_, 1, tc, hit);
        if (hit < 0) break;
        x = hit == 0 ? (vx < 0.0 ? 0.0 : lx_) : x + vx * tc;
        z = hit == 1 ? (vz < 0.0 ? 0.0 : lz_) : z + vz * tc;
        y += vy * tc + 0.5 * g * tc * tc;
        vy += g * tc;
        vx = -vx;
        vy = -vy;
        vz = -vz;
        t -= tc;
      }
    }
    x += vx * t;
    z += vz * t;
    if (!box_.wallsX) x = Box::wrap(x, lx_);
    if (!box_.wallsZ) z = Box::wrap(z, lz_);
    y = Box::wrap(y + vy * t + 0.5 * g * t * t, ly_);
    vy += g * t;
  }

  /// stream() for the particles [0, n) of the arrays, in two passes with the
  /// same arithmetic: a pass the compiler vectorises moves every particle
  /// that reaches no wall and wraps by at most one period (nearly all), then
  /// stream() moves the rest. `scratch` holds n flags.
  void streamBlock(double* x, double* y, double* z, double* vx, double* vy, double* vz, std::size_t n, double dt,
                   double g, std::uint8_t* scratch) const {
    const double lx = lx_, ly = ly_, lz = lz_;
    const bool wx = box_.wallsX, wz = box_.wallsZ;
    for (std::size_t i = 0; i < n; ++i) {  // vectorised: selects, no branches
      const double xn = x[i] + vx[i] * dt, zn = z[i] + vz[i] * dt;
      const double yn = y[i] + vy[i] * dt + 0.5 * g * dt * dt;  // as stream() writes it
      const double xw = xn >= lx ? xn - lx : (xn < 0.0 ? xn + lx : xn);
      const double yw = yn >= ly ? yn - ly : (yn < 0.0 ? yn + ly : yn);
      const double zw = zn >= lz ? zn - lz : (zn < 0.0 ? zn + lz : zn);
      const bool xok = wx ? (xn >= 0.0 && xn <= lx) : (xw >= 0.0 && xw < lx);
      const bool zok = wz ? (zn >= 0.0 && zn <= lz) : (zw >= 0.0 && zw < lz);
      const bool ok = xok && zok && yw >= 0.0 && yw < ly;
      scratch[i] = static_cast<std::uint8_t>(!ok);
      x[i] = ok ? (wx ? xn : xw) : x[i];
      z[i] = ok ? (wz ? zn : zw) : z[i];
      y[i] = ok ? yw : y[i];
      vy[i] = ok ? vy[i] + g * dt : vy[i];
    }
    for (std::size_t i = 0; i < n; ++i)
      if (scratch[i]) stream(x[i], y[i], z[i], vx[i], vy[i], vz[i], dt, g);
  }

  // ---- the collision grid ----------------------------------------------------

  int columns() const { return ncx_; }  ///< cells along x: Lx + 1 with walls, Lx periodic
  int rows() const { return box_.ly; }  ///< cells along y
  int layers() const { return ncz_; }   ///< cells along z: Lz + 1 with walls, Lz periodic
  std::size_t cellCount() const {
    return static_cast<std::size_t>(ncx_) * static_cast<std::size_t>(box_.ly) * static_cast<std::size_t>(ncz_);
  }
  std::uint32_t cellOf(double x, double y, double z, const GridShift3& s) const {
    int ix, iy, iz;
    shiftedCell(x, y, z, s, ix, iy, iz);
    return static_cast<std::uint32_t>((static_cast<std::size_t>(iz) * box_.ly + iy) * ncx_ + ix);
  }
  /// (ix, iy, iz) of the shifted-grid cell that holds (x, y, z).
  void shiftedCell(double x, double y, double z, const GridShift3& s, int& ix, int& iy, int& iz) const {
    ix = static_cast<int>(x + s.sx), iy = static_cast<int>(y + s.sy), iz = static_cast<int>(z + s.sz);
    if (!box_.wallsX && ix >= box_.lx) ix -= box_.lx;
    if (iy >= box_.ly) iy -= box_.ly;
    if (!box_.wallsZ && iz >= box_.lz) iz -= box_.lz;
  }
  /// (ix, iy, iz) of a cell index.
  void cellCoordinates(std::size_t c, int& ix, int& iy, int& iz) const {
    ix = static_cast<int>(c % ncx_);
    const std::size_t rest = c / ncx_;
    iy = static_cast<int>(rest % box_.ly);
    iz = static_cast<int>(rest / box_.ly);
  }
  std::size_t cellIndex(int ix, int iy, int iz) const {
    return (static_cast<std::size_t>(iz) * box_.ly + iy) * ncx_ + ix;
  }
  /// Whether a wall cuts the cell (ix, iz) of the shifted grid.
  bool wallCut(int ix, int iz) const {
    return (box_.wallsX && (ix == 0 || ix == box_.lx)) || (box_.wallsZ && (iz == 0 || iz == box_.lz));
  }
  /// Fluid fraction of cell (ix, iz) on the grid shifted by s.
  double fluidFraction(int ix, int iz, const GridShift3& s) const {
    return edgeFraction(ix, box_.lx, box_.wallsX, s.sx) * edgeFraction(iz, box_.lz, box_.wallsZ, s.sz);
  }

  // ---- the fixed grid ----------------------------------------------------------

  std::size_t fixedCellCount() const { return static_cast<std::size_t>(box_.lx) * box_.ly * box_.lz; }
  /// The fixed unit cell of a point in the slot (clamped onto the grid at its edges).
  std::size_t fixedCellOf(double x, double y, double z) const {
    const int ix = clampTo(static_cast<int>(x), box_.lx), iy = clampTo(static_cast<int>(y), box_.ly);
    const int iz = clampTo(static_cast<int>(z), box_.lz);
    return (static_cast<std::size_t>(iz) * box_.ly + iy) * box_.lx + ix;
  }

  // ---- distances (for the colloids) ------------------------------------------------

  /// Separation (dx, dy, dz) = point 1 - point 2, the nearest image along every periodic axis.
  void separation(double x1, double y1, double z1, double x2, double y2, double z2, double& dx, double& dy,
                  double& dz) const {
    dx = x1 - x2;
    dy = Box::minimumImage(y1 - y2, ly_);
    dz = z1 - z2;
    if (!box_.wallsX) dx = Box::minimumImage(dx, lx_);
    if (!box_.wallsZ) dz = Box::minimumImage(dz, lz_);
  }
  double distance2(double x1, double y1, double z1, double x2, double y2, double z2) const {
    double dx, dy, dz;
    separation(x1, y1, z1, x2, y2, z2, dx, dy, dz);
    return dx * dx + dy * dy + dz * dz;
  }
  /// Wrapped onto the periodic axes, and kept a hair inside a walled one.
  double keepInsideX(double x) const { return keepInside(x, lx_, box_.wallsX); }
  double keepInsideZ(double z) const { return keepInside(z, lz_, box_.wallsZ); }

  // ---- the analytic clean flow ---------------------------------------------------

  /// Velocity along y at (x, z) of the clean slot under g, a0/t0.
  double cleanVelocity(double x, double z, double g, double nu) const {
    if (box_.wallsX && box_.wallsZ) return duct_flow::velocity(x, z, lx_, lz_, g, nu);
    if (box_.wallsX) return g * x * (lx_ - x) / (2.0 * nu);
    if (box_.wallsZ) return g * z * (lz_ - z) / (2.0 * nu);
    return 0.0;
  }
  /// Mean velocity of the clean slot under g, a0/t0 (0 without walls: it accelerates).
  double cleanMeanVelocity(double g, double nu) const {
    if (box_.wallsX && box_.wallsZ) return duct_flow::meanVelocity(lx_, lz_, g, nu);
    if (box_.wallsX) return g * lx_ * lx_ / (12.0 * nu);
    if (box_.wallsZ) return g * lz_ * lz_ / (12.0 * nu);
    return 0.0;
  }

 private:
  // The earliest wall crossing of one walled axis within t, if earlier than tc.
  static void crossing(double u, double v, double t, double L, int axis, double& tc, int& hit) {
    const double un = u + v * t;
    if (un >= 0.0 && un <= L) return;
    double tw = ((un < 0.0 ? 0.0 : L) - u) / v;
    if (tw < 0.0) tw = 0.0;  // already a rounding error beyond the wall
    if (tw < tc || hit < 0) {
      tc = tw;
      hit = axis;
    }
  }
  static double edgeFraction(int i, int L, bool walls, double s) {
    if (!walls) return 1.0;
    return i == 0 ? 1.0 - s : (i == L ? s : 1.0);
  }
  static double keepInside(double u, double L, bool walls) {
    if (!walls) return Box::wrap(u, L);
    return u < 1e-9 ? 1e-9 : (u > L - 1e-9 ? L - 1e-9 : u);
  }
  static int clampTo(int i, int n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }

  SlotBox box_;
  double lx_, ly_, lz_;
  int ncx_, ncz_;
};

}  // namespace clogsim
