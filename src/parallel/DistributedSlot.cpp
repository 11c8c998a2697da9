#include "parallel/DistributedSlot.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "colloids/SphereInsertion.h"
#include "core/Errors.h"
#include "core/StopSignal.h"
#include "parallel/MpiWorld.h"
#include "sim/SlotSystem.h"
#include "solvent/WallFiller.h"

namespace clogsim {
namespace {

constexpr std::size_t kFields = 7;  // a particle on the wire: x, y, z, vx, vy, vz, id
// In p_.cell: the particle leaves for the cell of row iy and layer iz, iy * layers + iz in the low bits.
constexpr std::uint32_t kLeaving = kSkipCell;

int haloRowsOf(const Config& c) {
  const bool walls = c.box.walls() || c.box.zBoundary == XBoundary::Walls;
  const bool mirror = walls && c.solvent.virtualWallParticles && c.solvent.wallFill == WallFill::Mirror;
  return mirror ? mirrorRowsUsed(c.solvent.wallMirrorRows, c.box.ly) : 0;
}

int layersOf(const Config& c) { return Slot(slotBoxOf(c)).layers(); }

}  // namespace

void DistributedSlot::checkDecomposition(const Config& config, int ranks) {
  chooseLayout(config, ranks, haloRowsOf(config), true, layersOf(config));
}

DistributedSlot::DistributedSlot(const Config& config, double g, int)
    : config_(config),
      slot_(slotBoxOf(config)),
      params_(config.solvent),
      g_(g),
      seed_(config.run.seed),
      rule_(slot_, config.solvent, config.run.seed),
      layout_(chooseLayout(config, mpi::size(), haloRowsOf(config), true, slot_.layers())),
      slabs_(config.box.ly, layout_.y),
      layers_(slot_.layers(), layout_.z),
      rank_(mpi::rank()),
      size_(mpi::size()),
      ly_(config.box.ly),
      ncx_(slot_.columns()),
      ncz_(slot_.layers()) {
  ry_ = rank_ / layout_.z;
  rz_ = rank_ % layout_.z;
  yLower_ = rankAt(slabs_.left(ry_), rz_);
  yUpper_ = rankAt(slabs_.right(ry_), rz_);
  zLower_ = rankAt(ry_, layers_.left(rz_));
  zUpper_ = rankAt(ry_, layers_.right(rz_));
  rowBegin_ = slabs_.begin(ry_);
  rowEnd_ = slabs_.end(ry_);
  layerBegin_ = layers_.begin(rz_);
  layerEnd_ = layers_.end(rz_);
  if (layout_.y > 1) {
    halo_ = haloRowsOf(config);
    band0_ = rowBegin_ - halo_;
    bandRows_ = rowEnd_ - rowBegin_ + 2 * halo_;
  } else {  // one rank holds every row; the mirror's rows wrap inside them
    band0_ = 0;
    bandRows_ = ly_;
  }
  const std::size_t cells = static_cast<std::size_t>(ncx_) * static_cast<std::size_t>(bandRows_) *
                            static_cast<std::size_t>(layerEnd_ - layerBegin_);
  for (auto& s : sums_) s.assign(cells, SlotCellSums{0, 0, 0, 0, 0});
  rot_.resize(cells);
  for (int iz = layerBegin_; iz < layerEnd_; ++iz)
    for (int ix = 0; ix < ncx_; ++ix)
      if (slot_.wallCut(ix, iz)) wallColumns_.emplace_back(ix, iz);
  if (!config.colloids.enabled()) return;
  md_ = std::make_unique<SphereDynamics>(slot_, params_, config.colloids, g);
  if (size_ > 1)
    md_->setSumReduction([this](std::int64_t* values, std::size_t n) { forceSums_(values, n); });
}

int DistributedSlot::startOwner(double y, double z) const {
  // The shifted cell of a fixed row (layer) is that row (layer) or the next: a neighbour's at most.
  const int row = std::clamp(static_cast<int>(y), 0, ly_ - 1);
  const int layer = std::clamp(static_cast<int>(z), 0, ncz_ - 1);
  return rankAt(slabs_.ownerOfRow(row), layers_.ownerOfRow(layer));
}

void DistributedSlot::append(const double* f) {
  p_.x.push_back(f[0]);
  p_.y.push_back(f[1]);
  p_.z.push_back(f[2]);
  p_.vx.push_back(f[3]);
  p_.vy.push_back(f[4]);
  p_.vz.push_back(f[5]);
  p_.cell.push_back(0);
  id_.push_back(static_cast<std::uint32_t>(f[6]));
}

DistributedSlot::DistributedSlot(const Config& config, double g) : DistributedSlot(config, g, 0) {
  total_ = initialParticleCount3(slot_.box(), params_);
  std::unique_ptr<SolventRelocation3> relocation;
  if (md_) {  // as SlotSystem: the spheres, then the solvent moved out of their shells
    spheres_ = insertSpheres(slot_, params_, config.colloids, seed_);
    relocation = std::make_unique<SolventRelocation3>(slot_, seed_, spheres_, md_->solventRepulsion().reach());
  }
  // The net momentum over every particle in id order, as one process sums it;
  // then the particles of this rank's rows, made again.
  double m[3] = {0.0, 0.0, 0.0}, r[3], v[3];
  for (std::size_t i = 0; i < total_; ++i) {
    initialParticle3(slot_, params_, seed_, static_cast<std::uint32_t>(i), r, v);
    for (int a = 0; a < 3; ++a) m[a] += v[a];
  }
  const double n = static_cast<double>(total_);
  const bool clean = config.flow.initialFlow == InitialFlow::Poiseuille;
  const double nu = analyticNu3d(params_);
  for (std::size_t i = 0; i < total_; ++i) {
    const auto id = static_cast<std::uint32_t>(i);
    initialParticle3(slot_, params_, seed_, id, r, v);
    if (relocation) relocation->place(id, r[0], r[1], r[2]);
    if (startOwner(r[1], r[2]) != rank_) continue;
    double f[kFields] = {r[0], r[1], r[2], v[0] - m[0] / n, v[1] - m[1] / n, v[2] - m[2] / n, static_cast<double>(i)};
    if (clean) f[4] += SlotSystem::cleanFlowVelocity(slot_, f[0], f[2], g_, nu);  // SlotSystem::startOnCleanFlow's
    append(f);
  }
  if (clean) SlotSystem::startSpheresOnCleanFlow(slot_, spheres_, g_, nu);
}

namespace {
// Rank 0's spheres on every rank.
void broadcastSpheres(Spheres& s) {
  for (auto* a : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.fx, &s.fy, &s.fz, &s.mass, &s.radius})
    mpi::broadcastArray(*a);
  mpi::broadcastArray(s.state);
  mpi::broadcastArray(s.id);
  mpi::broadcastArray(s.attachStep);
}
}  // namespace

DistributedSlot::DistributedSlot(const Config& config, double g, const SolventParticles3* saved,
                                 const Spheres* spheres, std::uint64_t step)
    : DistributedSlot(config, g, 0) {
  step_ = step;
  if (md_) {
    if (rank_ == 0) spheres_ = *spheres;
    broadcastSpheres(spheres_);
    if (spheres_.size() != static_cast<std::size_t>(config.colloids.count))
      throw ConfigError("the saved slot holds " + std::to_string(spheres_.size()) + " spheres, its config " +
                        std::to_string(config.colloids.count));
  }
  if (rank_ == 0 && !saved) throw std::logic_error("DistributedSlot: rank 0 needs the saved particles");
  if (rank_ == 0) total_ = saved->size();
  std::vector<std::size_t> totals{total_};
  mpi::broadcastArray(totals);
  total_ = totals[0];
  // Rank 0 sends each rank its particles, one rank's at a time (id = the saved index).
  const std::vector<double> mine = mpi::scatterRecords(
      rank_ == 0 ? saved->size() : 0, kFields, [&](std::size_t i) { return startOwner(saved->y[i], saved->z[i]); },
      [&](std::size_t i, double* f) {
        f[0] = saved->x[i], f[1] = saved->y[i], f[2] = saved->z[i];
        f[3] = saved->vx[i], f[4] = saved->vy[i], f[5] = saved->vz[i], f[6] = static_cast<double>(i);
      });
  p_.x.reserve(mine.size() / kFields);
  for (std::size_t j = 0; j < mine.size(); j += kFields) append(&mine[j]);
}

void DistributedSlot::step() {
  mpi::injectedFailure(step_);
  const GridShift3 s = slotGridShift(params_, seed_, step_);
  clock_.start();
  if (md_) sphereMd();
  clock_.lap(kSpheres);
  streamAndBin(s);
  clock_.lap(kStreamBin);
  migrate();
  clock_.lap(kMigrate);
  exchangeHalo();
  clock_.lap(kHalo);
  cellRotations();
  clock_.lap(kCells);
  rotateAndZero();
  clock_.lap(kRotate);
  ++step_;
  if (params_.sortInterval > 0 && step_ % static_cast<std::uint64_t>(params_.sortInterval) == 0) {
    sortLocal();
    clock_.lap(kSort);
  }
}

void DistributedSlot::streamAndBin(const GridShift3& s) {
  constexpr std::size_t kBlock = kSlotBlock;
  const std::size_t n = p_.size();
  const std::uint8_t* held = md_ ? nearFlags_.data() : nullptr;  // moved by the MD already
  const double dt = params_.dt, g = g_;
#pragma omp parallel for schedule(static, 1)
  for (int k = 0; k < kChunks; ++k) {
    std::size_t b, e;
    Srd3dSolvent::chunkRange(k, n, b, e);
    SlotCellSums* sums = sums_[k].data();
    std::vector<std::uint32_t>& leaving = leaving_[k];
    leaving.clear();
    std::uint8_t flags[kBlock];
    for (std::size_t b0 = b; b0 < e; b0 += kBlock) {
      const std::size_t len = std::min(kBlock, e - b0);
      streamSlotBlock(slot_, p_.x.data() + b0, p_.y.data() + b0, p_.z.data() + b0, p_.vx.data() + b0,
                      p_.vy.data() + b0, p_.vz.data() + b0, len, dt, g, flags, held ? held + b0 : nullptr);
      // The cells first (a loop without branches), then the sums in particle order.
      std::uint32_t* cell = p_.cell.data();
      for (std::size_t i = b0; i < b0 + len; ++i) {
        int ix, iy, iz;
        slot_.shiftedCell(p_.x[i], p_.y[i], p_.z[i], s, ix, iy, iz);
        const bool mine = iy >= rowBegin_ && iy < rowEnd_ && ownsLayer(iz);
        // A leaver keeps its row and layer, for migrate().
        cell[i] = mine ? static_cast<std::uint32_t>(bandCell(ix, iy, iz))
                       : kLeaving | static_cast<std::uint32_t>(iy * ncz_ + iz);
      }
      for (std::size_t i = b0; i < b0 + len; ++i)
        if (cell[i] & kLeaving) leaving.push_back(static_cast<std::uint32_t>(i));
      binSlotBlock(true, sums, cell + b0, p_.vx.data() + b0, p_.vy.data() + b0, p_.vz.data() + b0, len);
    }
  }
}

std::vector<double> DistributedSlot::sendTo(const std::vector<double>& out, int to, int from, int tag) {
  messages_ += 2;
  bytes_ += sizeof(long long) + out.size() * sizeof(double);
  return mpi::sendReceive(out, to, from, tag);
}

void DistributedSlot::migrate() {
  std::vector<std::uint32_t> leaving;
  for (const auto& l : leaving_) leaving.insert(leaving.end(), l.begin(), l.end());  // ascending
  if (leaving.empty() && size_ == 1) return;
  // Along y first (to the row slab's owner, in this layer slab); a particle
  // only changing layer slabs goes along z at once.
  std::vector<double> yLower, yUpper, zLower, zUpper;
  for (const std::uint32_t i : leaving) {
    const auto code = static_cast<int>(p_.cell[i] & ~kLeaving);
    const int ry = slabs_.ownerOfRow(code / ncz_), rz = layers_.ownerOfRow(code % ncz_);
    const double f[kFields] = {p_.x[i], p_.y[i], p_.z[i], p_.vx[i], p_.vy[i], p_.vz[i], static_cast<double>(id_[i])};
    std::vector<double>& out = ry != ry_ ? slabs_.towards(ry_, ry, yLower, yUpper, id_[i], p_.y[i])
                                         : layers_.towards(rz_, rz, zLower, zUpper, id_[i], p_.z[i], 'z');
    out.insert(out.end(), f, f + kFields);
  }
  // The leavers' places are filled from the end: the order of a rank's
  // particles does not matter (exact sums; the ids keep the outputs' order).
  std::size_t n = p_.size();
  for (auto it = leaving.rbegin(); it != leaving.rend(); ++it) {
    const std::size_t i = *it, last = --n;
    for (auto* a : {&p_.x, &p_.y, &p_.z, &p_.vx, &p_.vy, &p_.vz}) (*a)[i] = (*a)[last];
    p_.cell[i] = p_.cell[last];
    id_[i] = id_[last];
  }
  p_.resize(n);
  id_.resize(n);
  migrated_ += leaving.size();
  if (size_ == 1) return;
  const GridShift3 s = slotGridShift(params_, seed_, step_);
  if (layout_.y > 1) {
    const std::vector<double> onward = exchangeAlong(true, yLower, yUpper, s);
    for (std::size_t j = 0; j < onward.size(); j += kFields) {
      const double z = onward[j + 2];
      int ix, iy, iz;
      slot_.shiftedCell(onward[j], onward[j + 1], z, s, ix, iy, iz);
      std::vector<double>& out = layers_.towards(rz_, layers_.ownerOfRow(iz), zLower, zUpper,
                                                 static_cast<std::uint32_t>(onward[j + 6]), z, 'z');
      out.insert(out.end(), onward.begin() + static_cast<std::ptrdiff_t>(j),
                 onward.begin() + static_cast<std::ptrdiff_t>(j + kFields));
    }
  }
  if (layout_.z > 1 && !exchangeAlong(false, zLower, zUpper, s).empty())
    throw std::logic_error("DistributedSlot: a particle arrived along z for another rank's layers");
}

std::vector<double> DistributedSlot::exchangeAlong(bool alongY, const std::vector<double>& toLower,
                                                   const std::vector<double>& toUpper, const GridShift3& s) {
  const int lower = alongY ? yLower_ : zLower_, upper = alongY ? yUpper_ : zUpper_;
  const int tag = alongY ? 110 : 150;
  const std::vector<double> fromUpper = sendTo(toLower, lower, upper, tag);
  const std::vector<double> fromLower = sendTo(toUpper, upper, lower, tag + 10);
  std::vector<double> onward;
  p_.x.reserve(p_.size() + (fromLower.size() + fromUpper.size()) / kFields);
  for (const std::vector<double>* in : {&fromLower, &fromUpper})
    for (std::size_t j = 0; j < in->size(); j += kFields) {
      const double* f = &(*in)[j];
      int ix, iy, iz;
      slot_.shiftedCell(f[0], f[1], f[2], s, ix, iy, iz);
      if (!ownsLayer(iz)) {  // arrived in its row slab, bound for another layer slab
        onward.insert(onward.end(), f, f + kFields);
        continue;
      }
      append(f);
      binArrived(p_.size() - 1, s);
    }
  return onward;
}

void DistributedSlot::binArrived(std::size_t i, const GridShift3& s) {
  int ix, iy, iz;
  slot_.shiftedCell(p_.x[i], p_.y[i], p_.z[i], s, ix, iy, iz);
  if (iy < rowBegin_ || iy >= rowEnd_ || !ownsLayer(iz))
    throw std::logic_error("DistributedSlot: a particle arrived on rank " + std::to_string(rank_) +
                           " for another rank's cell (row " + std::to_string(iy) + ", layer " + std::to_string(iz) + ")");
  p_.cell[i] = static_cast<std::uint32_t>(bandCell(ix, iy, iz));
  binSlotBlock(true, sums_[0].data(), &p_.cell[i], &p_.vx[i], &p_.vy[i], &p_.vz[i], 1);
}

void DistributedSlot::sphereMd() {
  // This rank's near particles only: the spheres' sums over them are added
  // over the ranks inside the MD (SphereDynamics::setSumReduction).
  md_->beginInterval(spheres_);
  md_->collectNear(p_, nearFlags_, nearIndex_);
  md_->integrate(spheres_, p_, nearIndex_, static_cast<std::int64_t>(step_) * config_.colloids.mdSteps);
}

void DistributedSlot::exchangeHalo() {
  if (halo_ == 0 || wallColumns_.empty() || layout_.y == 1) return;
  // The wall-cut cells of this rank's first halo_ rows go down (they are the
  // left neighbour's upper halo), those of its last halo_ rows up.
  auto pack = [&](int row0) {
    std::vector<double> out;
    for (int r = row0; r < row0 + halo_; ++r)
      for (const auto& [ix, iz] : wallColumns_) {
        const SlotCellSums t = cellTotal(bandCell(ix, r, iz));
        out.insert(out.end(), {t.n, t.px, t.py, t.pz, t.v2});
      }
    return out;
  };
  auto unpack = [&](const std::vector<double>& in, int row0) {
    if (in.size() != static_cast<std::size_t>(halo_) * wallColumns_.size() * 5)
      throw std::logic_error("DistributedSlot: a halo of the wrong size arrived");
    std::size_t j = 0;
    for (int r = row0; r < row0 + halo_; ++r)
      for (const auto& [ix, iz] : wallColumns_) {
        const std::size_t c = bandCell(ix, r, iz);
        sums_[0][c] = {in[j], in[j + 1], in[j + 2], in[j + 3], in[j + 4]};
        for (int k = 1; k < kChunks; ++k) sums_[k][c] = SlotCellSums{0, 0, 0, 0, 0};
        j += 5;
      }
  };
  const std::vector<double> fromRight = sendTo(pack(rowBegin_), yLower_, yUpper_, 130);
  const std::vector<double> fromLeft = sendTo(pack(rowEnd_ - halo_), yUpper_, yLower_, 140);
  unpack(fromRight, rowEnd_);
  unpack(fromLeft, rowBegin_ - halo_);
}

void DistributedSlot::cellRotations() {
  rule_.beginStep(step_);
  const int rows = rowEnd_ - rowBegin_, w = mirrorRowsUsed(params_.wallMirrorRows, ly_);
  const auto lines = static_cast<std::ptrdiff_t>(rows) * (layerEnd_ - layerBegin_);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t line = 0; line < lines; ++line) {
    const int iy = rowBegin_ + static_cast<int>(line % rows), iz = layerBegin_ + static_cast<int>(line / rows);
    for (int ix = 0; ix < ncx_; ++ix) {
      const std::size_t c = bandCell(ix, iy, iz);
      const SlotCellSums t = cellTotal(c);
      if (t.n == 0.0) continue;
      SlotCellSums ref{0, 0, 0, 0, 0};
      if (rule_.needsReference(ix, iz))  // the same column and layer, the rows on either side
        for (int d = -w; d <= w; ++d)
          if (d != 0) ref += cellTotal(bandCell(ix, ((iy + d) % ly_ + ly_) % ly_, iz));
      rot_[c] = rule_.rotation(t, ref, ix, iy, iz);
    }
  }
}

void DistributedSlot::rotateAndZero() { rotateAndZeroSums(p_, rot_.data(), sums_, kChunks, rot_.size()); }

void DistributedSlot::sortLocal() {
  // A stable counting sort by fixed cell, rows of the band outermost: nearby
  // particles together in memory. The order changes nothing else (exact
  // sums; the outputs follow the ids).
  const std::size_t n = p_.size();
  const int lx = slot_.box().lx, lz = slot_.box().lz;
  const std::size_t keys = static_cast<std::size_t>(bandRows_ + 2) * lz * lx;
  std::vector<std::uint32_t> start(keys + 1, 0), order(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int ix = std::clamp(static_cast<int>(p_.x[i]), 0, lx - 1), iz = std::clamp(static_cast<int>(p_.z[i]), 0, lz - 1);
    int row = std::clamp(static_cast<int>(p_.y[i]), 0, ly_ - 1) - band0_ + 1;  // a fixed row may lie one below the band
    row += row < 0 ? ly_ : 0;
    row -= row >= ly_ ? ly_ : 0;
    row = std::min(row, bandRows_ + 1);
    p_.cell[i] = static_cast<std::uint32_t>((static_cast<std::size_t>(row) * lz + iz) * lx + ix);
    ++start[p_.cell[i] + 1];
  }
  for (std::size_t k = 0; k < keys; ++k) start[k + 1] += start[k];
  for (std::size_t i = 0; i < n; ++i) order[start[p_.cell[i]]++] = static_cast<std::uint32_t>(i);
  std::vector<double> scratch(n);
  const auto sn = static_cast<std::ptrdiff_t>(n);
  for (auto* a : {&p_.x, &p_.y, &p_.z, &p_.vx, &p_.vy, &p_.vz}) {
    const std::vector<double>& from = *a;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t j = 0; j < sn; ++j) scratch[j] = from[order[j]];
    a->swap(scratch);
  }
  std::vector<std::uint32_t> ids(n);
  for (std::size_t j = 0; j < n; ++j) ids[j] = id_[order[j]];
  id_.swap(ids);
}

SlotFlow DistributedSlot::flow() {
  const ExactMoments m = slotMoments(p_);
  std::vector<std::int64_t> v{m.n, m.vx, m.vy, m.v2};
  mpi::sumToRoot(v);
  ExactMoments all;
  all.n = v[0], all.vx = v[1], all.vy = v[2], all.v2 = v[3];
  return slotFlowOf(all, params_.mass);
}

SlotFieldRegion DistributedSlot::fieldPiece(int ry, int rz) const {
  SlotFieldRegion r;
  r.row0 = slabs_.begin(ry);
  r.rows = slabs_.end(ry) - r.row0;
  r.layer0 = layers_.begin(rz);
  r.layers = std::min(layers_.end(rz), config_.box.lz) - r.layer0;  // the shifted grid has one more with walls
  return r;
}

std::vector<SlotFieldRegion> DistributedSlot::fieldPieces() const {
  std::vector<SlotFieldRegion> all;
  for (int r = 0; r < size_; ++r) all.push_back(fieldPiece(r / layout_.z, r % layout_.z));
  return all;
}

SlotFieldRegion DistributedSlot::fieldRegion(const SlotBox& box) const {
  SlotFieldRegion r = SlotFieldRegion::whole(box);
  if (size_ == 1) return r;
  if (layout_.y > 1) r.row0 = rowBegin_ - 1, r.rows = rowEnd_ - rowBegin_ + 2;
  if (layout_.z > 1) r.layer0 = layerBegin_ - 1, r.layers = layerEnd_ - layerBegin_ + 2;
  if (r.rows > box.ly || (!box.wallsZ && r.layers > box.lz))
    throw ConfigError("the slot is too short for field pieces of " + std::to_string(size_) +
                      " ranks: each needs a row and a layer to spare");
  return r;
}

void DistributedSlot::foldFieldMargins(SlotFieldAverager& a) {
  const SlotFieldRegion reg = a.region();
  const SlotFieldBlocks& blocks = a.blocks();
  // Along y over every layer of the region, then along z over every row:
  // a corner's sums reach the diagonal neighbour in two hops.
  for (const bool alongY : {true, false}) {
    if ((alongY ? layout_.y : layout_.z) < 2) continue;
    auto slice = [&](int k) {  // row (along y) or layer k of the region, its whole extent in the other
      SlotFieldRegion b = reg;
      if (alongY) b.row0 = reg.row0 + k, b.rows = 1;
      else b.layer0 = reg.layer0 + k, b.layers = 1;
      return b;
    };
    const int n = alongY ? reg.rows : reg.layers;
    const SlotFieldRegion lowerMargin = slice(0), upperMargin = slice(n - 1), first = slice(1), last = slice(n - 2);
    std::vector<double> toLower, toUpper;
    a.forEachSum([&](std::vector<double>& sums) {
      const std::vector<double> lo = blocks.take(sums, lowerMargin), hi = blocks.take(sums, upperMargin);
      toLower.insert(toLower.end(), lo.begin(), lo.end());
      toUpper.insert(toUpper.end(), hi.begin(), hi.end());
    });
    std::vector<double> fromLower(toLower.size()), fromUpper(toUpper.size());
    mpi::exchangeWithNeighbours(toLower.data(), toUpper.data(), fromLower.data(), fromUpper.data(),
                                toLower.size() * sizeof(double), alongY ? yLower_ : zLower_,
                                alongY ? yUpper_ : zUpper_);
    // The lower neighbour's upper margin is my first row (layer), the upper one's lower margin my last.
    const std::size_t per = toLower.size() / std::size(SlotFieldAverager::kSumNames);
    std::size_t at = 0;
    const std::vector<double> zeros(per, 0.0);
    a.forEachSum([&](std::vector<double>& sums) {
      blocks.put(sums, lowerMargin, zeros);
      blocks.put(sums, upperMargin, zeros);
      for (const auto& [block, in] : {std::pair{first, &fromLower}, std::pair{last, &fromUpper}}) {
        std::vector<double> v = blocks.take(sums, block);
        for (std::size_t i = 0; i < per; ++i) v[i] += (*in)[at + i];
        blocks.put(sums, block, v);
      }
      at += per;
    });
  }
}

void DistributedSlot::writeFields(SlotFieldAverager& a, const SlotFieldOutput& out, double mass) {
  if (size_ == 1) {
    SlotStepper::writeFields(a, out, mass);
    return;
  }
  foldFieldMargins(a);
  const SlotFieldRegion piece = fieldPiece(ry_, rz_);
  std::string error;
  try {
    out.piece(a.average(mass, &piece), step_, rank_);
  } catch (const IoError& e) {
    error = e.what();
  }
  // Every rank fails together (no .pvti names a missing piece), with one message.
  mpi::failTogether(error, "another rank could not write its piece of " + out.path(step_));
  if (rank_ == 0) out.pieces(step_, fieldPieces());
}

NamedArrays DistributedSlot::savedFields(SlotFieldAverager& a) {
  if (size_ == 1) return SlotStepper::savedFields(a);
  foldFieldMargins(a);
  NamedArrays acc;
  const std::vector<SlotFieldRegion> pieces = fieldPieces();
  const SlotBox box = slotBoxOf(config_);
  const SlotFieldBlocks whole(box, SlotFieldRegion::whole(box));
  int k = 0;
  a.forEachSum([&](std::vector<double>& sums) {
    const std::vector<double> all = mpi::gatherToRoot(a.blocks().take(sums, pieces[static_cast<std::size_t>(rank_)]));
    const char* name = SlotFieldAverager::kSumNames[k++];
    if (rank_ != 0) return;
    std::vector<double>& grid = acc[name];
    grid.assign(static_cast<std::size_t>(box.lx) * box.ly * box.lz, 0.0);
    auto from = all.begin();
    for (const SlotFieldRegion& p : pieces) {
      const auto n = static_cast<std::ptrdiff_t>(static_cast<std::size_t>(box.lx) * p.rows * p.layers);
      whole.put(grid, p, std::vector<double>(from, from + n));
      from += n;
    }
  });
  if (rank_ == 0) acc["slot_fields.samples"] = {static_cast<double>(a.samples())};
  return acc;
}

void DistributedSlot::restoreFields(SlotFieldAverager& a, const NamedArrays* saved) {
  if (size_ == 1) {
    SlotStepper::restoreFields(a, saved);
    return;
  }
  const SlotBox box = slotBoxOf(config_);
  std::string refused = rank_ == 0 ? SlotFieldAverager::savedProblem(*saved, box) : "";
  mpi::broadcastBytes(refused);
  if (!refused.empty()) throw std::runtime_error(refused);
  std::vector<double> samples = rank_ == 0 ? saved->at("slot_fields.samples") : std::vector<double>{};
  mpi::broadcastArray(samples);
  a.setSamples(static_cast<std::int64_t>(samples.at(0)));
  const std::vector<SlotFieldRegion> pieces = fieldPieces();
  std::vector<int> counts;
  for (const SlotFieldRegion& p : pieces) counts.push_back(box.lx * p.rows * p.layers);
  const SlotFieldBlocks whole(box, SlotFieldRegion::whole(box));
  int k = 0;
  a.forEachSum([&](std::vector<double>& sums) {
    std::vector<double> all;  // every rank's piece of the array, in rank order, on rank 0
    if (rank_ == 0)
      for (const SlotFieldRegion& p : pieces) {
        const std::vector<double> v = whole.take(saved->at(SlotFieldAverager::kSumNames[k]), p);
        all.insert(all.end(), v.begin(), v.end());
      }
    ++k;
    a.blocks().put(sums, pieces[static_cast<std::size_t>(rank_)], mpi::scatterFromRoot(all, counts));
  });
}

SolventIdBlock DistributedSlot::idBlock() const {
  const std::uint64_t per = SolventIdBlock::perRank(total_, size_);
  std::vector<std::vector<std::uint32_t>> to(static_cast<std::size_t>(size_));
  for (std::size_t i = 0; i < p_.size(); ++i) to[id_[i] / per].push_back(static_cast<std::uint32_t>(i));
  std::vector<double> out;
  out.reserve(p_.size() * kFields);
  std::vector<int> counts(to.size());
  for (std::size_t r = 0; r < to.size(); ++r) {
    for (const std::uint32_t i : to[r])
      out.insert(out.end(), {p_.x[i], p_.y[i], p_.z[i], p_.vx[i], p_.vy[i], p_.vz[i], static_cast<double>(id_[i])});
    counts[r] = static_cast<int>(to[r].size() * kFields);
  }
  const std::vector<double> in = mpi::allToAll(out, counts);
  std::vector<double>().swap(out);  // let the copy go before the block is built
  SolventIdBlock b = SolventIdBlock::of(total_, rank_, size_);
  b.expect(in.size() / kFields, rank_);
  for (auto* v : {&b.x, &b.y, &b.vx, &b.vy, &b.z, &b.vz}) v->resize(b.count);
  for (std::size_t j = 0; j < in.size(); j += kFields) {
    const auto i = static_cast<std::size_t>(in[j + 6]) - b.first;
    b.x[i] = in[j], b.y[i] = in[j + 1], b.z[i] = in[j + 2];
    b.vx[i] = in[j + 3], b.vy[i] = in[j + 4], b.vz[i] = in[j + 5];
  }
  return b;
}

int DistributedSlot::stopSignal() { return mpi::maxOverRanks(StopSignal::received()); }

std::vector<std::pair<std::string, double>> DistributedSlot::phaseSeconds() const {
  return {{"spheres (MD on this rank's near solvent)", clock_.seconds(kSpheres)},
          {"of which the sphere-force reductions, waiting included", forceSums_.seconds},
          {"stream + bin (one pass)", clock_.seconds(kStreamBin)},
          {"migrate", clock_.seconds(kMigrate)},
          {"wall halo", clock_.seconds(kHalo)},
          {"cell rotations + thermostat + virtual particles", clock_.seconds(kCells)},
          {"rotate", clock_.seconds(kRotate)},
          {"sort", clock_.seconds(kSort)}};
}

}  // namespace clogsim
