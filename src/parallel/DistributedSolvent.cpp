#include "parallel/DistributedSolvent.h"

#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numeric>
#include <span>
#include <stdexcept>
#include <string>

#include "core/Errors.h"
#include "core/StopSignal.h"
#include "parallel/MpiWorld.h"
#include "sim/Integrator.h"
#include "sim/OutputSchedule.h"
#include "sim/State.h"

#ifdef CLOGSIM_HAVE_MPI
#include <mpi.h>
#endif

namespace clogsim {
namespace {
constexpr int kFields = 5;  // x, y, vx, vy, id of a migrating particle

// Appends particle i's record (x, y, vx, vy, id): what every exchange of particles moves.
void appendRecord(const SolventParticles& p, std::size_t i, std::uint32_t id, std::vector<double>& out) {
  out.insert(out.end(), {p.x[i], p.y[i], p.vx[i], p.vy[i], static_cast<double>(id)});
}
}  // namespace

int DistributedSolvent::haloRows(const Config& c) {
  const bool mirror = c.box.walls() && c.solvent.virtualWallParticles && c.solvent.wallFill == WallFill::Mirror;
  return mirror ? mirrorRowsUsed(c.solvent.wallMirrorRows, c.box.ly) : 0;
}

void DistributedSolvent::checkDecomposition(const Config& config, int ranks) {
  chooseLayout(config, ranks, haloRows(config), false, 1);  // slabs along y only
}

std::int64_t gridGatherInterval(const Config& c, bool catalyst) {
  std::int64_t g = 0;
  // The frames' flow view and Catalyst's fields channel average fields of their own.
  const bool draws = c.output.frameInterval > 0 || catalyst;
  for (const std::int64_t every : {c.output.frameInterval > 0 ? c.output.frameInterval : 0,
                                   catalyst ? c.output.catalystInterval : 0,
                                   draws ? c.output.fieldSampleInterval : 0})
    if (every > 0) g = std::gcd(g, every);
  return g;
}

DistributedSolvent::DistributedSolvent(const Config& config, bool catalyst, Shared)
    : config_(config),
      g_(bodyForce(config)),
      channel_(config.box),
      cells_(channel_),
      collision_(channel_, config.solvent),
      slabs_(config.box.ly, mpi::size()),
      rank_(mpi::rank()),
      size_(mpi::size()),
      total_(0),
      gridEvery_(gridGatherInterval(config, catalyst)) {
  checkDecomposition(config, size_);
  halo_ = size_ > 1 ? haloRows(config) : 0;
  if (size_ > 1) collision_.keepRows(slabs_.begin(rank_), slabs_.end(rank_), halo_);  // the slab's cells only
  if (!config.colloids.enabled()) return;
  // Replicated: every rank holds every colloid; its force sums are added over the ranks.
  md_ = std::make_unique<ColloidDynamics>(channel_, config.solvent, config.colloids, g_);
  if (size_ > 1)
    md_->setSumReduction([this](std::int64_t* values, std::size_t n) { counts_.colloidSums(values, n); });
}

DistributedSolvent::DistributedSolvent(const Config& config, FreshStart, bool catalyst)
    : DistributedSolvent(config, catalyst, Shared{}) {
  // Every rank makes the same discs and, of the initial solvent, the
  // particles whose unshifted row is in its slab, in id order: the state
  // rank 0 would have scattered, without anyone holding the whole.
  colloids_ = initialColloids(config);
  const InitialSolvent solvent(config, colloids_);
  total_ = solvent.size();
  if (total_ > 0xffffffffULL)
    throw ConfigError("an MPI run holds at most 2^32 - 1 solvent particles (their ids), this one " +
                      std::to_string(total_));
  const int ly = config.box.ly;
  double x, y, vx, vy;
  for (std::size_t i = 0; i < total_; ++i) {
    if (i % (1u << 20) == 0) StopSignal::checkStop("solvent fill");
    solvent.particle(static_cast<std::uint32_t>(i), x, y, vx, vy);
    if (slabs_.ownerOfRow(std::min(static_cast<int>(y), ly - 1)) != rank_) continue;
    p_.x.push_back(x), p_.y.push_back(y), p_.vx.push_back(vx), p_.vy.push_back(vy);
    id_.push_back(static_cast<std::uint32_t>(i));
  }
  p_.cell.resize(p_.size());
}

DistributedSolvent::DistributedSolvent(const Config& config, const State* whole, bool catalyst)
    : DistributedSolvent(config, catalyst, Shared{}) {
  if (rank_ == 0 && !whole) throw std::logic_error("DistributedSolvent: rank 0 needs the run's whole state");
  scatterSolvent(whole ? &whole->solvent : nullptr);
  p_.cell.resize(p_.size());
  std::vector<std::uint64_t> step{whole ? whole->step : 0};
  mpi::broadcastArray(step);
  startStep_ = step[0];
  if (md_) {
    if (whole) colloids_ = whole->colloids;
    Colloids& c = colloids_;
    for (auto* a : {&c.x, &c.y, &c.vx, &c.vy, &c.fx, &c.fy, &c.mass, &c.radius}) mpi::broadcastArray(*a);
    mpi::broadcastArray(c.state);
    mpi::broadcastArray(c.id);
    mpi::broadcastArray(c.attachStep);
  }
}

void DistributedSolvent::scatterSolvent(const SolventParticles* whole) {
  // Rank 0 sends each rank the particles whose unshifted row is in its slab
  // (after the first streaming they are at most one slab away from their
  // owner), in id order: no other rank ever holds the whole solvent.
  if (whole && (whole->size() > 0xffffffffULL || (size_ > 1 && whole->size() * kFields > 0x7fffffffULL)))
    throw ConfigError("an MPI run starts at most " + std::to_string(0x7fffffffULL / kFields) +
                      " solvent particles (the counts of its scatter from rank 0), this one " +
                      std::to_string(whole->size()));
  std::vector<std::uint64_t> total{whole ? whole->size() : 0};
  mpi::broadcastArray(total);
  total_ = total[0];
  const int ly = config_.box.ly;
  // One rank's records at a time from rank 0 (its peak: the whole state and one slab packed).
  const std::vector<double> in = mpi::scatterRecords(
      whole ? whole->size() : 0, kFields,
      [&](std::size_t i) { return slabs_.ownerOfRow(std::min(static_cast<int>(whole->y[i]), ly - 1)); },
      [&](std::size_t i, double* f) {
        f[0] = whole->x[i], f[1] = whole->y[i], f[2] = whole->vx[i], f[3] = whole->vy[i];
        f[4] = static_cast<double>(i);
      });
  const std::size_t n = in.size() / kFields;
  p_.resize(n);
  id_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double* f = &in[j * kFields];
    p_.x[j] = f[0], p_.y[j] = f[1], p_.vx[j] = f[2], p_.vy[j] = f[3];
    id_[j] = static_cast<std::uint32_t>(f[4]);
  }
}

SolventIdBlock DistributedSolvent::idBlock() const {
  const std::uint64_t per = SolventIdBlock::perRank(total_, size_);
  const std::vector<double> in =
      sendRecords(p_, &id_, [&](std::size_t i) { return static_cast<int>(id_[i] / per); });
  SolventIdBlock b = SolventIdBlock::of(total_, rank_, size_);
  b.expect(in.size() / kFields, rank_);
  for (auto* v : {&b.x, &b.y, &b.vx, &b.vy}) v->resize(b.count);
  for (std::size_t j = 0; j < in.size(); j += kFields) {
    const std::size_t i = static_cast<std::size_t>(in[j + 4]) - b.first;
    b.x[i] = in[j], b.y[i] = in[j + 1], b.vx[i] = in[j + 2], b.vy[i] = in[j + 3];
  }
  return b;
}

std::vector<double> DistributedSolvent::sendRecords(const SolventParticles& from,
                                                    const std::vector<std::uint32_t>* ids,
                                                    const std::function<int(std::size_t)>& dest) const {
  std::vector<std::vector<std::uint32_t>> to(static_cast<std::size_t>(size_));
  for (std::size_t i = 0; i < from.size(); ++i) to[static_cast<std::size_t>(dest(i))].push_back(static_cast<std::uint32_t>(i));
  std::vector<double> out;
  out.reserve(from.size() * kFields);
  std::vector<int> sendCounts(to.size());
  for (std::size_t r = 0; r < to.size(); ++r) {
    const std::size_t before = out.size();
    for (const std::uint32_t i : to[r]) appendRecord(from, i, ids ? (*ids)[i] : i, out);
    sendCounts[r] = static_cast<int>(out.size() - before);
  }
  return mpi::allToAll(out, sendCounts);
}

std::pair<std::uint32_t, std::uint32_t> DistributedSolvent::ownedCells() const {
  const int ncx = cells_.columns();
  return {static_cast<std::uint32_t>(slabs_.begin(rank_) * ncx), static_cast<std::uint32_t>(slabs_.end(rank_) * ncx)};
}

void DistributedSolvent::pack(std::size_t i, std::vector<double>& out) const { appendRecord(p_, i, id_[i], out); }

void DistributedSolvent::streamAndBin(const GridShift& shift) {
  // As the integrator's fused pass, in blocks that stay in the first-level
  // cache: the near test (with colloids), streaming, then the sums of the
  // particles that stay on this rank. Set aside: the near solvent (the MD
  // moves it) and the particles whose collision cell another rank owns.
  const std::size_t n = p_.size();
  const double dt = config_.solvent.dt, g = g_;
  const auto [c0, c1] = ownedCells();
  const bool alone = size_ == 1;
  const ColloidDynamics* md = md_.get();
  if (md) md_->beginInterval(colloids_);
#pragma omp parallel for schedule(static, 1)
  for (int k = 0; k < SrdCollision::kChunks; ++k) {
    std::size_t begin, end;
    SrdCollision::chunkRange(k, n, begin, end);
    std::vector<std::uint32_t>& leaving = leaving_[k];
    std::vector<std::uint32_t>& near = near_[k];
    leaving.clear();
    near.clear();
    std::uint8_t skip[kStreamBlock], isNear[kStreamBlock], scratch[kStreamBlock];
    for (std::size_t b0 = begin; b0 < end; b0 += kStreamBlock) {
      const std::size_t e0 = std::min(end, b0 + kStreamBlock), len = e0 - b0;
      nearTestAndStream(channel_, md, p_, b0, len, dt, g, isNear, scratch, near);
      if (alone && !md) {
        collision_.binRange(k, p_, b0, e0, shift);
        continue;
      }
      collision_.assignCells(p_, b0, e0, shift);
      // Loops the compiler vectorises: which particles the sums leave out
      // (another rank's cell, or the MD's), then, in the rare block that
      // has any, which of them leave. Most blocks keep every particle: then
      // the sums need no skip test.
      const std::uint32_t* __restrict cell = &p_.cell[b0];
      std::uint8_t* __restrict out = skip;
      const std::uint32_t first = c0, past = c1;
      std::uint8_t any = 0;
      for (std::size_t j = 0; j < len; ++j) {
        out[j] = static_cast<std::uint8_t>((cell[j] < first) | (cell[j] >= past));
        any |= out[j];
      }
      if (any)
        for (std::size_t j = 0; j < len; ++j)
          if (skip[j] && !(md && isNear[j])) leaving.push_back(static_cast<std::uint32_t>(b0 + j));
      if (md)
        for (std::size_t j = 0; j < len; ++j) {
          skip[j] |= isNear[j];
          any |= isNear[j];
        }
      collision_.sumRange(k, p_, b0, e0, any ? skip : nullptr);
    }
  }
}

void DistributedSolvent::colloidMd(std::uint64_t step) {
  // The MD on this rank's near solvent only, the colloids replicated: their
  // force sums over the near particles are exact and added over the ranks
  // inside the MD (ColloidDynamics::setSumReduction), so every rank makes
  // the same colloid update, bit for bit. The near particles stay in p_,
  // moved over the interval; migrate() bins or sends them.
  nearLocal_.clear();
  if (!md_) return;
  for (const auto& chunk : near_) nearLocal_.insert(nearLocal_.end(), chunk.begin(), chunk.end());  // ascending
  const auto nmd = static_cast<std::int64_t>(config_.colloids.mdSteps);
  md_->integrate(colloids_, p_, nearLocal_, static_cast<std::int64_t>(step) * nmd);
}

#ifdef CLOGSIM_HAVE_MPI
namespace {
// Sends `out` to `to` and receives from `from` (counts first, then data); returns what arrived.
template <class T>
std::vector<T> swap(const std::vector<T>& out, int to, int from, int tag, ExchangeCounts& c) {
  std::vector<T> in = mpi::sendReceive(out, to, from, tag);
  c.messages += 2;
  c.bytes += sizeof(long long) + out.size() * sizeof(T);
  return in;
}
}  // namespace
#endif

void DistributedSolvent::migrate(const GridShift& shift) {
  std::vector<std::uint32_t> streamed, leaving;
  for (const auto& l : leaving_) streamed.insert(streamed.end(), l.begin(), l.end());  // ascending
  // The near solvent where the MD left it: binned here, or leaving with the streamed ones.
  const auto [c0, c1] = ownedCells();
  std::vector<std::uint32_t> nearLeaving;
  for (const std::uint32_t i : nearLocal_) {
    const std::uint32_t c = cells_.cellOf(p_.x[i], p_.y[i], shift);
    if (c >= c0 && c < c1) {
      collision_.bin(0, p_, i, shift);
    } else {
      p_.cell[i] = c;
      nearLeaving.push_back(i);
    }
  }
  leaving.resize(streamed.size() + nearLeaving.size());
  std::merge(streamed.begin(), streamed.end(), nearLeaving.begin(), nearLeaving.end(), leaving.begin());
  std::vector<double> toLeft, toRight;
#ifdef CLOGSIM_HAVE_MPI
  const int left = slabs_.left(rank_), right = slabs_.right(rank_);
  const int ncx = cells_.columns();
  for (const std::uint32_t i : leaving) {
    const int owner = slabs_.ownerOfRow(static_cast<int>(p_.cell[i]) / ncx);  // the cell streamAndBin gave it
    pack(i, slabs_.towards(rank_, owner, toLeft, toRight, id_[i], p_.y[i]));
  }
#endif
  // The leavers' places are filled from the end: the order of a rank's
  // particles does not matter (exact sums; the ids keep the order of the outputs).
  std::size_t n = p_.size();
  for (auto it = leaving.rbegin(); it != leaving.rend(); ++it) {
    const std::size_t i = *it, last = --n;
    p_.x[i] = p_.x[last];
    p_.y[i] = p_.y[last];
    p_.vx[i] = p_.vx[last];
    p_.vy[i] = p_.vy[last];
    p_.cell[i] = p_.cell[last];
    id_[i] = id_[last];
  }
  counts_.migrated += leaving.size();
  std::vector<double> fromRight, fromLeft;
#ifdef CLOGSIM_HAVE_MPI
  if (size_ > 1) {
    fromRight = swap(toLeft, left, right, 10, counts_);
    fromLeft = swap(toRight, right, left, 20, counts_);
  }
#endif
  p_.resize(n);
  id_.resize(n);
  // The arrivals, binned as they come.
  auto append = [&](double x, double y, double vx, double vy, std::uint32_t id) {
    p_.x.push_back(x);
    p_.y.push_back(y);
    p_.vx.push_back(vx);
    p_.vy.push_back(vy);
    p_.cell.push_back(0);
    id_.push_back(id);
    collision_.bin(0, p_, p_.size() - 1, shift);
  };
  for (const std::vector<double>* in : {&fromLeft, &fromRight})
    for (std::size_t j = 0; j < in->size(); j += kFields) {
      const double* f = &(*in)[j];
      append(f[0], f[1], f[2], f[3], static_cast<std::uint32_t>(f[4]));
    }
}

void DistributedSolvent::exchangeWallHalo() {
  haloCells_.clear();
  if (halo_ == 0) return;
#ifdef CLOGSIM_HAVE_MPI
  // Each rank sends the wall cells of its first halo_ rows down (they are
  // the left neighbour's upper halo) and of its last halo_ rows up.
  const int ly = config_.box.ly, ncx = cells_.columns();
  const int walls[2] = {cells_.columnOfWall(0), cells_.columnOfWall(1)};
  auto pack = [&](int row0) {
    std::vector<std::int64_t> out;
    for (int r = row0; r < row0 + halo_; ++r)
      for (int column : walls) {
        const auto s = collision_.exactSums(static_cast<std::size_t>(r) * ncx + column);
        out.insert(out.end(), s.w, s.w + 4);
      }
    return out;
  };
  auto unpack = [&](const std::vector<std::int64_t>& in, int row0) {
    std::size_t j = 0;
    for (int r = row0; r < row0 + halo_; ++r)
      for (int column : walls) {
        const int row = ((r % ly) + ly) % ly;
        const std::size_t c = static_cast<std::size_t>(row) * ncx + column;
        SrdCollision::ExactSums s;
        std::copy(in.begin() + static_cast<std::ptrdiff_t>(j), in.begin() + static_cast<std::ptrdiff_t>(j + 4), s.w);
        j += 4;
        collision_.setExactSums(c, s);
        haloCells_.push_back(c);
      }
  };
  const int b = slabs_.begin(rank_), e = slabs_.end(rank_);
  const int left = slabs_.left(rank_), right = slabs_.right(rank_);
  const auto fromRight = swap(pack(b), left, right, 30, counts_);
  const auto fromLeft = swap(pack(e - halo_), right, left, 40, counts_);
  unpack(fromRight, e);
  unpack(fromLeft, b - halo_);
#endif
}

void DistributedSolvent::collide(std::uint64_t step) {
  const int b = slabs_.begin(rank_), e = slabs_.end(rank_);
  const auto n = static_cast<std::ptrdiff_t>(p_.size());
#pragma omp parallel
  {
    collision_.computeRotations(config_.run.seed, step, b, e);
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) collision_.rotate(p_, static_cast<std::size_t>(i));
    collision_.endCollision(b, e);
  }
  for (std::size_t c : haloCells_) collision_.setExactSums(c, SrdCollision::ExactSums{{0, 0, 0, 0}});
}

Stepper::StopVote DistributedSolvent::voteStop(bool settled) {
  clock_.start();
  int mine[2] = {StopSignal::received(), settled ? 1 : 0}, all[2] = {mine[0], mine[1]};
#ifdef CLOGSIM_HAVE_MPI
  if (size_ > 1) MPI_Allreduce(mine, all, 2, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
#endif
  clock_.lap(kVote);
  return {all[0], all[1] != 0};
}

void DistributedSolvent::gather(State& s) {
  SolventParticles& w = s.solvent;
  if (size_ == 1) {  // one rank (or no MPI): the local particles are all of them; put them in id order
    w.resize(total_);
    for (std::size_t j = 0; j < p_.size(); ++j) {
      w.x[id_[j]] = p_.x[j];
      w.y[id_[j]] = p_.y[j];
      w.vx[id_[j]] = p_.vx[j];
      w.vy[id_[j]] = p_.vy[j];
    }
    return;
  }
#ifdef CLOGSIM_HAVE_MPI
  const int n = static_cast<int>(p_.size());
  std::vector<int> counts(rank_ == 0 ? static_cast<std::size_t>(size_) : 0), offsets(counts.size());
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::size_t all = 0;
  if (rank_ == 0)
    for (int r = 0; r < size_; ++r) {
      offsets[static_cast<std::size_t>(r)] = static_cast<int>(all);
      all += static_cast<std::size_t>(counts[static_cast<std::size_t>(r)]);
    }
  std::vector<double> buffer(rank_ == 0 ? all : 0);
  std::vector<std::uint32_t> ids(buffer.size());
  MPI_Gatherv(id_.data(), n, MPI_UINT32_T, ids.data(), counts.data(), offsets.data(), MPI_UINT32_T, 0,
              MPI_COMM_WORLD);
  if (rank_ == 0 && all != total_)
    throw std::runtime_error("gather: " + std::to_string(all) + " solvent particles on the ranks, the run has " +
                             std::to_string(total_));
  if (rank_ == 0) w.resize(total_);
  std::vector<double>* fields[4] = {&p_.x, &p_.y, &p_.vx, &p_.vy};
  std::vector<double>* whole[4] = {&w.x, &w.y, &w.vx, &w.vy};
  for (int f = 0; f < 4; ++f) {
    MPI_Gatherv(fields[f]->data(), n, MPI_DOUBLE, buffer.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0,
                MPI_COMM_WORLD);
    if (rank_ == 0)
      for (std::size_t j = 0; j < all; ++j) (*whole[f])[ids[j]] = buffer[j];
  }
#endif
}

void DistributedSolvent::step(State& s) {
  mpi::injectedFailure(s.step);
  const GridShift shift = gridShiftOf(config_, s.step);
  clock_.start();
  streamAndBin(shift);
  clock_.lap(kStreamBin);
  colloidMd(s.step);
  clock_.lap(kColloids);
  migrate(shift);
  clock_.lap(kMigrate);
  exchangeWallHalo();
  clock_.lap(kHalo);
  collide(s.step);
  clock_.lap(kCollide);
  ++s.step;
  ++counts_.steps;
  const int every = config_.solvent.sortInterval;
  if (every > 0 && s.step % static_cast<std::uint64_t>(every) == 0) cells_.sort(p_, &id_);
  clock_.lap(kSort);
  // (Checkpoints need neither: the ranks write them together, io/Checkpoint.h.)
  reduceOutputs(s);
  clock_.lap(kGather);
}

std::vector<ExactMoments> DistributedSolvent::reduceCells() const {
  const int lx = config_.box.lx, ly = config_.box.ly;
  if (size_ == 1) {
    std::vector<ExactMoments> grid(static_cast<std::size_t>(lx) * static_cast<std::size_t>(ly));
    addCellMoments(p_, lx, ly, 0, grid);
    return grid;
  }
  // A particle lies in the unshifted row of its collision cell or in one next
  // to it: this rank sums a band of its slab's rows and one row on either
  // side, and sends those two rows to the neighbours that own them.
  const int rows = slabs_.rowsOf(rank_);
  const auto width = static_cast<std::size_t>(lx);
  std::vector<ExactMoments> band(width * static_cast<std::size_t>(rows + 2)), fromLeft(width), fromRight(width);
  addCellMoments(p_, lx, ly, slabs_.begin(rank_) - 1, band);
  mpi::exchangeWithNeighbours(band.data(), band.data() + width * static_cast<std::size_t>(rows + 1), fromLeft.data(),
                              fromRight.data(), width * sizeof(ExactMoments), slabs_.left(rank_), slabs_.right(rank_));
  std::vector<ExactMoments> mine(band.begin() + static_cast<std::ptrdiff_t>(width),
                                 band.end() - static_cast<std::ptrdiff_t>(width));
  auto addRow = [&](ExactMoments* row, const std::vector<ExactMoments>& from) {  // integers: any order
    for (std::size_t i = 0; i < width; ++i) row[i] += from[i];
  };
  addRow(mine.data(), fromLeft);  // the left neighbour's particles in my first row
  addRow(mine.data() + width * static_cast<std::size_t>(rows - 1), fromRight);
  return mine;
}

void DistributedSolvent::reduceOutputs(State& s) {
  const bool flow = seriesRowDue(config_, s.step), profile = profileSampleDue(config_, s.step),
             cells = fieldSampleDue(config_, s.step),
             grid = gridEvery_ > 0 && s.step % static_cast<std::uint64_t>(gridEvery_) == 0;
  if (!flow && !profile && !cells && !grid) return;
  if (rank_ == 0 && md_) s.colloids = colloids_;  // the disc and deposit series, coverage: every rank has them
  auto sample = std::make_shared<SolventSample>();
  sample->step = s.step;
  // The strip moments of both outputs in one reduction: the flow's, then the profile's.
  const int lx = config_.box.lx, bins = config_.output.profileBins > 0 ? config_.output.profileBins : lx;
  const std::size_t nFlow = flow ? static_cast<std::size_t>(lx) : 0;
  std::vector<ExactMoments> strips(nFlow + (profile ? static_cast<std::size_t>(bins) : 0));
  const std::span<ExactMoments> all(strips);
  if (flow) addStripMoments(p_, 1.0, all.first(nFlow));
  if (profile) addStripMoments(p_, static_cast<double>(lx) / bins, all.subspan(nFlow));
#ifdef CLOGSIM_HAVE_MPI
  if (size_ > 1 && !strips.empty()) {
    const int words = static_cast<int>(strips.size() * (sizeof(ExactMoments) / sizeof(std::int64_t)));
    MPI_Reduce(rank_ == 0 ? MPI_IN_PLACE : strips.data(), strips.data(), words, MPI_INT64_T, MPI_SUM, 0,
               MPI_COMM_WORLD);
  }
#endif
  sample->flowStrips.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(nFlow));
  sample->profileStrips.assign(all.begin() + static_cast<std::ptrdiff_t>(nFlow), all.end());
  if (cells || grid) {
    std::vector<ExactMoments> rows = reduceCells();
    if (grid) sample->gridCells = mpi::gatherToRoot(rows);  // the slabs' rows in rank order: the grid's
    if (cells) {
      sample->cells = std::move(rows);
      sample->cellRow0 = size_ == 1 ? 0 : slabs_.begin(rank_);
    }
  }
  s.sample = std::move(sample);  // every rank: the VTK fields are written in pieces, one per rank
  // Nothing reads rank 0's copy of a restart's particles after the start: let it go.
  if (rank_ == 0 && s.solvent.size() > 0) s.solvent = SolventParticles();
}

ExchangeCounts DistributedSolvent::exchanges() const {
  ExchangeCounts c = counts_;
  c.seconds = clock_.seconds(kMigrate) + clock_.seconds(kHalo) + clock_.seconds(kVote);
  c.gatherSeconds = clock_.seconds(kGather);
  return c;
}

std::vector<std::pair<std::string, double>> DistributedSolvent::phaseSeconds() const {
  static const char* names[kPhases] = {"stream + cell sums", "colloid MD (this rank's near solvent)", "migration", "wall-cell halo", "rotations",
                                       "sort", "stop vote", "output sums and gathers"};
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t k = 0; k < kPhases; ++k) out.emplace_back(names[k], clock_.seconds(k));
  return out;
}

}  // namespace clogsim
