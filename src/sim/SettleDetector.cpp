#include "sim/SettleDetector.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace clogsim {

std::string SettleDetector::add(double kOverK0, int freeDiscs, bool blocked) {
  rows_.push_back({kOverK0, freeDiscs, blocked});
  while (static_cast<std::int64_t>(rows_.size()) > 2 * window_) rows_.pop_front();
  const auto w = static_cast<std::size_t>(window_);
  if (rows_.size() < w) return "";
  const std::size_t first = rows_.size() - w;
  bool allBlocked = true, noneFree = true;
  double last = 0.0;
  for (std::size_t i = first; i < rows_.size(); ++i) {
    allBlocked = allBlocked && rows_[i].blocked;
    noneFree = noneFree && rows_[i].free == 0;
    last += rows_[i].k / static_cast<double>(w);
  }
  std::ostringstream os;
  if (allBlocked) {
    os << "blocked in each of the last " << w << " rows";
    return os.str();
  }
  if (!noneFree || rows_.size() < 2 * w) return "";
  double before = 0.0;
  for (std::size_t i = 0; i < first; ++i) before += rows_[i].k / static_cast<double>(w);
  if (!(std::fabs(last - before) <= tolerance_)) return "";  // NaN k/k0 (no k0) never settles
  os.precision(4);
  os << "every disc deposited over the last " << w << " rows, mean k/k0 " << last << " after " << before;
  return os.str();
}

void SettleDetector::save(NamedArrays& out, const std::string& prefix) const {
  std::vector<double> k, f, b;
  for (const Row& r : rows_) {
    k.push_back(r.k);
    f.push_back(r.free);
    b.push_back(r.blocked ? 1.0 : 0.0);
  }
  out[prefix + "k"] = k;
  out[prefix + "free"] = f;
  out[prefix + "blocked"] = b;
}

void SettleDetector::restore(const NamedArrays& in, const std::string& prefix) {
  const auto k = in.find(prefix + "k"), f = in.find(prefix + "free"), b = in.find(prefix + "blocked");
  if (k == in.end() || f == in.end() || b == in.end() || k->second.size() != f->second.size() ||
      k->second.size() != b->second.size())
    throw std::runtime_error("checkpoint lacks the rows of '" + prefix + "*'");
  rows_.clear();
  for (std::size_t i = 0; i < k->second.size(); ++i)
    rows_.push_back({k->second[i], static_cast<int>(f->second[i]), b->second[i] != 0.0});
}

}  // namespace clogsim
