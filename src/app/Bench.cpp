#include "app/Bench.h"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "core/Files.h"
#include "io/ConfigKeys.h"
#include "io/ConfigValidation.h"
#include "sim/ColloidVacf.h"
#include "sim/Simulation.h"

namespace clogsim {

int benchSrd(const Config& config, const BenchOptions& options) {
  Simulation sim(config);
  const std::size_t n = sim.state().solvent.size();
  std::printf("%s\n", versionString().c_str());
  std::printf("bench srd: box %d x %d, %s, %zu particles (M = %g), alpha %g deg, thermostat %s, threads %d\n",
              config.box.lx, config.box.ly, config.box.walls() ? "walls" : "periodic", n, config.solvent.density,
              config.solvent.alphaDeg,
              config.solvent.thermostat == Thermostat::None ? "none" : "mbs", omp_get_max_threads());
  sim.advance(options.warmup);
  const auto t0 = std::chrono::steady_clock::now();
  sim.advance(options.steps);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double stepsPerSecond = static_cast<double>(options.steps) / s;
  std::printf("steps: %lld in %.3f s\n", static_cast<long long>(options.steps), s);
  std::printf("SRD steps/s: %.1f\n", stepsPerSecond);
  std::printf("particle-steps/s: %.1f M\n", stepsPerSecond * static_cast<double>(n) / 1e6);
  std::printf("bytes per particle: %.1f\n", sim.integrator().bytesPerParticle(n));
  std::printf("threads: %d\n", omp_get_max_threads());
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
  std::printf("# kinetic temperature <M V^2>/2: %.4f kT (equipartition: kT)\n", r.kineticTemperature);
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
