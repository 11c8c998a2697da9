#include "app/Bench.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "app/MemoryBandwidth.h"
#include "core/Files.h"
#include "io/ConfigKeys.h"
#include "io/ConfigValidation.h"
#include "sim/ColloidVacf.h"
#include "sim/Simulation.h"
#include "sim/SlotRun.h"

namespace clogsim {
namespace {

using Phases = std::vector<std::pair<std::string, double>>;

/// The per-phase table of the timed steps: `before` and `after` are the
/// integrator's phase totals around them, `wall` their wall time.
void printPhases(const Phases& before, const Phases& after, std::int64_t steps, double wall) {
  std::printf("%-42s %10s %7s\n", "phase (per collision step)", "ms/step", "share");
  double sum = 0.0;
  const double perStep = 1e3 / static_cast<double>(steps);
  for (std::size_t k = 0; k < after.size(); ++k) {
    const double s = after[k].second - before[k].second;
    sum += s;
    std::printf("  %-40s %10.4f %6.1f %%\n", after[k].first.c_str(), s * perStep, 100.0 * s / wall);
  }
  const double rest = std::max(0.0, wall - sum);
  std::printf("  %-40s %10.4f %6.1f %%\n", "outside the phases (loop, stop check)", rest * perStep, 100.0 * rest / wall);
  std::printf("  %-40s %10s %7s\n", "output", "-", "-");
  std::printf("  (a bench writes nothing; a run's summary.txt gives its output share)\n");
  std::printf("  %-40s %10.4f %6.1f %%\n", "total", wall * perStep, 100.0);
}

/// The memory traffic of the model against the triad bandwidth measured now.
void printBandwidthFraction(double bytesPerParticleStep, double particleStepsPerSecond) {
  const int threads = omp_get_max_threads();
  const Bandwidth dram = measureTriad(std::size_t{256} << 20, threads, 5);
  const Bandwidth cache = measureTriad(std::size_t{4} << 20, threads, 5);
  const double gbs = bytesPerParticleStep * particleStepsPerSecond / 1e9;
  std::printf("bytes moved per particle-step: %.0f (model: every array each pass touches, once)\n",
              bytesPerParticleStep);
  std::printf("memory traffic: %.1f GB/s = %.0f %% of the triad bandwidth from memory (%.1f GB/s, %d thread%s), "
              "%.0f %% of the in-cache triad (%.1f GB/s over 3 x 4 MiB)\n",
              gbs, 100.0 * gbs / dram.gbPerSecond, dram.gbPerSecond, threads, threads == 1 ? "" : "s", 100.0 * gbs / cache.gbPerSecond,
              cache.gbPerSecond);
  std::printf("bandwidth limit at this traffic: %.0f M particle-steps/s (memory), %.0f M (cache)\n",
              dram.gbPerSecond * 1e9 / bytesPerParticleStep / 1e6, cache.gbPerSecond * 1e9 / bytesPerParticleStep / 1e6);
}

/// The speed lines of bench srd, 2-D or 3-D; returns the SRD steps per second.
double printSrdSpeed(std::int64_t steps, double seconds, std::size_t particles, double bytesPerParticle) {
  const double stepsPerSecond = static_cast<double>(steps) / seconds;
  std::printf("steps: %lld in %.3f s\n", static_cast<long long>(steps), seconds);
  std::printf("SRD steps/s: %.1f\n", stepsPerSecond);
  std::printf("particle-steps/s: %.1f M\n", stepsPerSecond * static_cast<double>(particles) / 1e6);
  std::printf("bytes per particle: %.1f\n", bytesPerParticle);
  std::printf("threads: %d\n", omp_get_max_threads());
  return stepsPerSecond;
}

/// bench srd on a 3-D slot (box.lz > 0): the solver of solvent/Srd3d.h.
int benchSrd3d(const Config& config, const BenchOptions& options) {
  const Box& b = config.box;
  const SlotBox box = slotBoxOf(config);
  Srd3dSolvent srd(box, config.solvent, slotBodyForce(config), config.run.seed);
  const std::size_t n = srd.particles().size();
  std::printf("%s\n", versionString().c_str());
  std::printf("bench srd (3-D slot): box %d x %d x %d, x %s, z %s, %zu particles (M = %g), alpha %g deg, thermostat "
              "%s, threads %d\n",
              b.lx, b.ly, b.lz, box.wallsX ? "walls" : "periodic", box.wallsZ ? "walls" : "periodic", n,
              config.solvent.density, config.solvent.alphaDeg,
              config.solvent.thermostat == Thermostat::None ? "none" : "mbs", omp_get_max_threads());
  srd.advance(options.warmup);
  const Phases before = srd.phaseSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  srd.advance(options.steps);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  printSrdSpeed(options.steps, s, n, srd.bytesPerParticle());
  printPhases(before, srd.phaseSeconds(), options.steps, s);
  return 0;
}

}  // namespace

int benchSrd(const Config& config, const BenchOptions& options) {
  if (config.box.threeD()) return benchSrd3d(config, options);
  Simulation sim(config);
  const std::size_t n = sim.state().solvent.size();
  std::printf("%s\n", versionString().c_str());
  std::printf("bench srd: box %d x %d, %s, %zu particles (M = %g), alpha %g deg, thermostat %s, threads %d\n",
              config.box.lx, config.box.ly, config.box.walls() ? "walls" : "periodic", n, config.solvent.density,
              config.solvent.alphaDeg,
              config.solvent.thermostat == Thermostat::None ? "none" : "mbs", omp_get_max_threads());
  sim.advance(options.warmup);
  const Phases before = sim.integrator().phaseSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(options.steps);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double stepsPerSecond = printSrdSpeed(options.steps, s, n, sim.integrator().bytesPerParticle(n));
  printPhases(before, sim.integrator().phaseSeconds(), options.steps, s);
  printBandwidthFraction(sim.integrator().bytesMovedPerParticleStep(n), stepsPerSecond * static_cast<double>(n));
  return 0;
}

int benchColloids(Config config, const BenchOptions& options) {
  if (!config.colloids.enabled()) config.colloids.areaFraction = 0.04;
  validate(config);
  Simulation sim(config);
  const State& st = sim.state();
  const std::size_t n = st.solvent.size(), nc = st.colloids.size();
  const int nmd = config.colloids.mdSteps;
  const std::string wall = config::findKey("colloids.wall").get(config);
  std::printf("%s\n", versionString().c_str());
  std::printf("bench colloids: box %d x %d, %s (%s), %zu solvent + %zu colloids (diameter %g, eps_cc %g), "
              "%d MD steps per collision, threads %d\n",
              config.box.lx, config.box.ly, config.box.walls() ? "walls" : "periodic",
              wall.substr(1, wall.size() - 2).c_str(), n, nc, config.colloids.diameter, config.colloids.epsCC,
              nmd, omp_get_max_threads());
  sim.advance(options.warmup);
  const ColloidDynamics* md = sim.integrator().colloidDynamics();
  const double near0 = md->meanNear() * static_cast<double>(md->intervals());
  const std::int64_t i0 = md->intervals();
  const Phases before = sim.integrator().phaseSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(options.steps);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double near = (md->meanNear() * static_cast<double>(md->intervals()) - near0) /
                      static_cast<double>(md->intervals() - i0);
  const double collisions = static_cast<double>(options.steps) / s, mdps = collisions * nmd;
  std::printf("collision steps: %lld in %.3f s (%.1f per s)\n", static_cast<long long>(options.steps), s, collisions);
  std::printf("MD steps/s: %.1f\n", mdps);
  std::printf("particle-steps/s: %.1f M (SRD: solvent x collisions/s)\n", collisions * static_cast<double>(n) / 1e6);
  std::printf("MD particle-steps/s: %.2f M (colloids + %.0f near solvent, x MD steps/s)\n",
              mdps * (static_cast<double>(nc) + near) / 1e6, near);
  std::printf("paper-length run of 1e7 MD steps: %.2f h\n", 1e7 / mdps / 3600.0);
  std::printf("skin margin violations: %lld\n", static_cast<long long>(md->marginViolations()));
  std::printf("sub-cycled particle-steps: %lld (%lld substeps, largest k %d)\n",
              static_cast<long long>(md->substeppedParticles()), static_cast<long long>(md->substeps()),
              md->maxSubstepsUsed());
  std::printf("threads: %d\n", omp_get_max_threads());
  std::printf("bytes per particle: %.1f\n", sim.integrator().bytesPerParticle(n));
  printPhases(before, sim.integrator().phaseSeconds(), options.steps, s);
  printBandwidthFraction(sim.integrator().bytesMovedPerParticleStep(n), collisions * static_cast<double>(n));
  return 0;
}

int measureVacf(Config config, std::int64_t warmup, std::int64_t steps, std::int64_t lags) {
  if (!config.colloids.enabled()) config.colloids.count = 1;
  validate(config);
  const VacfResult r = measureColloidVacf(config, warmup, steps, lags);
  const double dt = config.solvent.dt;
  std::printf("# %s\n# VACF of %zu colloid(s), %lld collision steps after %lld warm-up; time: t0, vacf: a0^2/t0^2\n",
              versionString().c_str(), r.colloids, static_cast<long long>(steps), static_cast<long long>(warmup));
  std::printf("time,vacf,D_running\n");
  for (std::size_t lag = 0; lag < r.vacf.size(); ++lag)
    std::printf("%g,%.6g,%.6g\n", static_cast<double>(lag) * dt, r.vacf[lag], r.runningD[lag]);
  std::printf("# kinetic temperature <M V^2>/d: %.4f kT (equipartition: kT)\n", r.kineticTemperature);
  std::printf("# D = %.6g +- %.2g a0^2/t0 (integral of the VACF up to %g t0); tau_D = R^2/D = %.4g t0\n", r.D,
              r.error, static_cast<double>(lags) * dt, r.tauD());
  return 0;
}

int measurePotential(const Config& config) {
  const double depths[] = {2.0, 5.0, 10.0, 20.0, 50.0};
  std::vector<DoubleYukawa> pots;
  for (double eps : depths) {
    Config c = config;
    c.colloids.epsCC = eps;
    pots.push_back(pairPotential(c.colloids));
  }
  const ColloidParams& p = config.colloids;
  std::printf("# %s\n# double-Yukawa pair potential phi(r), kT, r in a0: sigma = %g, r_m = %g, k_R = %g, k_A = %g, "
              "energy and force shifted to zero at %g\n",
              versionString().c_str(), p.diameter, p.diameter + p.wellGap, p.kRepulsive, p.kAttractive, p.cutoff);
  std::printf("# eps_cc, eps_R, eps_A, shift, bond distance (phi = -eps/2):");
  for (const DoubleYukawa& d : pots)
    std::printf(" [%g: %.6g, %.6g, %.4g, %.4f]", -d.energy(d.rMin()), d.epsR(), d.epsA(), d.shift(), d.bondDistance());
  std::printf("\nr");
  for (double eps : depths) std::printf(",phi_eps%g", eps);
  std::printf("\n");
  for (double r = p.diameter - 0.15; r <= p.cutoff + 1e-9; r += 0.005) {
    std::printf("%.3f", r);
    for (const DoubleYukawa& d : pots) std::printf(",%.6g", d.energy(r));
    std::printf("\n");
  }
  return 0;
}

}  // namespace clogsim
