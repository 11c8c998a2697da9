#pragma once
// The rotation of 3-D SRD, for the slot capillary: every velocity of a cell is
// rotated relative to the cell's centre-of-mass velocity u by +alpha or
// -alpha about an axis n drawn uniformly on the unit sphere, one axis per
// cell and step (in 2-D the axis is fixed, normal to the plane, and only the
// sign is random: SrdCollision.h):
//   v_i' = u + s R(n, +-alpha) (v_i - u)      (s: the thermostat's factor, 1 without)
// with Rodrigues' formula
//   R(n, a) w = w cos a + (n x w) sin a + n (n . w)(1 - cos a).
// R keeps every relative speed, so the cell's momentum and energy are
// unchanged at s = 1; a scaling s changes only the relative kinetic energy.
//
// A uniform axis from two uniforms u1, u2 in [0, 1): its z component is
// uniform on [-1, 1] (Archimedes: equal heights of the sphere have equal
// areas) and its azimuth uniform on [0, 2 pi).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace clogsim {

struct Vec3 {
  double x, y, z;
};

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

/// cos(2 pi t) and sin(2 pi t) for t in [0, 1], within about an ulp of the
/// exact values, inlined (a call of libm's sincos per cell was most of the
/// 3-D rotation phase): 4t splits exactly into the nearest quarter turn n and
/// a remainder, y = (pi/2)(4t - n) lies in [-pi/4, pi/4], and the Taylor
/// series of sin y and cos y to y^17 and y^18 leave out less than 1e-18.
inline void turnCosSin(double t, double& c, double& s) {
  const double q = 4.0 * t, n = std::floor(q + 0.5);
  const double y = (0.5 * std::numbers::pi) * (q - n), y2 = y * y;
  const double sy =
      y * (1.0 + y2 * (-1.0 / 6 + y2 * (1.0 / 120 + y2 * (-1.0 / 5040 + y2 * (1.0 / 362880 + y2 * (-1.0 / 39916800 +
           y2 * (1.0 / 6227020800.0 + y2 * (-1.0 / 1307674368000.0 + y2 * (1.0 / 355687428096000.0)))))))));
  const double cy =
      1.0 + y2 * (-0.5 + y2 * (1.0 / 24 + y2 * (-1.0 / 720 + y2 * (1.0 / 40320 + y2 * (-1.0 / 3628800 +
            y2 * (1.0 / 479001600.0 + y2 * (-1.0 / 87178291200.0 + y2 * (1.0 / 20922789888000.0 +
            y2 * (-1.0 / 6402373705728000.0)))))))));
  switch (static_cast<int>(n) & 3) {  // the angle is n quarter turns plus y
    case 0: c = cy, s = sy; break;
    case 1: c = -sy, s = cy; break;
    case 2: c = -cy, s = -sy; break;
    default: c = sy, s = -cy; break;
  }
}

/// Unit vector uniform on the sphere from u1, u2 uniform in [0, 1).
inline Vec3 uniformAxis(double u1, double u2) {
  const double z = 2.0 * u1 - 1.0;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  double c, s;
  turnCosSin(u2, c, s);
  return {r * c, r * s, z};
}

/// R(n, a) w for a unit axis n, with c = cos a and s = sin a.
inline Vec3 rotateAbout(const Vec3& n, double c, double s, const Vec3& w) {
  const Vec3 nw = cross(n, w);
  const double along = dot(n, w) * (1.0 - c);
  return {w.x * c + nw.x * s + n.x * along, w.y * c + nw.y * s + n.y * along, w.z * c + nw.z * s + n.z * along};
}

/// The collision of one cell of `count` particles of equal mass (velocity
/// arrays vx, vy, vz): rotation by the angle of (c, s) about the unit axis n,
/// relative velocities scaled by `scale`.
inline void collideCell3(double* vx, double* vy, double* vz, std::size_t count, const Vec3& n, double c, double s,
                         double scale = 1.0) {
  if (count == 0) return;
  Vec3 u{0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < count; ++i) {
    u.x += vx[i];
    u.y += vy[i];
    u.z += vz[i];
  }
  const double inv = 1.0 / static_cast<double>(count);
  u = {u.x * inv, u.y * inv, u.z * inv};
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3 r = rotateAbout(n, c, s, {vx[i] - u.x, vy[i] - u.y, vz[i] - u.z});
    vx[i] = u.x + scale * r.x;
    vy[i] = u.y + scale * r.y;
    vz[i] = u.z + scale * r.z;
  }
}

}  // namespace clogsim
