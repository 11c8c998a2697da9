#include "app/Bench.h"

#include <omp.h>

#include <chrono>
#include <cstdio>

#include "io/OutputFiles.h"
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

}  // namespace clogsim
