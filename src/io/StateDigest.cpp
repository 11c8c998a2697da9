#include "io/StateDigest.h"

#include <cstdio>
#include <vector>

namespace clogsim {
namespace {

constexpr std::uint64_t kOffset = 14695981039346656037ull;
constexpr std::uint64_t kPrime = 1099511628211ull;

void mix(std::uint64_t& h, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= p[i];
    h *= kPrime;
  }
}

template <class T>
void mixArray(std::uint64_t& h, const std::vector<T>& a) {
  const std::uint64_t n = a.size();
  mix(h, &n, sizeof n);
  if (!a.empty()) mix(h, a.data(), a.size() * sizeof(T));
}

}  // namespace

std::uint64_t stateDigest(std::uint64_t step, const SolventParticles& s, const Colloids& c,
                          const std::vector<double>* z, const std::vector<double>* vz) {
  std::uint64_t h = kOffset;
  mix(h, &step, sizeof step);
  for (const auto* a : {&s.x, &s.y, &s.vx, &s.vy}) mixArray(h, *a);
  if (z && !z->empty()) {  // a 3-D slot; 2-D digests are unchanged
    mixArray(h, *z);
    mixArray(h, *vz);
  }
  for (const auto* a : {&c.x, &c.y, &c.vx, &c.vy, &c.mass, &c.radius}) mixArray(h, *a);
  mixArray(h, c.state);
  mixArray(h, c.id);
  mixArray(h, c.attachStep);
  return h;
}

std::string digestHex(std::uint64_t digest) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(digest));
  return buf;
}

}  // namespace clogsim
