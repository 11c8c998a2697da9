#include "colloids/NearSolvent.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace clogsim {

void NearSolvent::gather(const SolventParticles& p, const std::vector<std::uint32_t>& index) {
  const std::size_t n = index.size();
  for (auto* a : {&x, &y, &vx, &vy, &fx, &fy, &rmin2, &phi}) a->resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::uint32_t i = index[j];
    x[j] = p.x[i];
    y[j] = p.y[i];
    vx[j] = p.vx[i];
    vy[j] = p.vy[i];
  }
}

void NearSolvent::scatter(SolventParticles& p, const std::vector<std::uint32_t>& index) const {
  for (std::size_t j = 0; j < index.size(); ++j) {
    const std::uint32_t i = index[j];
    p.x[i] = x[j];
    p.y[i] = y[j];
    p.vx[i] = vx[j];
    p.vy[i] = vy[j];
  }
}

void reportBlowUp(const Channel& channel, const Colloids& c, std::uint32_t particle, double x, double y, double vx,
                  double vy, std::int64_t mdStep) {
  std::size_t nearest = 0;
  double best = 1e300;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double d2 = channel.distance2(x, y, c.x[i], c.y[i]);
    if (d2 < best) {
      best = d2;
      nearest = i;
    }
  }
  std::ostringstream os;
  os << "numerical blow-up at MD step " << mdStep << ": solvent particle " << particle << " at (" << x << ", " << y
     << ") has speed " << std::sqrt(vx * vx + vy * vy) << " a0/t0";
  if (c.size() > 0)
    os << "; nearest colloid " << c.id[nearest] << " at (" << c.x[nearest] << ", " << c.y[nearest] << "), distance "
       << std::sqrt(best) << ", state " << static_cast<int>(c.state[nearest]);
  os << ". The MD step is too long for the colloid-solvent repulsion here: raise colloids.md_steps";
  throw std::runtime_error(os.str());
}

void reportForceRange(std::uint32_t colloid, double t) {
  std::ostringstream os;
  os << "numerical blow-up: a colloid-solvent force term " << t << " on colloid " << colloid
     << " lies beyond the range of the exact force sums (2^30). The MD step is too long for the colloid-solvent "
        "repulsion here: raise colloids.md_steps";
  throw std::runtime_error(os.str());
}

}  // namespace clogsim
