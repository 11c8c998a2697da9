#include "sim/State.h"

#include <cmath>
#include <numbers>

#include "colloids/ColloidInsertion.h"
#include "colloids/SolventRepulsion.h"
#include "core/Errors.h"
#include "core/Random.h"
#include "core/StopSignal.h"

namespace clogsim {

State makeInitialState(const Config& config) {
  if (config.box.threeD())
    throw ConfigError("box.lz = " + std::to_string(config.box.lz) +
                      ": the 3-D slot runs in clogsim run and clogsim bench srd only so far; set box.lz = 0 for "
                      "a 2-D run");
  State s;
  s.config = config;
  const std::size_t n = solventParticleCount(config);
  SolventParticles& p = s.solvent;
  p.resize(n);
  const double sd = std::sqrt(config.solvent.kT / config.solvent.mass);
  const double lx = config.box.lx, ly = config.box.ly;
  const std::uint64_t seed = config.run.seed;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % (1u << 20) == 0) StopSignal::checkStop("solvent fill");
    const auto id = static_cast<std::uint32_t>(i);
    Rng pos(seed, RngStream::InitPosition, 0, id);
    p.x[i] = std::min(pos.uniform() * lx, std::nextafter(lx, 0.0));
    p.y[i] = std::min(pos.uniform() * ly, std::nextafter(ly, 0.0));
    Rng vel(seed, RngStream::InitVelocity, 0, id);
    if (config.solvent.initialVelocities == InitialVelocities::Maxwell) {
      p.vx[i] = sd * vel.normal();
      p.vy[i] = sd * vel.normal();
    } else {
      const double phi = 2.0 * std::numbers::pi * vel.uniform();
      p.vx[i] = std::sqrt(2.0) * sd * std::cos(phi);
      p.vy[i] = std::sqrt(2.0) * sd * std::sin(phi);
    }
  }
  // Remove the net momentum so the box does not drift (speeds change by O(1/sqrt N)).
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += p.vx[i];
    my += p.vy[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.vx[i] -= mx;
    p.vy[i] -= my;
  }
  if (config.colloids.enabled()) {
    s.colloids = insertColloids(config.box, config.solvent, config.colloids, config.run.seed);
    const SolventRepulsion cs(config.colloids.epsCS, config.colloids.sigmaCS);
    relocateSolvent(config.box, config.run.seed, s.colloids, cs.reach(), p);
  }
  // Optionally start on the steady clean-slit profile of the driving, so that
  // k/k0 starts at 1 instead of spinning up over W^2/(pi^2 nu).
  if (config.flow.initialFlow == InitialFlow::Poiseuille && config.box.walls()) {
    const double nu = driving(config).viscosity, g = bodyForce(config);
    auto profile = [&](double x) { return g * x * (lx - x) / (2.0 * nu); };
    for (std::size_t i = 0; i < n; ++i) p.vy[i] += profile(p.x[i]);
    for (std::size_t i = 0; i < s.colloids.size(); ++i) s.colloids.vy[i] = profile(s.colloids.x[i]);
  }
  return s;
}

}  // namespace clogsim
