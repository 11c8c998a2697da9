#include "deposits/DepositMap.h"

#include <cmath>

namespace clogsim {

DepositMapFields DepositMap::compute(const Colloids& c, const DepositSummary& d) const {
  DepositMapFields f;
  f.nx = channel_.box().lx;
  f.ny = channel_.box().ly;
  const int fx = f.nx * kSub, fy = f.ny * kSub;  // sub-points along x and y
  const double h = 1.0 / kSub;
  // 1: covered by a free disc, 2: by a deposited one (wins over 1).
  std::vector<unsigned char> mark(static_cast<std::size_t>(fx) * fy, 0);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const unsigned char value = d.state.size() == c.size() && d.state[i] != DepositState::Free ? 2 : 1;
    const double r = c.radius[i], r2 = r * r;
    const int a0 = static_cast<int>(std::floor((c.x[i] - r) / h - 0.5)) - 1;
    const int a1 = static_cast<int>(std::ceil((c.x[i] + r) / h - 0.5)) + 1;
    const int b0 = static_cast<int>(std::floor((c.y[i] - r) / h - 0.5)) - 1;
    const int b1 = static_cast<int>(std::ceil((c.y[i] + r) / h - 0.5)) + 1;
    for (int a = a0; a <= a1; ++a) {
      int ia = a;
      if (channel_.walls()) {
        if (ia < 0 || ia >= fx) continue;
      } else {
        ia = ((ia % fx) + fx) % fx;
      }
      const double dx = (a + 0.5) * h - c.x[i];
      for (int b = b0; b <= b1; ++b) {
        const double dy = (b + 0.5) * h - c.y[i];
        if (dx * dx + dy * dy > r2) continue;
        const int ib = ((b % fy) + fy) % fy;
        unsigned char& m = mark[static_cast<std::size_t>(ib) * fx + ia];
        if (value > m) m = value;
      }
    }
  }
  const std::size_t cells = static_cast<std::size_t>(f.nx) * f.ny;
  f.occupancy.assign(cells, 0.0);
  f.colloidOccupancy.assign(cells, 0.0);
  const double w = 1.0 / (kSub * kSub);
  for (int b = 0; b < fy; ++b)
    for (int a = 0; a < fx; ++a) {
      const unsigned char m = mark[static_cast<std::size_t>(b) * fx + a];
      if (!m) continue;
      const std::size_t cell = static_cast<std::size_t>(b / kSub) * f.nx + static_cast<std::size_t>(a / kSub);
      f.colloidOccupancy[cell] += w;
      if (m == 2) f.occupancy[cell] += w;
    }
  return f;
}

}  // namespace clogsim
