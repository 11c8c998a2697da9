#include "sim/CleanReference.h"

#include <cmath>

#include "core/StopSignal.h"
#include "core/Units.h"
#include "sim/Observables.h"
#include "sim/Progress.h"
#include "sim/Simulation.h"

namespace clogsim {

double slowestModeLifetime(const Config& c) {
  const double w = c.box.lx;
  return w * w / (units::pi * units::pi * driving(c).viscosity);
}

CleanFlow cleanChannelFlow(const Config& config, bool progressOn) {
  CleanFlow out;
  switch (config.flow.k0) {
    case K0Source::Analytic: out.k0 = driving(config).meanVelocity; return out;
    case K0Source::Given:
      out.k0 = config.flow.k0Value;
      out.source = "given";
      return out;
    case K0Source::Reference: break;
  }
  Config c = config;
  c.colloids.areaFraction = 0.0;
  c.colloids.count = 0;
  c.flow.initialFlow = InitialFlow::Poiseuille;
  c.run.seed = config.run.seed + 104729;
  c.output.vtkInterval = 0;
  const double tauSteps = slowestModeLifetime(c) / c.solvent.dt;
  const auto relax = static_cast<std::int64_t>(std::ceil(2.0 * tauSteps));
  const std::int64_t averaged =
      c.flow.k0Steps > 0 ? c.flow.k0Steps : static_cast<std::int64_t>(std::ceil(4.0 * tauSteps));
  Simulation sim(c);
  Progress progress(progressOn, relax + averaged, "clean reference step");
  const std::int64_t every = 10;
  double sum = 0.0;
  std::int64_t samples = 0;
  for (std::int64_t i = 1; i <= relax + averaged; ++i) {
    StopSignal::checkStop("the clean reference run of k0, before the run wrote anything; run the command again");
    sim.advance(1);
    if (i > relax && i % every == 0) {
      sum += measureFlow(sim.state()).meanVy;
      ++samples;
    }
    if (i % 100 == 0) progress.update(i);
  }
  progress.finish();
  out.k0 = samples > 0 ? sum / static_cast<double>(samples) : 0.0;
  const double thermal = std::sqrt(c.solvent.kT / (c.solvent.mass * static_cast<double>(solventParticleCount(c))));
  out.error = thermal * std::sqrt(2.0 * tauSteps / static_cast<double>(averaged));
  out.steps = relax + averaged;
  out.source = "reference";
  return out;
}

}  // namespace clogsim
