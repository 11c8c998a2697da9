#pragma once
// The SRD solvent as a structure of arrays: positions (a0) and velocities
// (a0/t0) of point particles of mass m. `cell` holds each particle's cell in
// the shifted collision grid of the current step (scratch, rebuilt every step).
#include <cstdint>
#include <vector>

namespace clogsim {

struct SolventParticles {
  std::vector<double> x, y;    ///< position, a0; x across, y along the capillary
  std::vector<double> vx, vy;  ///< velocity, a0 / t0
  std::vector<std::uint32_t> cell;  ///< scratch: collision cell of this step

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    x.resize(n);
    y.resize(n);
    vx.resize(n);
    vy.resize(n);
    cell.resize(n);
  }
  /// Bytes held per particle, scratch included.
  static constexpr std::size_t bytesPerParticle() { return 4 * sizeof(double) + sizeof(std::uint32_t); }
};

}  // namespace clogsim
