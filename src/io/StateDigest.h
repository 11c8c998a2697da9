#pragma once
// A 64-bit digest of the dynamical state (FNV-1a over the raw bytes of every
// solvent and colloid array, in storage order, and the step; in 3-D also z, vz). Two states with
// the same digest are, for every practical purpose, bitwise identical: it is
// how refactors prove that numbers did not move (pipelines/fingerprint/) and
// how `clogsim inspect` names a checkpoint's content.
#include <cstdint>
#include <string>
#include <vector>

#include "colloids/Colloids.h"
#include "solvent/SolventParticles.h"

namespace clogsim {

/// z, vz: a 3-D slot's depth and its velocity (null or empty in 2-D, which
/// leaves the digest of a 2-D state as it always was).
std::uint64_t stateDigest(std::uint64_t step, const SolventParticles& solvent, const Colloids& colloids,
                          const std::vector<double>* z = nullptr, const std::vector<double>* vz = nullptr);

/// 16 lower-case hex digits.
std::string digestHex(std::uint64_t digest);

}  // namespace clogsim
