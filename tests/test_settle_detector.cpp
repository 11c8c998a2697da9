// When a deposition run counts as settled (sim/SettleDetector.h), on
// hand-made rows.
#include <catch2/catch.hpp>
#include <cmath>

#include "sim/SettleDetector.h"

using namespace clogsim;

TEST_CASE("a run settles once no disc is free and k/k0 holds still for a window, not before", "[settle]") {
  SettleDetector d(5, 0.02);
  // Discs still free: never settled, however flat k/k0 is.
  for (int i = 0; i < 20; ++i) CHECK(d.add(0.8, 3, false).empty());
  // Every disc deposited from now on, but the window still holds free rows.
  for (int i = 0; i < 4; ++i) CHECK(d.add(0.8, 0, false).empty());
  // Five rows without a free disc, k/k0 mean 0.8 after 0.8: settled.
  const std::string why = d.add(0.8, 0, false);
  CHECK(why.find("every disc deposited") != std::string::npos);
}

TEST_CASE("a run whose k/k0 still falls by more than the tolerance per window has not settled", "[settle]") {
  SettleDetector d(4, 0.02);
  double k = 1.0;
  for (int i = 0; i < 40; ++i) {
    k -= 0.01;  // 0.04 per window of 4 rows
    CHECK(d.add(k, 0, false).empty());
  }
  // Flat from here: settled once the window before is flat enough too.
  int rows = 0;
  while (d.add(k, 0, false).empty() && rows < 20) ++rows;
  CHECK(rows >= 3);
  CHECK(rows < 8);
}

TEST_CASE("a blockage held for a whole window settles the run; one open row in it does not", "[settle]") {
  SettleDetector d(3, 0.02);
  CHECK(d.add(0.5, 10, true).empty());
  CHECK(d.add(0.4, 10, false).empty());  // opened again
  CHECK(d.add(0.3, 10, true).empty());
  CHECK(d.add(0.3, 10, true).empty());
  CHECK(d.add(0.3, 10, true).find("blocked") != std::string::npos);
}

TEST_CASE("a run without k0 (k/k0 = nan) never settles on k/k0, and the detector restores its rows", "[settle]") {
  SettleDetector d(2, 0.02);
  for (int i = 0; i < 10; ++i) CHECK(d.add(std::nan(""), 0, false).empty());
  SettleDetector a(3, 0.02), b(3, 0.02);
  for (int i = 0; i < 5; ++i) a.add(0.7, 0, false);
  NamedArrays saved;
  a.save(saved, "settle.");
  b.restore(saved, "settle.");
  CHECK(a.add(0.7, 0, false) == b.add(0.7, 0, false));
  CHECK_FALSE(b.add(0.7, 0, false).empty());
  NamedArrays broken;
  CHECK_THROWS(b.restore(broken, "settle."));
}
