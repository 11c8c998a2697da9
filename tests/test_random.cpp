// Counter-based random numbers: Philox4x32-10 known answers (Random123's
// published test vectors), uniform range, determinism by key.
#include <catch2/catch.hpp>

#include "core/Random.h"

using namespace clogsim;

TEST_CASE("Philox4x32-10 reproduces the published known-answer vectors", "[random]") {
  using E = Rng::Engine;
  struct Kat {
    E::ctr_type ctr;
    E::key_type key;
    E::ctr_type expect;
  };
  const Kat kats[] = {
      {{{0u, 0u, 0u, 0u}}, {{0u, 0u}}, {{0x6627e8d5u, 0xe169c58du, 0xbc57ac4cu, 0x9b00dbd8u}}},
      {{{0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu}},
       {{0xffffffffu, 0xffffffffu}},
       {{0x408f276du, 0x41c83b0eu, 0xa20bc7c6u, 0x6d5451fdu}}},
      {{{0x243f6a88u, 0x85a308d3u, 0x13198a2eu, 0x03707344u}},
       {{0xa4093822u, 0x299f31d0u}},
       {{0xd16cfe09u, 0x94fdccebu, 0x5001e420u, 0x24126ea1u}}},
  };
  for (const Kat& k : kats) {
    const auto r = Rng::block(k.ctr, k.key);
    for (int i = 0; i < 4; ++i) CHECK(r.v[i] == k.expect.v[i]);
  }
}

TEST_CASE("Rng draws depend only on their key", "[random]") {
  Rng a(42, RngStream::Collision, 7, 3), b(42, RngStream::Collision, 7, 3);
  Rng c(42, RngStream::Collision, 7, 4), d(42, RngStream::GridShift, 7, 3);
  for (int i = 0; i < 10; ++i) {
    const double x = a.uniform();
    CHECK(x == b.uniform());
    CHECK(x >= 0.0);
    CHECK(x < 1.0);
  }
  CHECK(Rng(42, RngStream::Collision, 7, 3).u32() != c.u32());
  CHECK(Rng(42, RngStream::Collision, 7, 3).u32() != d.u32());
}

TEST_CASE("Gaussian and Gamma draws have the right moments", "[random]") {
  double s1 = 0, s2 = 0, g1 = 0, g2 = 0, h1 = 0, k1 = 0, k2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    Rng r(5, RngStream::Colloids, 0, static_cast<std::uint32_t>(i));
    const double z = r.normal();
    s1 += z;
    s2 += z * z;
    const double g = r.gamma(4.0);  // mean 4, variance 4
    g1 += g;
    g2 += g * g;
    h1 += r.gamma(0.6);  // mean 0.6
    const double k = r.gammaInteger(3);  // mean 3, variance 3
    k1 += k;
    k2 += k * k;
  }
  CHECK(k1 / n == Approx(3.0).epsilon(0.01));
  CHECK(k2 / n - (k1 / n) * (k1 / n) == Approx(3.0).epsilon(0.03));
  CHECK(s1 / n == Approx(0.0).margin(0.01));
  CHECK(s2 / n == Approx(1.0).epsilon(0.01));
  CHECK(g1 / n == Approx(4.0).epsilon(0.01));
  CHECK(g2 / n - (g1 / n) * (g1 / n) == Approx(4.0).epsilon(0.03));
  CHECK(h1 / n == Approx(0.6).epsilon(0.01));
}
