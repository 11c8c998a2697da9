#include "colloids/PairForces.h"

#include <algorithm>
#include <cmath>

namespace clogsim {

PairForces::PairForces(const Channel& channel, const DoubleYukawa& pair, const WallPotential& wall,
                       double externalForce)
    : channel_(channel), pair_(pair), wall_(wall), externalForce_(externalForce) {
  const int lx = channel.box().lx, ly = channel.box().ly;
  const double cut = pair_.cutoff();
  ccx_ = std::max(1, static_cast<int>(lx / cut));
  ccy_ = std::max(1, static_cast<int>(ly / cut));
  brute_ = ccy_ < 3 || (!channel.walls() && ccx_ < 3);
}

void PairForces::compute(const Colloids& c, std::vector<double>& fx, std::vector<double>& fy) {
  const std::size_t n = c.size();
  fx.assign(n, 0.0);
  fy.assign(n, 0.0);
  pairs(c, fx, fy);
  if (externalForce_ != 0.0)
    for (std::size_t i = 0; i < n; ++i) fy[i] += externalForce_;
  if (channel_.walls()) {
    const double reach = wall_.reach();
    for (std::size_t i = 0; i < n; ++i) {
      const double h0 = channel_.wallDistance(c.x[i], 0), h1 = channel_.wallDistance(c.x[i], 1);
      if (h0 < reach) fx[i] += wall_.force(h0);
      if (h1 < reach) fx[i] -= wall_.force(h1);
    }
  }
}

void PairForces::pairs(const Colloids& c, std::vector<double>& fx, std::vector<double>& fy) {
  const std::size_t n = c.size();
  auto pairForce = [&](std::size_t i, std::size_t j) {
    double dx, dy;
    channel_.separation(c.x[i], c.y[i], c.x[j], c.y[j], dx, dy);
    const double f = pair_.forceOverR(dx * dx + dy * dy);
    fx[i] += f * dx;
    fy[i] += f * dy;
  };
  if (brute_) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) pairForce(i, j);
    return;
  }
  const double wx = channel_.lx() / ccx_, wy = channel_.ly() / ccy_;
  const bool walls = channel_.walls();
  head_.assign(static_cast<std::size_t>(ccx_) * ccy_, -1);
  next_.resize(n);
  auto cellOf = [&](std::size_t i, int& cx, int& cy) {
    cx = std::clamp(static_cast<int>(c.x[i] / wx), 0, ccx_ - 1);
    cy = std::clamp(static_cast<int>(c.y[i] / wy), 0, ccy_ - 1);
  };
  for (std::size_t i = n; i-- > 0;) {  // reverse: lists come out in index order
    int cx, cy;
    cellOf(i, cx, cy);
    const std::size_t k = static_cast<std::size_t>(cy) * ccx_ + cx;
    next_[i] = head_[k];
    head_[k] = static_cast<int>(i);
  }
  for (std::size_t i = 0; i < n; ++i) {
    int cx, cy;
    cellOf(i, cx, cy);
    for (int ddy = -1; ddy <= 1; ++ddy) {
      const int ny = (cy + ddy + ccy_) % ccy_;
      for (int ddx = -1; ddx <= 1; ++ddx) {
        int nx = cx + ddx;
        if (walls || ccx_ < 3) {
          if (nx < 0 || nx >= ccx_) continue;
        } else {
          nx = (nx + ccx_) % ccx_;
        }
        for (int j = head_[static_cast<std::size_t>(ny) * ccx_ + nx]; j >= 0; j = next_[j])
          if (static_cast<std::size_t>(j) != i) pairForce(i, static_cast<std::size_t>(j));
      }
    }
  }
}

double PairForces::energy(const Colloids& c) const {
  double e = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    for (std::size_t j = i + 1; j < c.size(); ++j)
      e += pair_.energy(std::sqrt(channel_.distance2(c.x[i], c.y[i], c.x[j], c.y[j])));
    if (channel_.walls()) e += wall_.energy(channel_.wallDistance(c.x[i], 0)) + wall_.energy(channel_.wallDistance(c.x[i], 1));
  }
  return e;
}

}  // namespace clogsim
