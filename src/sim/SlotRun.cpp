#include "sim/SlotRun.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <memory>
#include <stdexcept>

#include "core/CsvAppender.h"
#include "core/CsvTable.h"
#include "core/Errors.h"
#include "core/Files.h"
#include "core/StopSignal.h"
#include "core/Units.h"
#include "deposits/SphereDeposits.h"
#include "sim/Progress.h"
#include "solvent/SlotCollision.h"
#include "solvent/SrdTheory.h"

namespace clogsim {

SlotFieldBlocks::SlotFieldBlocks(const SlotBox& box, const SlotFieldRegion& region) : box_(box), region_(region) {
  if (region.rows < 1 || region.rows > box.ly || region.layers < 1 || region.layers > box.lz + 2)
    throw std::logic_error("a field region that does not fit the slot");
}

std::size_t SlotFieldBlocks::cellOf(int ix, int iy, int iz) const {
  int row = iy - region_.row0, layer = iz - region_.layer0;
  row += row < 0 ? box_.ly : 0;
  row -= row >= box_.ly ? box_.ly : 0;
  if (!box_.wallsZ) {  // periodic along z: a margin layer wraps
    layer += layer < 0 ? box_.lz : 0;
    layer -= layer >= box_.lz ? box_.lz : 0;
  }
  if (row < 0 || row >= region_.rows || layer < 0 || layer >= region_.layers)
    throw std::logic_error("a cell outside this process's field region");
  return (static_cast<std::size_t>(layer) * region_.rows + row) * box_.lx + ix;
}

std::vector<double> SlotFieldBlocks::take(const std::vector<double>& a, const SlotFieldRegion& part) const {
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(box_.lx) * part.rows * part.layers);
  for (int l = 0; l < part.layers; ++l)
    for (int r = 0; r < part.rows; ++r) {
      const auto c = static_cast<std::ptrdiff_t>(cellOf(0, part.row0 + r, part.layer0 + l));
      out.insert(out.end(), a.begin() + c, a.begin() + c + box_.lx);
    }
  return out;
}

void SlotFieldBlocks::put(std::vector<double>& a, const SlotFieldRegion& part, const std::vector<double>& values) const {
  if (values.size() != static_cast<std::size_t>(box_.lx) * part.rows * part.layers)
    throw std::logic_error("field sums of another block's size");
  auto from = values.begin();
  for (int l = 0; l < part.layers; ++l)
    for (int r = 0; r < part.rows; ++r, from += box_.lx)
      std::copy(from, from + box_.lx, a.begin() + static_cast<std::ptrdiff_t>(cellOf(0, part.row0 + r, part.layer0 + l)));
}

SlotFieldAverager::SlotFieldAverager(const SlotBox& box, const SlotFieldRegion& region)
    : box_(box), blocks_(box, region) {
  reset();
}

void SlotFieldAverager::reset() {
  for (auto* a : {&n_, &px_, &py_, &pz_, &v2_}) a->assign(blocks_.cells(), 0.0);
  samples_ = 0;
}

void SlotFieldAverager::sample(const Slot& slot, const SolventParticles3& p, bool exact) {
  const auto lx = static_cast<std::size_t>(box_.lx), ly = static_cast<std::size_t>(box_.ly);
  const SlotFieldRegion& reg = blocks_.region();
  const bool whole = reg.rows == box_.ly && reg.layers == box_.lz && reg.row0 == 0 && reg.layer0 == 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::size_t c = slot.fixedCellOf(p.x[i], p.y[i], p.z[i]);
    if (!whole)  // that cell's place in the region
      c = blocks_.cellOf(static_cast<int>(c % lx), static_cast<int>(c / lx % ly), static_cast<int>(c / (lx * ly)));
    const double v2 = p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
    n_[c] += 1.0;
    px_[c] += exact ? exactValue(p.vx[i]) : p.vx[i];
    py_[c] += exact ? exactValue(p.vy[i]) : p.vy[i];
    pz_[c] += exact ? exactValue(p.vz[i]) : p.vz[i];
    v2_[c] += exact ? exactValue(v2) : v2;
  }
  ++samples_;
}

SlotFields SlotFieldAverager::average(double mass, const SlotFieldRegion* part) const {
  const SlotFieldRegion& b = part ? *part : blocks_.region();
  SlotFields f;
  f.nx = box_.lx;
  f.ny = b.rows;
  f.nz = b.layers;
  f.row0 = b.row0;
  f.layer0 = b.layer0;
  f.samples = samples_;
  const SlotFieldBlocks& k = blocks_;
  const std::vector<double> n = k.take(n_, b), px = k.take(px_, b), py = k.take(py_, b), pz = k.take(pz_, b),
                            v2 = k.take(v2_, b);
  for (auto* a : {&f.vx, &f.vy, &f.vz, &f.speed, &f.density, &f.temperature}) a->assign(n.size(), 0.0);
  for (std::size_t c = 0; c < n.size(); ++c) {
    if (n[c] == 0.0) continue;
    const double inv = 1.0 / n[c];
    f.vx[c] = px[c] * inv;
    f.vy[c] = py[c] * inv;
    f.vz[c] = pz[c] * inv;
    f.speed[c] = std::sqrt(f.vx[c] * f.vx[c] + f.vy[c] * f.vy[c] + f.vz[c] * f.vz[c]);
    f.density[c] = samples_ > 0 ? n[c] / static_cast<double>(samples_) : 0.0;
    // kT from the spread about the cell's mean velocity over all samples.
    f.temperature[c] = mass * (v2[c] * inv - f.speed[c] * f.speed[c]) / 3.0;
  }
  return f;
}

void SlotFieldAverager::save(NamedArrays& out) const {
  const std::vector<double>* arrays[] = {&n_, &px_, &py_, &pz_, &v2_};
  const SlotFieldRegion whole = SlotFieldRegion::whole(box_);
  for (int k = 0; k < 5; ++k) out[kSumNames[k]] = blocks_.take(*arrays[k], whole);
  out["slot_fields.samples"] = {static_cast<double>(samples_)};
}

std::string SlotFieldAverager::savedProblem(const NamedArrays& in, const SlotBox& box) {
  const std::size_t cells = static_cast<std::size_t>(box.lx) * box.ly * box.lz;
  for (const char* name : kSumNames)
    if (const auto it = in.find(name); it == in.end() || it->second.size() != cells)
      return std::string("the checkpoint's ") + name + " does not fit the slot";
  if (const auto it = in.find("slot_fields.samples"); it == in.end() || it->second.size() != 1)
    return "the checkpoint has no slot_fields.samples";
  return "";
}

void SlotFieldAverager::restore(const NamedArrays& in) {
  if (const std::string problem = savedProblem(in, box_); !problem.empty()) throw std::runtime_error(problem);
  std::vector<double>* arrays[] = {&n_, &px_, &py_, &pz_, &v2_};
  const SlotFieldRegion whole = SlotFieldRegion::whole(box_);
  for (std::size_t k = 0; k < std::size(arrays); ++k) blocks_.put(*arrays[k], whole, in.at(kSumNames[k]));
  const auto it = in.find("slot_fields.samples");
  samples_ = static_cast<std::int64_t>(it->second[0]);
}

SlotBox slotBoxOf(const Config& c) {
  return {c.box.lx, c.box.ly, c.box.lz, c.box.walls(), c.box.zBoundary == XBoundary::Walls};
}

double slotBodyForce(const Config& c) {
  double mean = c.flow.meanVelocity;
  if (c.flow.peclet > 0.0) {  // Pe = v R / D: the mean velocity it asks for
    if (!(c.flow.colloidDiffusion > 0.0))
      throw ConfigError("flow.peclet needs the spheres' diffusion coefficient flow.colloid_diffusion (measure it "
                        "with clogsim calibrate on the 3-D config)");
    mean = c.flow.peclet * c.flow.colloidDiffusion / (0.5 * c.colloids.diameter);
  }
  if (mean == 0.0) return c.flow.bodyForce;
  const Slot slot(slotBoxOf(c));
  if (!slot.wallsX() && !slot.wallsZ())
    throw ConfigError(std::string(c.flow.peclet > 0.0 ? "flow.peclet" : "flow.mean_velocity") +
                      " needs walls (box.x_boundary or box.z_boundary = walls): a periodic box has no steady flow");
  const double nu = analyticNu3d(c.solvent);
  return mean / slot.cleanMeanVelocity(1.0, nu);
}

ExactMoments slotMoments(const SolventParticles3& p) {
  std::int64_t n = static_cast<std::int64_t>(p.size()), vx = 0, vy = 0, v2 = 0;
  const auto count = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for reduction(+ : vx, vy, v2) schedule(static)
  for (std::ptrdiff_t i = 0; i < count; ++i) {  // integers: the same sums in any order
    vx += SrdCollision::fastFixed(p.vx[i]);
    vy += SrdCollision::fastFixed(p.vy[i]);
    v2 += SrdCollision::fastFixed(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  }
  ExactMoments m;
  m.n = n, m.vx = vx, m.vy = vy, m.v2 = v2;
  return m;
}

SlotFlow slotFlowOf(const ExactMoments& m, double mass) {
  if (m.n == 0) return {};
  const double n = static_cast<double>(m.n), u = m.sumVy() / n;
  return {u, mass * (m.sumV2() / n - u * u) / 3.0};
}

int SlotStepper::stopSignal() { return StopSignal::received(); }

namespace {

double meanVelocityY(const SolventParticles3& p) {
  double s = 0.0;
  for (double v : p.vy) s += v;
  return p.size() ? s / static_cast<double>(p.size()) : 0.0;
}

double kineticTemperature(const SolventParticles3& p, double mass, double uy) {
  double s = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double wy = p.vy[i] - uy;
    s += p.vx[i] * p.vx[i] + wy * wy + p.vz[i] * p.vz[i];
  }
  return p.size() ? mass * s / (3.0 * static_cast<double>(p.size())) : 0.0;
}

}  // namespace

namespace {

std::string summaryText(const Config& c, std::size_t particles, const SlotRunResult& r, std::int64_t from,
                        double nu) {
  char text[800];
  std::snprintf(text, sizeof text,
                "%s\n3-D slot %d x %d x %d, %zu particles, %lld steps in %.1f s (%.1f M particle-steps/s)\n"
                "mean velocity along y: %.6g a0/t0 (mean of %lld time-series rows after step %lld); clean slot "
                "(series solution, analytic nu %.6g): %.6g a0/t0\n",
                provenanceComment().c_str(), c.box.lx, c.box.ly, c.box.lz, particles,
                static_cast<long long>(r.steps), r.seconds,
                static_cast<double>(r.steps) * static_cast<double>(particles) / r.seconds / 1e6,
                r.meanVelocity, static_cast<long long>(r.averagedRows), static_cast<long long>(from), nu,
                r.cleanMeanVelocity);
  std::string out = text;
  if (r.spheres > 0) {
    const SphereDepositSummary& d = r.deposits;
    std::snprintf(text, sizeof text,
                  "spheres: %zu; at the end %d on a wall (x = 0: %d, x = Lx: %d, z = 0: %d, z = Lz: %d), %d deposited, "
                  "largest cluster %d, %s, narrowest cross-section %.3g open at y = %.4g a0\n",
                  r.spheres, d.onWall, d.perWall[0], d.perWall[1], d.perWall[2], d.perWall[3], d.deposited,
                  d.largestCluster, d.blocked ? "blocked" : "not blocked", d.openFraction, d.narrowestY);
    out += text;
  }
  return out;
}

// The mean of mean_vy over the rows after step `from`, read back from the
// time series itself, so that a continued run (whose run.steps may have
// grown) averages the same rows as a straight one.
double meanAfter(const std::string& path, std::uint64_t from, std::int64_t& rows) {
  const CsvTable table = CsvTable::read(path);
  const std::vector<double>& steps = table.column("step");
  const std::vector<double>& means = table.column("mean_vy");
  double sum = 0.0;
  rows = 0;
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (steps[i] > static_cast<double>(from)) {
      sum += means[i];
      ++rows;
    }
  return rows > 0 ? sum / static_cast<double>(rows) : std::nan("");
}

}  // namespace

namespace {

// The time series (and with spheres the wall coverage), new or continued
// with their rows up to the saved step.
class SlotSeries {
 public:
  SlotSeries(const Config& c, const std::string& dir, bool continued, std::uint64_t saved, const SlotStepper& sys)
      : dt_(c.solvent.dt) {
    namespace fs = std::filesystem;
    const std::string path = (fs::path(dir) / "timeseries.csv").string();
    const std::string coveragePath = (fs::path(dir) / "coverage.csv").string();
    const Slot slot(slotBoxOf(c));
    const bool walls = slot.wallsX() || slot.wallsZ();
    if (sys.hasSpheres()) deposits_ = std::make_unique<SphereDeposits>(slot, c.colloids);
    if (continued) {
      auto keep = [saved](std::uint64_t step) { return step <= saved; };
      series_ = std::make_unique<CsvAppender>(path, keep);
      if (deposits_ && walls) coverage_ = std::make_unique<CsvAppender>(coveragePath, keep);
      return;
    }
    series_ = std::make_unique<CsvAppender>(path, header(deposits_ != nullptr));
    if (deposits_ && walls)
      coverage_ = std::make_unique<CsvAppender>(
          coveragePath, provenanceComment() + "# fraction of each of " + std::to_string(c.colloids.coverageSegments) +
                            " segments along y of a wall's area shadowed by the spheres on it (wall 0: x = 0, 1: "
                            "x = Lx, 2: z = 0, 3: z = Lz; walled sides only)\nstep,wall,coverage...\n");
  }
  /// One row at `step`, with the solvent's `flow`.
  void write(const SlotStepper& sys, std::uint64_t step, double clean, const SlotFlow& flow) {
    const double u = flow.meanVy;
    char row[400];
    int len = std::snprintf(row, sizeof row, "%llu,%.10g,%.10g,%.10g,%.10g,%.10g",
                            static_cast<unsigned long long>(step), static_cast<double>(step) * dt_, u, clean,
                            clean != 0.0 ? u / clean : std::nan(""), flow.kT);
    if (deposits_) {
      last_ = deposits_->analyse(sys.spheres());
      const SphereDepositSummary& d = last_;
      len += std::snprintf(row + len, sizeof row - static_cast<std::size_t>(len), ",%d,%d,%d,%d,%d,%.6g", d.free,
                           d.onWall, d.deposited, d.largestCluster, d.blocked ? 1 : 0, d.openFraction);
      if (coverage_) writeCoverage(step);
    }
    std::snprintf(row + len, sizeof row - static_cast<std::size_t>(len), "\n");
    series_->write(row);
  }
  /// The deposit analysis of the spheres now (spheres only).
  SphereDepositSummary analyse(const SlotStepper& sys) const { return deposits_->analyse(sys.spheres()); }
  void close() {
    series_.reset();
    coverage_.reset();
  }

 private:
  static std::string header(bool spheres) {
    return provenanceComment() +
           "# 3-D slot; mean_vy: mean solvent velocity along y, a0/t0; clean_mean_vy: the clean slot's series "
           "solution with the analytic nu; k_over_k0: mean_vy / clean_mean_vy; kT: kinetic temperature about the "
           "mean flow" +
           std::string(spheres ? "; spheres: free, on_wall (touching or bound to a wall), deposited (on a wall or "
                                 "bonded to one), largest_cluster, blocked (1: a cluster touches every walled side), "
                                 "open_fraction (the narrowest cross-section's area not covered by deposits)\n"
                                 "step,time,mean_vy,clean_mean_vy,k_over_k0,kT,free,on_wall,deposited,largest_cluster,"
                                 "blocked,open_fraction\n"
                               : "\nstep,time,mean_vy,clean_mean_vy,k_over_k0,kT\n");
  }
  void writeCoverage(std::uint64_t step) {
    for (int k = 0; k < 4; ++k) {
      const std::vector<double>& c = last_.coverage[k];
      if (c.empty()) continue;
      std::string line = std::to_string(step) + "," + std::to_string(k);
      char v[32];
      for (const double x : c) {
        std::snprintf(v, sizeof v, ",%.4g", x);
        line += v;
      }
      coverage_->write(line + "\n");
    }
  }
  double dt_;
  std::unique_ptr<SphereDeposits> deposits_;
  std::unique_ptr<CsvAppender> series_, coverage_;
  SphereDepositSummary last_;
};

}  // namespace

void SlotStepper::writeFields(SlotFieldAverager& a, const SlotFieldOutput& out, double mass) {
  if (!writes()) return;
  const std::uint64_t step = stepsDone();
  out.write(a.average(mass), step, out.path(step));
  out.listed(step);
}

NamedArrays SlotStepper::savedFields(SlotFieldAverager& a) {
  NamedArrays acc;
  if (writes()) a.save(acc);
  return acc;
}

void SlotStepper::restoreFields(SlotFieldAverager& a, const NamedArrays* saved) {
  if (saved) a.restore(*saved);
}

namespace {

// One process's slot: its SlotSystem.
class LocalSlot : public SlotStepper {
 public:
  explicit LocalSlot(SlotSystem& sys, double mass) : sys_(sys), mass_(mass) {}
  void step() override { sys_.step(); }
  std::uint64_t stepsDone() const override { return sys_.stepsDone(); }
  std::size_t particleCount() const override { return sys_.solvent().particles().size(); }
  SlotFlow flow() override {
    const SolventParticles3& p = sys_.solvent().particles();
    if (sys_.solvent().params().exactSums) return slotFlowOf(slotMoments(p), mass_);  // as the MPI ranks do
    const double u = meanVelocityY(p);
    return {u, kineticTemperature(p, mass_, u)};
  }
  void sampleFields(SlotFieldAverager& a) const override { a.sample(sys_.solvent()); }
  std::string writeCheckpoint(const SlotFieldOutput& out, const NamedArrays& acc) override {
    return out.checkpoint(sys_.stepsDone(), sys_.solvent().particles(), sys_.spheres(), acc);
  }
  const Spheres& spheres() const override { return sys_.spheres(); }
  bool hasSpheres() const override { return sys_.hasSpheres(); }

 private:
  SlotSystem& sys_;
  double mass_;
};

}  // namespace

double analyticNu3d(const SolventParams& sp) {
  return srd_theory::kinematicViscosity3d(sp.density, sp.kT, sp.mass, sp.dt, units::degToRad(sp.alphaDeg));
}

SlotRunResult runSlot(const Config& c, const std::string& dir, const SlotFieldOutput& out, bool progress,
                      const SlotResume* resume) {
  const double g = slotBodyForce(c);
  SlotSystem sys(slotBoxOf(c), c.solvent, c.colloids, g, c.run.seed);
  if (!resume && c.flow.initialFlow == InitialFlow::Poiseuille) sys.startOnCleanFlow(g, analyticNu3d(c.solvent));
  if (resume) sys.restore(resume->particles, resume->spheres, resume->step);
  LocalSlot local(sys, c.solvent.mass);
  return runSlotLoop(c, dir, out, progress, local, resume, resume != nullptr);
}

SlotRunResult runSlotLoop(const Config& c, const std::string& dir, const SlotFieldOutput& out, bool progress,
                          SlotStepper& sys, const SlotResume* resume, bool continued) {
  namespace fs = std::filesystem;
  const double g = slotBodyForce(c);
  const SolventParams& sp = c.solvent;
  const double nu = analyticNu3d(sp);
  const bool writer = sys.writes();
  SlotRunResult r;
  r.cleanMeanVelocity = Slot(slotBoxOf(c)).cleanMeanVelocity(g, nu);
  SlotFieldAverager averager(slotBoxOf(c), sys.fieldRegion(slotBoxOf(c)));
  // The summary's mean velocity: the rows after run.warmup (default: the second half of the run).
  const auto averageFrom = static_cast<std::uint64_t>(c.run.warmup > 0 ? c.run.warmup : c.run.steps / 2);
  const std::string seriesPath = (fs::path(dir) / "timeseries.csv").string();
  if (continued) {
    try {
      sys.restoreFields(averager, writer && resume ? &resume->accumulators : nullptr);
    } catch (const std::runtime_error& e) {
      throw IoError(std::string("restart: ") + e.what());
    }
  }
  std::unique_ptr<SlotSeries> series;
  if (writer) series = std::make_unique<SlotSeries>(c, dir, continued, sys.stepsDone(), sys);
  auto checkpoint = [&] {
    r.lastCheckpoint = sys.writeCheckpoint(out, sys.savedFields(averager));
  };
  const auto total = static_cast<std::uint64_t>(c.run.steps);
  const std::uint64_t first = sys.stepsDone();
  Progress bar(progress && writer, c.run.steps - static_cast<std::int64_t>(first), "step");
  const auto t0 = std::chrono::steady_clock::now();
  const auto every = [](std::uint64_t step, std::int64_t interval) {
    return interval > 0 && step % static_cast<std::uint64_t>(interval) == 0;
  };
  while (sys.stepsDone() < total) {
    sys.step();
    const std::uint64_t step = sys.stepsDone();
    if (c.output.vtkInterval > 0 && every(step, c.output.fieldSampleInterval)) sys.sampleFields(averager);
    if (every(step, c.output.interval) || step == total) {
      const SlotFlow flow = sys.flow();
      if (writer) series->write(sys, step, r.cleanMeanVelocity, flow);
    }
    if (every(step, c.output.vtkInterval)) {
      sys.writeFields(averager, out, sp.mass);
      if (writer && sys.hasSpheres()) out.spheres(sys.spheres(), series->analyse(sys), step);
      averager.reset();
    }
    r.steps = static_cast<std::int64_t>(step - first);
    bar.update(r.steps);
    if (const int sig = sys.stopSignal()) {
      r.stoppedBySignal = sig;
      break;
    }
    if (every(step, c.output.checkpointInterval) && step != total) checkpoint();
  }
  bar.finish();
  checkpoint();  // at the end, or where a signal stopped the run
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.spheres = sys.spheres().size();
  if (!writer) return r;
  series->close();  // closed before it is read back
  r.meanVelocity = meanAfter(seriesPath, averageFrom, r.averagedRows);
  if (sys.hasSpheres()) r.deposits = series->analyse(sys);
  writeFileAtomic((fs::path(dir) / "summary.txt").string(),
                  summaryText(c, sys.particleCount(), r, static_cast<std::int64_t>(averageFrom), nu));
  return r;
}

}  // namespace clogsim
