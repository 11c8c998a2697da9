#pragma once
// The capillary: a channel of Lx x Ly cells (a0), periodic along y (the flow
// direction) and across x either bounded by two no-slip walls at x = 0 and
// x = Lx (the slit) or periodic (a bulk box). Every rule that depends on
// where the walls are lives here, so that another channel (the 3-D slot) is
// another geometry, not edits in every caller:
//   * streaming with bounce-back: a particle that crosses a wall in its
//     streaming time has, at the crossing, both velocity components reversed
//     and streams on for the rest of the interval; y is wrapped, and x too
//     without walls;
//   * which collision cells the walls cut: on a grid shifted by sx in [0, 1),
//     column ix covers [ix - sx, ix + 1 - sx); with walls there are Lx + 1
//     columns, the first and the last cut by a wall, holding fluid over
//     1 - sx and sx of their width; these are the cells topped up with
//     virtual wall particles;
//   * the distance of a point to each wall and the separation of two points
//     (minimum image along every periodic axis), for colloids and deposits;
//   * the analytic clean channel under a body force g with kinematic
//     viscosity nu (plane Poiseuille flow):
//       v(x) = g x (W - x) / (2 nu),  mean g W^2 / (12 nu),  centre g W^2 / (8 nu),
//     and its slowest flow mode, which decays in tau = W^2 / (pi^2 nu).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>

#include "core/Box.h"

namespace clogsim {

class Channel {
 public:
  explicit Channel(const Box& box) : box_(box), lx_(box.lx), ly_(box.ly), walls_(box.walls()) {}

  const Box& box() const { return box_; }
  double lx() const { return lx_; }
  double ly() const { return ly_; }
  /// Walls across x (else x is periodic).
  bool walls() const { return walls_; }
  double area() const { return lx_ * ly_; }

  // ---- streaming -------------------------------------------------------------

  /// Streams one point particle for `dt` under the acceleration g along +y:
  /// r += v dt + g dt^2 / 2 (y only), v_y += g dt, with bounce-back at the
  /// walls. Inlined: this is the innermost loop of the solvent.
  void stream(double& x, double& y, double& vx, double& vy, double dt, double g) const {
    double t = dt;
    double xn = x + vx * t;
    if (walls_) {
      // At most a few reflections: a particle never crosses the channel in dt.
      while (xn < 0.0 || xn > lx_) {
        const double xw = xn < 0.0 ? 0.0 : lx_;
        const double tc = (xw - x) / vx;  // time to reach the wall, in (0, t]
        y += vy * tc + 0.5 * g * tc * tc;
        vy += g * tc;
        x = xw;
        vx = -vx;
        vy = -vy;
        t -= tc;
        xn = x + vx * t;
      }
      x = xn;
    } else {
      x = Box::wrap(xn, lx_);
    }
    y = Box::wrap(y + vy * t + 0.5 * g * t * t, ly_);
    vy += g * t;
  }

  /// stream() for the particles [0, n) of the arrays whose skip[i] is 0,
  /// in two passes with the same arithmetic: a pass the compiler vectorises
  /// moves every particle that crosses no wall and no more than one period
  /// (nearly all), and stream() itself then moves the rest. skip may be
  /// null (move all); `scratch` holds n flags.
  void streamBlock(double* x, double* y, double* vx, double* vy, const std::uint8_t* skip, std::size_t n,
                   double dt, double g, std::uint8_t* scratch) const {
    if (skip)
      streamSelects<true>(x, y, vx, vy, skip, n, dt, g, scratch);
    else
      streamSelects<false>(x, y, vx, vy, nullptr, n, dt, g, scratch);
    for (std::size_t i = 0; i < n; ++i)
      if (scratch[i] && (skip == nullptr || skip[i] == 0)) stream(x[i], y[i], vx[i], vy[i], dt, g);
  }

  /// streamBlock's first pass. Locals only, and pointers that do not alias:
  /// the byte stores to `scratch` could otherwise alias walls_ and the
  /// arrays one another, and GCC left the loop scalar (to 2026-12-25).
  template <bool kSkip>
  void streamSelects(double* __restrict x, double* __restrict y, const double* __restrict vx, double* __restrict vy,
                     const std::uint8_t* __restrict skip, std::size_t n, double dt, double g,
                     std::uint8_t* __restrict scratch) const {
    const double lx = lx_, ly = ly_;
    const bool walls = walls_;
    for (std::size_t i = 0; i < n; ++i) {  // vectorised: selects, no branches
      const double xn = x[i] + vx[i] * dt;
      const double yn = y[i] + vy[i] * dt + 0.5 * g * dt * dt;  // as stream() writes it
      // Box::wrap for one period, as selects.
      const double xw = xn >= lx ? xn - lx : (xn < 0.0 ? xn + lx : xn);
      const double yw = yn >= ly ? yn - ly : (yn < 0.0 ? yn + ly : yn);
      const bool xok = walls ? (xn >= 0.0 && xn <= lx) : (xw >= 0.0 && xw < lx);
      const bool ok = (!kSkip || skip[i] == 0) && xok && yw >= 0.0 && yw < ly;
      scratch[i] = static_cast<std::uint8_t>(!ok);
      x[i] = ok ? (walls ? xn : xw) : x[i];
      y[i] = ok ? yw : y[i];
      vy[i] = ok ? vy[i] + g * dt : vy[i];
    }
  }

  // ---- the collision grid ----------------------------------------------------

  /// Columns of the shifted collision grid: Lx + 1 with walls, Lx periodic.
  int collisionColumns() const { return walls_ ? box_.lx + 1 : box_.lx; }
  /// Which wall cuts column ix of the shifted grid: 0 (x = 0), 1 (x = Lx), or -1.
  int wallOfColumn(int ix) const {
    if (!walls_) return -1;
    return ix == 0 ? 0 : (ix == box_.lx ? 1 : -1);
  }
  /// The column cut by wall 0 (x = 0) or 1 (x = Lx); only with walls.
  int columnOfWall(int wall) const { return wall == 0 ? 0 : box_.lx; }
  /// Fluid fraction of column ix on a grid shifted by sx (1 except the wall-cut columns).
  double fluidFraction(int ix, double sx) const {
    const int w = wallOfColumn(ix);
    return w == 0 ? 1.0 - sx : (w == 1 ? sx : 1.0);
  }
  /// Shifted column of x (x + sx >= 0: truncation is floor); wraps without walls.
  int shiftedColumn(double x, double sx) const {
    int ix = static_cast<int>(x + sx);
    if (!walls_ && ix >= box_.lx) ix -= box_.lx;
    return ix;
  }

  // ---- points, colloids and deposits -----------------------------------------

  /// Separation (dx, dy) = (x1, y1) - (x2, y2), minimum image along periodic axes.
  void separation(double x1, double y1, double x2, double y2, double& dx, double& dy) const {
    dx = x1 - x2;
    dy = Box::minimumImage(y1 - y2, ly_);
    if (!walls_) dx = Box::minimumImage(dx, lx_);
  }
  double distance2(double x1, double y1, double x2, double y2) const {
    double dx, dy;
    separation(x1, y1, x2, y2, dx, dy);
    return dx * dx + dy * dy;
  }
  /// Distance of a point at x to wall 0 (x = 0) or 1 (x = Lx); only with walls.
  double wallDistance(double x, int wall) const { return wall == 0 ? x : lx_ - x; }
  /// The nearer wall of a point (0 or 1); only with walls.
  int nearerWall(double x) const { return x < 0.5 * lx_ ? 0 : 1; }
  /// A colloid centre after a drift: kept a hair inside the walls, or wrapped.
  double keepInside(double x) const {
    if (!walls_) return Box::wrap(x, lx_);
    return x < 1e-9 ? 1e-9 : (x > lx_ - 1e-9 ? lx_ - 1e-9 : x);
  }

  // ---- the analytic clean channel --------------------------------------------

  /// Plane Poiseuille velocity at x, a0/t0 (0 without walls).
  double cleanVelocity(double x, double g, double nu) const {
    return walls_ ? g * x * (lx_ - x) / (2.0 * nu) : 0.0;
  }
  /// Mean velocity of the clean channel under g, g W^2 / (12 nu), a0/t0.
  double cleanMeanVelocity(double g, double nu) const { return g * (lx_ * lx_) / (12.0 * nu); }
  /// The body force that gives the clean channel the mean velocity v, 12 nu v / W^2.
  double bodyForceFor(double meanVelocity, double nu) const { return 12.0 * nu * meanVelocity / (lx_ * lx_); }
  /// Centre-line velocity over mean velocity (3/2 for the slit).
  double peakToMean() const { return 1.5; }
  /// Lifetime of the slowest flow mode, W^2 / (pi^2 nu), t0.
  double slowestModeLifetime(double nu) const { return lx_ * lx_ / (std::numbers::pi * std::numbers::pi * nu); }

 private:
  Box box_;
  double lx_, ly_;
  bool walls_;
};

}  // namespace clogsim
