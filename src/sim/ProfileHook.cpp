#include "sim/ProfileHook.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "core/Files.h"
#include "sim/OutputSchedule.h"
#include "core/Units.h"
#include "geometry/Channel.h"
#include "solvent/SrdTheory.h"
#include "core/Format.h"

namespace clogsim {

namespace {

int binsOf(const Config& c) { return c.output.profileBins > 0 ? c.output.profileBins : c.box.lx; }

// Eight blocks of samples for the error bars of the fit.
std::int64_t samplesPerBlock(const Config& c) {
  const std::int64_t sampled = (c.run.steps - std::min(c.run.steps, c.run.warmup)) / c.output.sampleInterval;
  return std::max<std::int64_t>(1, sampled / 8);
}

double standardError(const std::vector<ParabolaFit>& blocks, double (*get)(const ParabolaFit&)) {
  double m = 0, m2 = 0;
  for (const ParabolaFit& b : blocks) {
    m += get(b);
    m2 += get(b) * get(b);
  }
  const double nb = static_cast<double>(blocks.size());
  m /= nb;
  return std::sqrt(std::max(0.0, m2 / nb - m * m) / (nb - 1.0));
}

}  // namespace

ProfileHook::ProfileHook(const Config& config)
    : config_(config),
      g_(bodyForce(config)),
      bins_(binsOf(config)),
      profile_(config.box, bins_, samplesPerBlock(config)) {
  const SolventParams& s = config.solvent;
  result_.analyticViscosity =
      srd_theory::kinematicViscosity(s.density, s.kT, s.mass, s.dt, units::degToRad(s.alphaDeg));
}

void ProfileHook::begin(const State&, const std::string& dir, bool) { dir_ = dir; }

void ProfileHook::restore(const NamedArrays& in) {
  try {
    profile_.restore(in, "profile.");
  } catch (const std::runtime_error& e) {
    throw IoError(std::string("restart: ") + e.what());
  }
}

void ProfileHook::afterStep(const State& s) {
  if (profileSampleDue(config_, s.step)) profile_.sample(s);
}

bool ProfileHook::measuresViscosity() const {
  return config_.box.walls() && g_ != 0.0 && !config_.colloids.enabled();
}

void ProfileHook::finish(const State&) {
  result_.samples = profile_.samples();
  if (profile_.samples() == 0) return;
  result_.fit = profile_.fit(g_);
  const std::vector<ParabolaFit> blocks = profile_.blockFits(g_);
  if (blocks.size() >= 2) {
    result_.viscosityError = standardError(blocks, [](const ParabolaFit& f) { return f.viscosity; });
    result_.slipError = standardError(blocks, [](const ParabolaFit& f) { return 0.5 * (f.slipLow + f.slipHigh); });
  }
  const Channel channel(config_.box);
  const double tau = channel.slowestModeLifetime(result_.analyticViscosity);
  result_.steady = measuresViscosity() && static_cast<double>(config_.run.warmup) * config_.solvent.dt >= 3.0 * tau;
  std::ostringstream os;
  os << provenanceComment() << "# velocity profile across the channel, averaged over " << profile_.samples()
     << " samples after step " << config_.run.warmup << "\n"
     << "# x: a0 (strip centre); vy, vx, *_fit, *_analytic: a0/t0; density: particles per a0^2\n"
     << "# vy_analytic: g x (Lx - x) / (2 nu) with the analytic SRD viscosity nu = " << result_.analyticViscosity
     << "\nx,vy,vx,density,vy_fit,vy_analytic\n";
  for (int b = 0; b < bins_; ++b) {
    const double x = profile_.binCentre(b);
    os << csvRow({x, profile_.vy(b), profile_.vx(b), profile_.density(b, config_.box.ly), result_.fit.at(x),
               channel.cleanVelocity(x, g_, result_.analyticViscosity)});
  }
  writeFileAtomic((std::filesystem::path(dir_) / "profile.csv").string(), os.str());
}

void ProfileHook::summarize(std::ostream& os) const {
  os << "analytic kinematic viscosity: " << result_.analyticViscosity << " a0^2/t0\n";
  if (result_.samples == 0 || !config_.box.walls() || g_ == 0.0) return;
  if (config_.colloids.enabled()) {
    os << "(no viscosity fit: with colloids the profile is not the clean-slit parabola; see profile.csv)\n";
    return;
  }
  const ParabolaFit& fit = result_.fit;
  const double nu = result_.analyticViscosity;
  const Channel channel(config_.box);
  const double tau = channel.slowestModeLifetime(nu);
  os << "fitted kinematic viscosity:   " << fit.viscosity << " +- " << result_.viscosityError << " a0^2/t0 ("
     << 100.0 * (fit.viscosity / nu - 1.0) << " % from analytic)\n"
     << "  (error: spread of 8 time blocks; the slowest flow mode lives tau = W^2/(pi^2 nu) = " << tau
     << " t0, and the average spans "
     << static_cast<double>(config_.run.steps - config_.run.warmup) * config_.solvent.dt / tau << " tau)\n";
  if (!result_.steady)
    os << "  WARNING: run.warmup is under 3 tau: the flow was still developing and the fit does not\n"
          "  measure the viscosity; set run.warmup to at least "
       << static_cast<std::int64_t>(std::ceil(4.0 * tau / config_.solvent.dt)) << " steps.\n";
  os << "centre-line velocity: " << fit.centreVelocity << " a0/t0 (analytic "
     << channel.cleanVelocity(0.5 * config_.box.lx, g_, nu) << ")\n"
     << "wall slip (fit at x=0, x=Lx over centre): " << fit.slipLow << ", " << fit.slipHigh << " +- "
     << result_.slipError << "\n";
}

}  // namespace clogsim
