#include "DiscSet.h"

#include <stdexcept>
#include <string>

namespace clogsim::render {

void DiscSet::check() const {
  const std::size_t n = x.size();
  if (y.size() != n || radius.size() != n || state.size() != n)
    throw std::invalid_argument("disc set: " + std::to_string(n) + " x, " + std::to_string(y.size()) +
                                " y, " + std::to_string(radius.size()) + " radii and " +
                                std::to_string(state.size()) + " states");
  for (std::size_t i = 0; i < n; ++i)
    if (!(radius[i] > 0.0))
      throw std::invalid_argument("disc set: disc " + std::to_string(i) + " has radius " +
                                  std::to_string(radius[i]));
}

void SphereSet::check() const {
  discs.check();
  if (z.size() != discs.size())
    throw std::invalid_argument("sphere set: " + std::to_string(discs.size()) + " spheres and " +
                                std::to_string(z.size()) + " depths");
}

}  // namespace clogsim::render
