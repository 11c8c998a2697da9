#include "sim/Integrator.h"

#include <omp.h>

#include <algorithm>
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

GridShift gridShiftOf(const Config& config, std::uint64_t step) {
  if (!config.solvent.gridShift) return {};
  Rng rng(config.run.seed, RngStream::GridShift, step, 0);
  return {rng.uniform(), rng.uniform()};
}

GridShift Integrator::gridShift(std::uint64_t step) const { return gridShiftOf(config_, step); }

const std::uint8_t* nearTestAndStream(const Channel& channel, const ColloidDynamics* md, SolventParticles& p,
                                      std::size_t b0, std::size_t len, double dt, double g, std::uint8_t* isNear,
                                      std::uint8_t* scratch, std::vector<std::uint32_t>& near) {
  if (md) {
    md->markNear(&p.x[b0], &p.y[b0], &p.vx[b0], &p.vy[b0], len, isNear);
    for (std::size_t j = 0; j < len; ++j)
      if (isNear[j]) near.push_back(static_cast<std::uint32_t>(b0 + j));
  }
  const std::uint8_t* skip = md ? isNear : nullptr;
  channel.streamBlock(&p.x[b0], &p.y[b0], &p.vx[b0], &p.vy[b0], skip, len, dt, g, scratch);
  return skip;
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
  PhaseClock& clock = clock_;
  clock.start();

#pragma omp parallel
  {
    // Thread 0 reads the clock after each work-sharing loop's barrier.
    const bool timing = omp_get_thread_num() == 0;
    // 1 + 3a. Stream and bin, one fixed chunk of particles per iteration.
#pragma omp for schedule(static, 1)
    for (int k = 0; k < SrdCollision::kChunks; ++k) {
      std::size_t b, e;
      SrdCollision::chunkRange(k, n, b, e);
      // In blocks that stay in the first-level cache: the near test (with
      // colloids), the vectorised streaming, then the cells and sums.
      std::vector<std::uint32_t>& near = near_[k];
      near.clear();
      std::uint8_t isNear[kStreamBlock], scratch[kStreamBlock];
      for (std::size_t b0 = b; b0 < e; b0 += kStreamBlock) {
        const std::size_t e0 = std::min(e, b0 + kStreamBlock);
        const std::uint8_t* s = nearTestAndStream(channel_, md, p, b0, e0 - b0, sp.dt, sp.g, isNear, scratch, near);
        collision_.binRange(k, p, b0, e0, shift, s);
      }
    }
    if (timing) clock.lap(kStreamBin);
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
      if (timing) clock.lap(kMd);
#pragma omp for schedule(static, 1)
      for (int k = 0; k < SrdCollision::kChunks; ++k)
        for (std::uint32_t i : near_[k]) collision_.bin(k, p, i, shift);
      if (timing) clock.lap(kBinNear);
    }
    // 3b. One rotation (and thermostat factor) per cell.
    collision_.computeRotations(config_.run.seed, state.step);
    if (timing) clock.lap(kCellRotations);
    // 3c. Rotate every particle.
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < sn; ++i) collision_.rotate(p, static_cast<std::size_t>(i));
    collision_.endCollision();  // the rotations' slots zeroed for the next step's sums
    if (timing) clock.lap(kRotate);
  }
  if (failure) std::rethrow_exception(failure);
  ++state.step;
  const int every = config_.solvent.sortInterval;
  if (every > 0 && state.step % static_cast<std::uint64_t>(every) == 0) {
    cells_.sort(p);
    clock.lap(kSort);
  }
}

std::vector<std::pair<std::string, double>> Integrator::phaseSeconds() const {
  const double virtualParticles = collision_.virtualParticleSeconds();
  std::vector<std::pair<std::string, double>> out;
  out.emplace_back(dynamics_ ? "stream + cell sums + near test (fused)" : "stream + cell sums (fused)",
                   clock_.seconds(kStreamBin));
  if (dynamics_) {
    // The MD runs on one thread; its own clock splits it (the MD phase's
    // remainder is the wait at the barrier after it, a few microseconds).
    const PhaseClock& md = dynamics_->times();
    out.emplace_back("colloid near-solvent forces", md.seconds(ColloidDynamics::kNearSolvent));
    out.emplace_back("colloid pair + wall forces", md.seconds(ColloidDynamics::kPairs));
    const double mdOwn = md.seconds(ColloidDynamics::kNearSolvent) + md.seconds(ColloidDynamics::kPairs) +
                         md.seconds(ColloidDynamics::kBookkeeping);
    out.emplace_back("colloid bookkeeping",
                     md.seconds(ColloidDynamics::kBookkeeping) + std::max(0.0, clock_.seconds(kMd) - mdOwn));
    out.emplace_back("cell sums of the near solvent", clock_.seconds(kBinNear));
  }
  out.emplace_back("cell rotations + thermostat", std::max(0.0, clock_.seconds(kCellRotations) - virtualParticles));
  out.emplace_back("virtual wall particles", virtualParticles);
  out.emplace_back("rotate particles", clock_.seconds(kRotate));
  out.emplace_back("sort", clock_.seconds(kSort));
  return out;
}

double Integrator::bytesMovedPerParticleStep(std::size_t particles) const {
  // Model: each pass streams the arrays it touches once. Particles (8-byte
  // x, y, vx, vy and a 4-byte cell): stream + bin reads 32 and writes 36;
  // the rotation reads vx, vy, cell (20) and writes vx, vy (16). Cells
  // (a 32-byte slot per chunk; chunk 0's holds the rotation after the sums):
  // the bins read and write their chunk's sums, the rotation pass reads
  // every chunk's, zeroes the others and writes the rotation over chunk 0's,
  // the particles' rotation reads it and endCollision zeroes it.
  // The sort every sort_interval steps reads x, y (16), writes and re-reads
  // the 4-byte cells (8) and moves four arrays (64).
  const double perParticle = 32.0 + 36.0 + 20.0 + 16.0;
  const double cellBytes = SrdCollision::kChunks * (2.0 * 32.0) + SrdCollision::kChunks * 32.0 +
                           (SrdCollision::kChunks - 1) * 32.0 + 32.0 + 32.0 + 32.0;
  const double perCell = cellBytes * static_cast<double>(collision_.cells().cellCount());
  const int every = config_.solvent.sortInterval;
  const double sort = every > 0 ? (16.0 + 8.0 + 64.0) / every : 0.0;
  return perParticle + sort + perCell / static_cast<double>(particles);
}

double Integrator::bytesPerParticle(std::size_t particles) const {
  const double perParticle = static_cast<double>(SolventParticles::bytesPerParticle() + CellList::sortBytesPerParticle());
  const double perCell = static_cast<double>(collision_.bytes() + cells_.fixedCellCount() * CellList::sortBytesPerCell());
  return perParticle + perCell / static_cast<double>(particles);
}

}  // namespace clogsim
