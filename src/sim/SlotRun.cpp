#include "sim/SlotRun.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/CsvAppender.h"
#include "core/Errors.h"
#include "core/Files.h"
#include "core/StopSignal.h"
#include "core/Units.h"
#include "sim/Progress.h"
#include "solvent/SrdTheory.h"

namespace clogsim {

SlotFieldAverager::SlotFieldAverager(const SlotBox& box) : box_(box) { reset(); }

void SlotFieldAverager::reset() {
  const std::size_t n = static_cast<std::size_t>(box_.lx) * box_.ly * box_.lz;
  for (auto* a : {&n_, &px_, &py_, &pz_, &v2_}) a->assign(n, 0.0);
  samples_ = 0;
}

void SlotFieldAverager::sample(const Srd3dSolvent& srd) {
  const SolventParticles3& p = srd.particles();
  const Slot& slot = srd.slot();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t c = slot.fixedCellOf(p.x[i], p.y[i], p.z[i]);
    n_[c] += 1.0;
    px_[c] += p.vx[i];
    py_[c] += p.vy[i];
    pz_[c] += p.vz[i];
    v2_[c] += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i];
  }
  ++samples_;
}

SlotFields SlotFieldAverager::average(double mass) const {
  SlotFields f;
  f.nx = box_.lx;
  f.ny = box_.ly;
  f.nz = box_.lz;
  f.samples = samples_;
  const std::size_t n = n_.size();
  for (auto* a : {&f.vx, &f.vy, &f.vz, &f.speed, &f.density, &f.temperature}) a->assign(n, 0.0);
  for (std::size_t c = 0; c < n; ++c) {
    if (n_[c] == 0.0) continue;
    const double inv = 1.0 / n_[c];
    f.vx[c] = px_[c] * inv;
    f.vy[c] = py_[c] * inv;
    f.vz[c] = pz_[c] * inv;
    f.speed[c] = std::sqrt(f.vx[c] * f.vx[c] + f.vy[c] * f.vy[c] + f.vz[c] * f.vz[c]);
    f.density[c] = samples_ > 0 ? n_[c] / static_cast<double>(samples_) : 0.0;
    // kT from the spread about the cell's mean velocity over all samples.
    f.temperature[c] = mass * (v2_[c] * inv - f.speed[c] * f.speed[c]) / 3.0;
  }
  return f;
}

SlotBox slotBoxOf(const Config& c) {
  return {c.box.lx, c.box.ly, c.box.lz, c.box.walls(), c.box.zBoundary == XBoundary::Walls};
}

double slotBodyForce(const Config& c) {
  if (c.flow.peclet > 0.0)
    throw ConfigError("flow.peclet needs colloids, which the 3-D slot does not have yet: drive it with "
                      "flow.body_force or flow.mean_velocity");
  if (c.flow.meanVelocity == 0.0) return c.flow.bodyForce;
  const Slot slot(slotBoxOf(c));
  if (!slot.wallsX() && !slot.wallsZ())
    throw ConfigError("flow.mean_velocity needs walls (box.x_boundary or box.z_boundary = walls): a periodic box "
                      "has no steady flow");
  const SolventParams& s = c.solvent;
  const double nu = srd_theory::kinematicViscosity3d(s.density, s.kT, s.mass, s.dt, units::degToRad(s.alphaDeg));
  return c.flow.meanVelocity / slot.cleanMeanVelocity(1.0, nu);
}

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

SlotRunResult runSlot(const Config& c, const std::string& dir, const SlotFieldOutput& fields, bool progress) {
  namespace fs = std::filesystem;
  const double g = slotBodyForce(c);
  Srd3dSolvent srd(slotBoxOf(c), c.solvent, g, c.run.seed);
  const SolventParams& sp = c.solvent;
  const double nu = srd_theory::kinematicViscosity3d(sp.density, sp.kT, sp.mass, sp.dt, units::degToRad(sp.alphaDeg));
  const double clean = srd.slot().cleanMeanVelocity(g, nu);
  CsvAppender series((fs::path(dir) / "timeseries.csv").string(),
                     provenanceComment() +
                         "# 3-D slot; mean_vy: mean solvent velocity along y, a0/t0; clean_mean_vy: the clean "
                         "slot's series solution with the analytic nu; kT: kinetic temperature about the mean flow\n"
                         "step,time,mean_vy,clean_mean_vy,kT\n");
  SlotFieldAverager averager(srd.slot().box());
  SlotRunResult r;
  // The summary's mean velocity: the rows after run.warmup (default: the second half of the run).
  const std::int64_t averageFrom = c.run.warmup > 0 ? c.run.warmup : c.run.steps / 2;
  double rowSum = 0.0;
  std::int64_t rows = 0;
  Progress bar(progress, c.run.steps, "step");
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t k = 1; k <= c.run.steps; ++k) {
    srd.step();
    const std::uint64_t step = srd.stepsDone();
    if (c.output.vtkInterval > 0 && step % static_cast<std::uint64_t>(c.output.fieldSampleInterval) == 0)
      averager.sample(srd);
    if (step % static_cast<std::uint64_t>(c.output.interval) == 0 || k == c.run.steps) {
      const double u = meanVelocityY(srd.particles());
      if (k > averageFrom) {
        rowSum += u;
        ++rows;
      }
      char row[256];
      std::snprintf(row, sizeof row, "%llu,%.10g,%.10g,%.10g,%.10g\n", static_cast<unsigned long long>(step),
                    static_cast<double>(step) * sp.dt, u, clean, kineticTemperature(srd.particles(), sp.mass, u));
      series.write(row);
    }
    if (c.output.vtkInterval > 0 && step % static_cast<std::uint64_t>(c.output.vtkInterval) == 0) {
      const std::string path = fields.path(step);
      fields.write(averager.average(sp.mass), step, path);
      fields.listed(step);
      averager.reset();
    }
    r.steps = k;
    bar.update(k);
    if (const int sig = StopSignal::received()) {
      r.stoppedBySignal = sig;
      break;
    }
  }
  bar.finish();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cleanMeanVelocity = clean;
  r.meanVelocity = rows > 0 ? rowSum / static_cast<double>(rows) : std::nan("");
  r.averagedRows = rows;
  char text[512];
  std::snprintf(text, sizeof text,
                "%s\n3-D slot %d x %d x %d, %zu particles, %lld steps in %.1f s (%.1f M particle-steps/s)\n"
                "mean velocity along y: %.6g a0/t0 (mean of %lld time-series rows after step %lld); clean slot "
                "(series solution, analytic nu %.6g): %.6g a0/t0\n",
                provenanceComment().c_str(), c.box.lx, c.box.ly, c.box.lz, srd.particles().size(),
                static_cast<long long>(r.steps), r.seconds,
                static_cast<double>(r.steps) * static_cast<double>(srd.particles().size()) / r.seconds / 1e6,
                r.meanVelocity, static_cast<long long>(rows), static_cast<long long>(averageFrom), nu, clean);
  writeFileAtomic((fs::path(dir) / "summary.txt").string(), text);
  return r;
}

}  // namespace clogsim
