#include "sim/Integrator.h"

#include <exception>

#include "core/Random.h"
#include "solvent/Streaming.h"

namespace clogsim {

Integrator::Integrator(const Config& config)
    : config_(config),
      g_(bodyForce(config)),
      channel_(config.box),
      cells_(channel_),
      collision_(channel_, config.solvent) {
  if (config.colloids.enabled())
    dynamics_ = std::make_unique<ColloidDynamics>(channel_, config.solvent, config.colloids, g_);
}

GridShift Integrator::gridShift(std::uint64_t step) const {
  if (!config_.solvent.gridShift) return {};
  Rng rng(config_.run.seed, RngStream::GridShift, step, 0);
  return {rng.uniform(), rng.uniform()};
}

void Integrator::step(State& state) {
  SolventParticles& p = state.solvent;
  const StreamParams sp{config_.solvent.dt, g_};
  const GridShift shift = gridShift(state.step);
  const std::size_t n = p.size();
  const auto sn = static_cast<std::ptrdiff_t>(n);

  ColloidDynamics* md = dynamics_.get();
  if (md) md->beginInterval(state.colloids);
  std::exception_ptr failure;

#pragma omp parallel
  {
    // 1 + 3a. Stream and bin, one fixed chunk of particles per iteration.
#pragma omp for schedule(static, 1)
    for (int k = 0; k < SrdCollision::kChunks; ++k) {
      std::size_t b, e;
      SrdCollision::chunkRange(k, n, b, e);
      if (!md) {
        for (std::size_t i = b; i < e; ++i) {
          streamParticle(p.x[i], p.y[i], p.vx[i], p.vy[i], channel_, sp);
          collision_.bin(k, p, i, shift);
        }
        continue;
      }
      std::vector<std::uint32_t>& near = near_[k];
      near.clear();
      for (std::size_t i = b; i < e; ++i) {
        if (md->isNear(p.x[i], p.y[i], p.vx[i], p.vy[i])) {
          near.push_back(static_cast<std::uint32_t>(i));
          continue;
        }
        streamParticle(p.x[i], p.y[i], p.vx[i], p.vy[i], channel_, sp);
        collision_.bin(k, p, i, shift);
      }
    }
    if (md) {
      // 1b. MD of the colloids with the near solvent (one thread, fixed order).
#pragma omp single
      {
        nearAll_.clear();
        for (const auto& v : near_) nearAll_.insert(nearAll_.end(), v.begin(), v.end());
        const auto nmd = static_cast<std::int64_t>(config_.colloids.mdSteps);
        try {
          md->integrate(state.colloids, p, nearAll_, static_cast<std::int64_t>(state.step) * nmd);
        } catch (...) {
          failure = std::current_exception();  // rethrown after the parallel region
        }
      }
#pragma omp for schedule(static, 1)
      for (int k = 0; k < SrdCollision::kChunks; ++k)
        for (std::uint32_t i : near_[k]) collision_.bin(k, p, i, shift);
    }
    // 3b. One rotation (and thermostat factor) per cell.
    collision_.computeRotations(config_.run.seed, state.step);
    // 3c. Rotate every particle.
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < sn; ++i) collision_.rotate(p, static_cast<std::size_t>(i));
  }
  if (failure) std::rethrow_exception(failure);
  ++state.step;
  const int every = config_.solvent.sortInterval;
  if (every > 0 && state.step % static_cast<std::uint64_t>(every) == 0) cells_.sort(p);
}

double Integrator::bytesPerParticle(std::size_t particles) const {
  const double perParticle = static_cast<double>(SolventParticles::bytesPerParticle() + CellList::sortBytesPerParticle());
  const double perCell = static_cast<double>(collision_.bytes() + cells_.fixedCellCount() * CellList::sortBytesPerCell());
  return perParticle + perCell / static_cast<double>(particles);
}

}  // namespace clogsim
