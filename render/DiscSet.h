#pragma once
// Colloidal discs (and the spheres of a 3-D slot) as plain numbers, for the
// views that draw them (FlowView, MicroscopeView, PerspectiveView): no file
// format, no VTK. Positions are simulation
// coordinates in a0: x across the capillary (walls at x = 0 and x = Lx), y
// along it (the flow direction, periodic).
#include <cstddef>
#include <vector>

namespace clogsim::render {

/// What a disc is doing, as the simulator's `state` point array says.
enum class DiscState : int {
  Free = 0,     ///< carried by the flow
  OnWall = 1,   ///< stuck on a wall
  Deposit = 2,  ///< in a cluster connected to a wall (not touching it itself)
};

struct DiscSet {
  std::vector<double> x;       ///< a0, across the capillary
  std::vector<double> y;       ///< a0, along the capillary
  std::vector<double> radius;  ///< a0
  std::vector<int> state;      ///< DiscState values; anything else is drawn as Free

  std::size_t size() const { return x.size(); }
  void add(double xi, double yi, double r, DiscState s) {
    x.push_back(xi);
    y.push_back(yi);
    radius.push_back(r);
    state.push_back(static_cast<int>(s));
  }
  /// Throws std::invalid_argument unless the four vectors have the same length and radii are > 0.
  void check() const;
};

/// Colloidal spheres of a 3-D slot (walls at x = 0, Lx and z = 0, Lz; y
/// along it): a DiscSet with the depth of each centre beside it.
struct SphereSet {
  DiscSet discs;          ///< x, y, radius and state of each sphere
  std::vector<double> z;  ///< a0, the depth of each centre

  std::size_t size() const { return discs.size(); }
  void add(double xi, double yi, double zi, double r, DiscState s) {
    discs.add(xi, yi, r, s);
    z.push_back(zi);
  }
  /// DiscSet::check() and one z per sphere (std::invalid_argument otherwise).
  void check() const;
};

}  // namespace clogsim::render
