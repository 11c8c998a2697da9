#pragma once
// Everything a run is made of at one instant: what a restart needs.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "colloids/ColloidInsertion.h"
#include "colloids/Colloids.h"
#include "sim/Config.h"
#include "sim/SolventSums.h"
#include "solvent/SolventParticles.h"

namespace clogsim {

/// The particles of the global ids [first, first + count) of a run of
/// `total`, in id order: one MPI rank's share of a checkpoint (z and vz:
/// the 3-D slot's, empty in 2-D).
struct SolventIdBlock {
  std::uint64_t total = 0, first = 0, count = 0;
  std::vector<double> x, y, vx, vy, z, vz;
  /// Ids per block when `total` are split over `ranks`.
  static std::uint64_t perRank(std::uint64_t total, int ranks) {
    const auto r = static_cast<std::uint64_t>(ranks);
    return std::max<std::uint64_t>(1, (total + r - 1) / r);
  }
  /// Rank `rank`'s block (its arrays empty).
  static SolventIdBlock of(std::uint64_t total, int rank, int ranks) {
    SolventIdBlock b;
    b.total = total;
    b.first = std::min<std::uint64_t>(total, perRank(total, ranks) * static_cast<std::uint64_t>(rank));
    b.count = std::min<std::uint64_t>(total, b.first + perRank(total, ranks)) - b.first;
    return b;
  }
  /// Throws std::runtime_error unless `received` particles are the block's.
  void expect(std::size_t received, int rank) const {
    if (received != count)
      throw std::runtime_error("checkpoint: rank " + std::to_string(rank) + " received " + std::to_string(received) +
                               " particles for its block of " + std::to_string(count) + " ids");
  }
};

struct State {
  Config config;             ///< the validated input
  SolventParticles solvent;  ///< SRD particles
  Colloids colloids;         ///< MD discs (empty when colloids are off)
  std::uint64_t step = 0;    ///< collision steps done
  /// An MPI run only (null on one process, and not part of a checkpoint):
  /// the solvent's moments at this step, reduced over the ranks, which the
  /// outputs read in place of `solvent` (which an MPI rank's state does not
  /// hold).
  std::shared_ptr<const SolventSample> sample;
  double time() const { return static_cast<double>(step) * config.solvent.dt; }  ///< t0
};

/// Builds the initial state of a validated config: particles uniform in the
/// box, velocities as config.solvent.initialVelocities says, total momentum
/// zero. Each particle's draws are keyed by its index. With colloids, the
/// discs are inserted (ColloidInsertion) and solvent particles inside their
/// repulsive shells drawn again; throws ConfigError if the discs do not fit.
State makeInitialState(const Config& config);

/// The initial discs of makeInitialState (on the clean-slit profile when
/// flow.initial_profile says so); empty without colloids.
Colloids initialColloids(const Config& config);

/// The initial solvent of makeInitialState particle by particle: what an MPI
/// rank uses to build its own slab of a new run without anyone holding the
/// whole. Every particle is a function of the config, the discs, its index
/// and the mean initial velocity (summed over every particle in index
/// order, as makeInitialState does: the same bits wherever it is computed).
class InitialSolvent {
 public:
  /// `colloids`: initialColloids(config), which must outlive this.
  InitialSolvent(const Config& config, const Colloids& colloids);
  ~InitialSolvent();
  std::size_t size() const { return n_; }
  /// Particle `id` (< size()) as makeInitialState makes it.
  void particle(std::uint32_t id, double& x, double& y, double& vx, double& vy) const;

 private:
  void draw(std::uint32_t id, double& vx, double& vy) const;
  Config config_;
  std::size_t n_;
  double sd_, meanVx_ = 0.0, meanVy_ = 0.0;
  double profileG_ = 0.0, profileNu_ = 0.0;  ///< the clean-slit start: v_y += g x (Lx - x) / (2 nu)
  bool profile_ = false;
  std::unique_ptr<SolventRelocation> relocation_;
};

}  // namespace clogsim
