#include "sim/State.h"

#include <cmath>
#include <numbers>

#include "colloids/ColloidInsertion.h"
#include "colloids/SolventRepulsion.h"
#include "core/Errors.h"
#include "core/Random.h"
#include "core/StopSignal.h"

namespace clogsim {

Colloids initialColloids(const Config& config) {
  if (!config.colloids.enabled()) return {};
  Colloids c = insertColloids(config.box, config.solvent, config.colloids, config.run.seed);
  if (config.flow.initialFlow == InitialFlow::Poiseuille && config.box.walls()) {
    const double nu = driving(config).viscosity, g = bodyForce(config), lx = config.box.lx;
    for (std::size_t i = 0; i < c.size(); ++i) c.vy[i] = g * c.x[i] * (lx - c.x[i]) / (2.0 * nu);
  }
  return c;
}

namespace {
void refuse3d(const Config& config) {
  if (config.box.threeD())
    throw ConfigError("box.lz = " + std::to_string(config.box.lz) +
                      ": the 3-D slot runs in clogsim run and clogsim bench srd only so far; set box.lz = 0 for "
                      "a 2-D run");
}
}  // namespace

InitialSolvent::InitialSolvent(const Config& config, const Colloids& colloids)
    : config_(config), n_(solventParticleCount(config)), sd_(std::sqrt(config.solvent.kT / config.solvent.mass)) {
  refuse3d(config);
  // The net momentum is removed so the box does not drift (speeds change by O(1/sqrt N)).
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    if (i % (1u << 20) == 0) StopSignal::checkStop("solvent fill");
    double vx, vy;
    draw(static_cast<std::uint32_t>(i), vx, vy);
    mx += vx;
    my += vy;
  }
  meanVx_ = mx / static_cast<double>(n_);
  meanVy_ = my / static_cast<double>(n_);
  if (config.colloids.enabled()) {
    const SolventRepulsion cs(config.colloids.epsCS, config.colloids.sigmaCS);
    relocation_ = std::make_unique<SolventRelocation>(config.box, config.run.seed, colloids, cs.reach());
  }
  // Optionally start on the steady clean-slit profile of the driving, so that
  // k/k0 starts at 1 instead of spinning up over W^2/(pi^2 nu).
  profile_ = config.flow.initialFlow == InitialFlow::Poiseuille && config.box.walls();
  if (profile_) profileNu_ = driving(config).viscosity, profileG_ = bodyForce(config);
}

InitialSolvent::~InitialSolvent() = default;

void InitialSolvent::draw(std::uint32_t id, double& vx, double& vy) const {
  Rng vel(config_.run.seed, RngStream::InitVelocity, 0, id);
  if (config_.solvent.initialVelocities == InitialVelocities::Maxwell) {
    vx = sd_ * vel.normal();
    vy = sd_ * vel.normal();
  } else {
    const double phi = 2.0 * std::numbers::pi * vel.uniform();
    vx = std::sqrt(2.0) * sd_ * std::cos(phi);
    vy = std::sqrt(2.0) * sd_ * std::sin(phi);
  }
}

void InitialSolvent::particle(std::uint32_t id, double& x, double& y, double& vx, double& vy) const {
  const double lx = config_.box.lx, ly = config_.box.ly;
  Rng pos(config_.run.seed, RngStream::InitPosition, 0, id);
  x = std::min(pos.uniform() * lx, std::nextafter(lx, 0.0));
  y = std::min(pos.uniform() * ly, std::nextafter(ly, 0.0));
  draw(id, vx, vy);
  vx -= meanVx_;
  vy -= meanVy_;
  if (relocation_) relocation_->place(id, x, y);
  if (profile_) vy += profileG_ * x * (lx - x) / (2.0 * profileNu_);
}

State makeInitialState(const Config& config) {
  refuse3d(config);
  State s;
  s.config = config;
  s.colloids = initialColloids(config);
  const InitialSolvent solvent(config, s.colloids);
  SolventParticles& p = s.solvent;
  p.resize(solvent.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i % (1u << 20) == 0) StopSignal::checkStop("solvent fill");
    solvent.particle(static_cast<std::uint32_t>(i), p.x[i], p.y[i], p.vx[i], p.vy[i]);
  }
  return s;
}

}  // namespace clogsim
