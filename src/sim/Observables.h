#pragma once
// What is measured on the solvent (all in simulation units, m = a0 = kT = 1
// unless the config says otherwise):
//   * totals: momentum P = sum m v, kinetic energy E = sum m v^2 / 2, mean
//     flow velocity <v>, and the flux Q = <v_y> Lx (2-D, per unit depth);
//   * temperature kT = (sum m v^2 - sum_b m |V_b|^2 / n_b) / (d (N - B)):
//     kinetic energy about the mean velocity of each of B strips across the
//     channel, so that a flow profile does not count as heat;
//   * the velocity profile v_y(x), averaged over strips and samples, with a
//     least-squares parabola v = c0 + c1 x + c2 x^2 from which the viscosity
//     nu = -g / (2 c2) and the wall slip follow.
// Sums are taken over fixed chunks of particles, added in order, so they are
// the same on any number of threads; with solvent.exact_sums (and in every
// MPI run) they are exact integer moments (sim/SolventSums.h), the same on
// any number of MPI ranks too.
#include <cstdint>
#include <vector>

#include "sim/OutputHook.h"
#include "sim/State.h"

namespace clogsim {

struct FlowMoments {
  double px = 0, py = 0;          ///< total momentum, m a0/t0
  double kinetic = 0;             ///< total kinetic energy, kT
  double meanVx = 0, meanVy = 0;  ///< mean particle velocity, a0/t0
  double flux = 0;                ///< <v_y> Lx, a0^2/t0
  double temperature = 0;         ///< kT, flow removed per strip
};

FlowMoments measureFlow(const State& s);

struct ParabolaFit {
  double c0 = 0, c1 = 0, c2 = 0;  ///< v_y = c0 + c1 x + c2 x^2
  double viscosity = 0;           ///< -g / (2 c2), a0^2/t0
  double centreVelocity = 0;      ///< fitted v_y at x = Lx/2
  double slipLow = 0, slipHigh = 0;  ///< fitted v_y at x = 0 and x = Lx, relative to the centre
  double at(double x) const { return c0 + (c1 + c2 * x) * x; }
};

/// Averages v_y(x), v_x(x) and the density over strips across the channel.
class VelocityProfile {
 public:
  /// samplesPerBlock > 0 also keeps the mean profile of every block of that
  /// many samples, for error estimates (blockFits).
  VelocityProfile(const Box& box, int bins, std::int64_t samplesPerBlock = 0);
  void sample(const State& s);
  int bins() const { return static_cast<int>(count_.size()); }
  std::int64_t samples() const { return samples_; }
  double binCentre(int b) const { return (b + 0.5) * width_; }
  double vy(int b) const { return count_[b] > 0 ? sumVy_[b] / count_[b] : 0.0; }
  double vx(int b) const { return count_[b] > 0 ? sumVx_[b] / count_[b] : 0.0; }
  /// Mean particles per unit area in the strip.
  double density(int b, double ly) const {
    return samples_ > 0 ? count_[b] / (static_cast<double>(samples_) * width_ * ly) : 0.0;
  }
  /// Least-squares parabola through the strip means (each strip weighted equally).
  ParabolaFit fit(double bodyForce) const;

  /// Fits of the profile over each complete block of samples: their spread
  /// estimates the statistical error of fit(), if blocks outlast the flow's
  /// correlation time.
  std::vector<ParabolaFit> blockFits(double bodyForce) const;

  /// Partial sums for a checkpoint (restart continues the average exactly).
  void save(NamedArrays& out, const std::string& prefix) const;
  /// Restores save(); throws std::runtime_error if the arrays do not fit.
  void restore(const NamedArrays& in, const std::string& prefix);

 private:
  /// Adds one sample's strip sums (count, sum v_x (none: already added), sum v_y).
  void addSample(const std::vector<double>& n, const std::vector<double>& vx, const std::vector<double>& vy);
  static ParabolaFit fitMeans(const std::vector<double>& x, const std::vector<double>& v, double lx, double g);
  double lx_, width_;
  std::vector<double> sumVy_, sumVx_, count_;
  std::int64_t samplesPerBlock_;
  std::vector<double> blockVy_;                // sum of strip means in the current block
  std::vector<std::vector<double>> blockMeans_;  // strip means of v_y, per complete block
  std::int64_t samples_ = 0;
};

}  // namespace clogsim
