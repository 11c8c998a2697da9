#include "solvent/ReferenceCollision.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/Random.h"
#include "core/Units.h"
#include "solvent/WallFiller.h"

namespace clogsim {

namespace {

// The sums stay those before the collision (only the particles are rotated),
// which is what the mirror rule reads.
struct Cell {
  std::vector<std::size_t> members;
  double n = 0, px = 0, py = 0;  // count and momentum / m of the real particles
};

int columnOf(const Channel& ch, double x, double sx) {
  int ix = static_cast<int>(std::floor(x + sx));
  if (!ch.walls()) ix %= ch.box().lx;
  return ix;
}

// Mean velocity of the real particles in the wall cells of the rows around
// `row` (own row left out), as the mirror rule wants it.
WallReference mirrorReference(const std::vector<Cell>& cells, int columns, int rows, int column, int row,
                              int halfWidth) {
  const int w = std::min(halfWidth, (rows - 1) / 2);
  double n = 0, px = 0, py = 0;
  for (int d = -w; d <= w; ++d) {
    if (d == 0) continue;
    const int r = ((row + d) % rows + rows) % rows;
    const Cell& c = cells[static_cast<std::size_t>(r * columns + column)];
    n += c.n;
    px += c.px;
    py += c.py;
  }
  return n > 0 ? WallReference{px / n, py / n, n} : WallReference{};
}

// The Gamma draw g of the thermostat, or a negative number for "leave E".
double thermostatDraw(double n, double nVirtual, std::uint64_t seed, std::uint64_t step, std::uint32_t cell) {
  if (nVirtual > 0.0 || n > 8.0) {
    const double shape = n * (1.0 - 1.0 / (n + nVirtual));
    if (shape <= 0.0) return -1.0;
    Rng rng(seed, RngStream::Collision, step, cell, 2);
    return nVirtual > 0.0 ? rng.gamma(shape) : rng.gammaInteger(static_cast<int>(n) - 1);
  }
  if (n < 2.0) return -1.0;
  const auto key = Rng::key(seed);
  const auto b0 = Rng::block(Rng::counter(RngStream::Collision, step, cell, 0), key);
  const auto b1 = Rng::block(Rng::counter(RngStream::Collision, step, cell, 1), key);
  const std::uint32_t words[8] = {b0.v[0], b0.v[1], b0.v[2], b0.v[3], b1.v[0], b1.v[1], b1.v[2], b1.v[3]};
  double product = 1.0;
  for (int w = 1; w <= static_cast<int>(n) - 1; ++w) product *= Rng::unitOpen(words[w]);
  return -std::log(product);
}

}  // namespace

void referenceCollision(const Channel& channel, const SolventParams& params, SolventParticles& p,
                        const GridShift& shift, std::uint64_t seed, std::uint64_t step) {
  const int columns = channel.collisionColumns(), rows = channel.box().ly;
  std::vector<Cell> cells(static_cast<std::size_t>(columns * rows));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int row = static_cast<int>(std::floor(p.y[i] + shift.sy)) % rows;
    Cell& c = cells[static_cast<std::size_t>(row * columns + columnOf(channel, p.x[i], shift.sx))];
    c.members.push_back(i);
    c.n += 1;
    c.px += p.vx[i];
    c.py += p.vy[i];
  }
  const double m = params.mass, kT = params.kT, M = params.density;
  const double alpha = units::degToRad(params.alphaDeg);
  const bool fill = params.virtualWallParticles && channel.walls();
  const bool thermostat = params.thermostat == Thermostat::MaxwellBoltzmannScaling &&
                          step % static_cast<std::uint64_t>(params.thermostatInterval) == 0;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      const auto id = static_cast<std::uint32_t>(row * columns + column);
      Cell& c = cells[id];
      if (c.members.empty()) continue;
      VirtualFill virt;
      const int wall = channel.wallOfColumn(column);
      if (fill && wall >= 0) {
        WallReference ref;
        if (params.wallFill == WallFill::Mirror)
          ref = mirrorReference(cells, columns, rows, column, row, params.wallMirrorRows);
        Rng rng(seed, RngStream::WallFill, step, id);
        virt = fillWallCell(c.n, M, m, kT, 0.0, rng, params.wallFill == WallFill::Mirror ? &ref : nullptr);
      }
      const double ux = (c.px * m + virt.px) / ((c.n + virt.count) * m);
      const double uy = (c.py * m + virt.py) / ((c.n + virt.count) * m);
      double scale = 1.0;
      if (thermostat) {
        double e = 0.0;
        for (std::size_t i : c.members) e += 0.5 * m * ((p.vx[i] - ux) * (p.vx[i] - ux) + (p.vy[i] - uy) * (p.vy[i] - uy));
        const double g = thermostatDraw(c.n, virt.count, seed, step, id);
        if (g >= 0.0 && e > 0.0) scale = std::sqrt(kT * g / e);
      }
      const auto sign = Rng::block(Rng::counter(RngStream::Collision, step, id, 0), Rng::key(seed)).v[0] & 1u;
      const double a = sign ? alpha : -alpha;
      const double cs = scale * std::cos(a), sn = scale * std::sin(a);
      for (std::size_t i : c.members) {
        const double dx = p.vx[i] - ux, dy = p.vy[i] - uy;
        p.vx[i] = ux + cs * dx - sn * dy;
        p.vy[i] = uy + sn * dx + cs * dy;
      }
    }
  }
}

}  // namespace clogsim
