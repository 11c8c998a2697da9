#include "deposits/DepositAnalysis.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace clogsim {

DepositAnalysis::DepositAnalysis(const Channel& channel, const ColloidParams& colloids)
    : channel_(channel), segments_(colloids.coverageSegments) {
  const DoubleYukawa pair = pairPotential(colloids);
  bondDistance_ = pair.bondDistance();
  touch_ = WallPotential(colloids.wall, 0.5 * colloids.diameter, colloids.epsCS, pair)
               .touchDistance();
}

DepositSummary DepositAnalysis::analyse(const Colloids& c) const {
  const std::size_t n = c.size();
  DepositSummary s;
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double b2 = bondDistance_ * bondDistance_;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (channel_.distance2(c.x[i], c.y[i], c.x[j], c.y[j]) >= b2) continue;
      ++s.bonds;
      const int a = find(static_cast<int>(i)), b = find(static_cast<int>(j));
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  std::vector<char> low(n, 0), high(n, 0);
  std::vector<int> size(n, 0);
  std::vector<char> rootLow(n, 0), rootHigh(n, 0);
  s.cluster.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (channel_.walls()) {
      // Touching a wall, or bound to the nearer one by a sticky wall.
      const bool stuck = c.state[i] == ColloidState::Wall;
      low[i] = (channel_.wallDistance(c.x[i], 0) < touch_) || (stuck && channel_.nearerWall(c.x[i]) == 0);
      high[i] = (channel_.wallDistance(c.x[i], 1) < touch_) || (stuck && channel_.nearerWall(c.x[i]) == 1);
    }
    const int r = find(static_cast<int>(i));
    s.cluster[i] = r;
    ++size[r];
    rootLow[r] |= low[i];
    rootHigh[r] |= high[i];
  }
  s.state.assign(n, DepositState::Free);
  for (std::size_t i = 0; i < n; ++i) {
    const int r = s.cluster[i];
    if (low[i] || high[i]) {
      s.state[i] = DepositState::OnWall;
      ++s.onWall;
    } else if (rootLow[r] || rootHigh[r]) {
      s.state[i] = DepositState::InDeposit;
    }
    if (s.state[i] != DepositState::Free) ++s.deposited;
    if (static_cast<std::size_t>(r) == i) {
      ++s.clusters;
      s.largestCluster = std::max(s.largestCluster, size[r]);
      if (rootLow[r] && rootHigh[r]) s.blocked = true;
    }
  }
  s.free = static_cast<int>(n) - s.deposited;
  s.openWidth = channel_.walls() ? openWidth(c, s.state) : std::nan("");
  // Coverage: shadow of each on-wall disc's diameter on a fine 1-D grid.
  const int fine = std::max(segments_, static_cast<int>(std::ceil(channel_.box().ly / 0.05)));
  const double ly = channel_.box().ly, w = ly / fine;
  for (int side = 0; side < 2; ++side) {
    std::vector<char> covered(static_cast<std::size_t>(fine), 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!(side == 0 ? low[i] : high[i])) continue;
      const double r = c.radius[i];
      const int b0 = static_cast<int>(std::floor((c.y[i] - r) / w)), b1 = static_cast<int>(std::floor((c.y[i] + r) / w));
      for (int b = b0; b <= b1; ++b) {
        const double centre = (b + 0.5) * w;
        if (std::fabs(centre - c.y[i]) <= r) covered[static_cast<std::size_t>(((b % fine) + fine) % fine)] = 1;
      }
    }
    std::vector<double>& cov = side == 0 ? s.coverageLow : s.coverageHigh;
    cov.assign(static_cast<std::size_t>(segments_), 0.0);
    std::vector<double> count(static_cast<std::size_t>(segments_), 0.0);
    for (int b = 0; b < fine; ++b) {
      const auto seg = static_cast<std::size_t>(std::min(segments_ - 1, static_cast<int>((b + 0.5) * w / ly * segments_)));
      cov[seg] += covered[static_cast<std::size_t>(b)];
      count[seg] += 1.0;
    }
    for (std::size_t k = 0; k < cov.size(); ++k) cov[k] = count[k] > 0 ? cov[k] / count[k] : 0.0;
  }
  return s;
}

double DepositAnalysis::openWidth(const Colloids& c, const std::vector<DepositState>& state) const {
  // Chords [x - w, x + w] of the deposited discs on each sampled line y_k,
  // w = sqrt(R^2 - (y_k - y)^2), then the widest uncovered stretch of [0, Lx]
  // on each line; the narrowest line wins.
  const int lines = channel_.box().ly * kOpenWidthLinesPerA0;
  const double dy = 1.0 / kOpenWidthLinesPerA0, lx = channel_.lx();
  std::vector<std::vector<std::pair<double, double>>> chords(static_cast<std::size_t>(lines));
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (state[i] == DepositState::Free) continue;
    const double r = c.radius[i];
    const int k0 = static_cast<int>(std::ceil((c.y[i] - r) / dy)), k1 = static_cast<int>(std::floor((c.y[i] + r) / dy));
    for (int k = k0; k <= k1; ++k) {
      const double d = k * dy - c.y[i], w2 = r * r - d * d;
      if (w2 <= 0.0) continue;
      const double w = std::sqrt(w2);
      chords[static_cast<std::size_t>(((k % lines) + lines) % lines)].emplace_back(c.x[i] - w, c.x[i] + w);
    }
  }
  double narrowest = lx;
  for (auto& line : chords) {
    std::sort(line.begin(), line.end());
    double reached = 0.0, widest = 0.0;
    for (const auto& [a, b] : line) {
      widest = std::max(widest, a - reached);
      reached = std::max(reached, b);
    }
    widest = std::max(widest, lx - reached);
    narrowest = std::min(narrowest, widest);
  }
  return std::max(0.0, narrowest);
}

}  // namespace clogsim
