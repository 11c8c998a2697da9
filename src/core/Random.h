#pragma once
// Counter-based random numbers (Philox4x32-10, from Random123).
//
// Every random draw in clogsim is a pure function of
//   (seed, stream, step, id, sub)
// where `stream` names the physical use (grid shift, collision of a cell, ...),
// `step` is the time step and `id` the cell or particle. Results therefore do
// not depend on loop order or on the number of threads, and a restart needs no
// generator state: the step counter is enough.
#include <Random123/philox.h>

#include <cmath>
#include <cstdint>
#include <numbers>

namespace clogsim {

/// Physical uses of the generator: each gets its own counter space.
enum class RngStream : std::uint32_t {
  GridShift = 1,
  Collision = 2,   // rotation sign and thermostat of one cell
  WallFill = 3,    // virtual wall particles of one cell
  InitVelocity = 4,
  InitPosition = 5,
  Colloids = 6,
};

/// One Philox block: four 32-bit words, with helpers to turn them into
/// uniform or Gaussian variates. `next()` advances the sub-counter so that a
/// consumer can draw as many numbers as it needs from one (step, id) key.
class Rng {
 public:
  using Engine = r123::Philox4x32;

  /// `firstBlock` skips that many blocks of the key's sequence (used after
  /// blocks drawn in batches with block()).
  Rng(std::uint64_t seed, RngStream stream, std::uint64_t step, std::uint32_t id, std::uint32_t firstBlock = 0)
      : key_(key(seed)), ctr_(counter(stream, step, id, firstBlock)) {
    refill();
  }

  /// The key and counter of block `sub` of (seed, stream, step, id).
  static Engine::key_type key(std::uint64_t seed) {
    return {{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)}};
  }
  static Engine::ctr_type counter(RngStream stream, std::uint64_t step, std::uint32_t id, std::uint32_t sub) {
    return {{id, static_cast<std::uint32_t>(step), static_cast<std::uint32_t>(step >> 32),
             (static_cast<std::uint32_t>(stream) << 24) | sub}};
  }
  /// A uniform in (0, 1) from one 32-bit word.
  static double unitOpen(std::uint32_t w) { return (static_cast<double>(w) + 0.5) * 0x1.0p-32; }

  /// Next raw 32-bit word.
  std::uint32_t u32() {
    if (pos_ == 4) refill();
    return block_.v[pos_++];
  }
  /// Uniform in [0, 1), 53 random bits.
  double uniform() {
    const std::uint64_t hi = u32() >> 5, lo = u32() >> 6;
    return (static_cast<double>(hi) * 67108864.0 + static_cast<double>(lo)) * 0x1.0p-53;
  }
  /// Uniform in (0, 1]: safe for log().
  double uniformPositive() { return 1.0 - uniform(); }
  /// Standard normal (Box-Muller; both values used).
  double normal() {
    if (haveSpare_) {
      haveSpare_ = false;
      return spare_;
    }
    const double r = std::sqrt(-2.0 * std::log(uniformPositive()));
    const double phi = 2.0 * std::numbers::pi * uniform();
    spare_ = r * std::sin(phi);
    haveSpare_ = true;
    return r * std::cos(phi);
  }
  /// Gamma(shape, 1) variate (Marsaglia-Tsang; shape < 1 by boosting).
  double gamma(double shape);
  /// Gamma(k, 1) for a whole k >= 1: minus the log of a product of k uniforms.
  /// Much cheaper than gamma() for the small k of SRD cells.
  double gammaInteger(int k) {
    if (k > 64) return gamma(k);  // the product could underflow
    double prod = 1.0;
    for (int i = 0; i < k; ++i) prod *= unitOpen(u32());
    return -std::log(prod);
  }

  /// The raw Philox block for (key, counter); loops over it vectorise.
  static Engine::ctr_type block(Engine::ctr_type ctr, Engine::key_type key) {
    return Engine{}(ctr, key);
  }

 private:
  void refill() {
    block_ = Engine{}(ctr_, key_);
    ++ctr_.v[3];  // low 24 bits of word 3: sub-counter within one key
    pos_ = 0;
  }
  Engine::key_type key_;
  Engine::ctr_type ctr_;
  Engine::ctr_type block_{};
  int pos_ = 0;
  bool haveSpare_ = false;
  double spare_ = 0.0;
};

inline double Rng::gamma(double shape) {
  if (shape < 1.0) {
    // Gamma(a) = Gamma(a + 1) * U^(1/a)
    const double g = gamma(shape + 1.0);
    return g * std::pow(uniformPositive(), 1.0 / shape);
  }
  const double d = shape - 1.0 / 3.0;
  const double c = 1.0 / std::sqrt(9.0 * d);
  for (;;) {
    double x, v;
    do {
      x = normal();
      v = 1.0 + c * x;
    } while (v <= 0.0);
    v = v * v * v;
    const double u = uniformPositive();
    if (u < 1.0 - 0.0331 * x * x * x * x) return d * v;
    if (std::log(u) < 0.5 * x * x + d * (1.0 - v + std::log(v))) return d * v;
  }
}

}  // namespace clogsim
