#pragma once
// A 64-bit digest of the dynamical state (FNV-1a over the raw bytes of every
// solvent and colloid array, in storage order, and the step). Two states with
// the same digest are, for every practical purpose, bitwise identical: it is
// how refactors prove that numbers did not move (pipelines/fingerprint/) and
// how `clogsim inspect` names a checkpoint's content.
#include <cstdint>
#include <string>

#include "colloids/Colloids.h"
#include "solvent/SolventParticles.h"

namespace clogsim {

std::uint64_t stateDigest(std::uint64_t step, const SolventParticles& solvent, const Colloids& colloids);

/// 16 lower-case hex digits.
std::string digestHex(std::uint64_t digest);

}  // namespace clogsim
