#include "sim/Simulation.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "colloids/DepositAnalysis.h"
#include "core/Units.h"
#include "io/OutputFiles.h"
#include "sim/Progress.h"
#include "solvent/SrdTheory.h"

namespace clogsim {
namespace fs = std::filesystem;

namespace {

double analyticNu(const SolventParams& s) {
  return srd_theory::kinematicViscosity(s.density, s.kT, s.mass, s.dt, units::degToRad(s.alphaDeg));
}

// Appends rows to a CSV file and flushes each, so a killed run keeps its rows.
class CsvAppender {
 public:
  CsvAppender(const std::string& path, const std::string& header) : path_(path) {
    f_ = std::fopen(path.c_str(), "wb");
    if (!f_) throw IoError("cannot write '" + path + "': " + std::strerror(errno));
    write(header);
  }
  ~CsvAppender() {
    if (f_) std::fclose(f_);
  }
  CsvAppender(const CsvAppender&) = delete;
  CsvAppender& operator=(const CsvAppender&) = delete;
  void write(const std::string& text) {
    if (std::fputs(text.c_str(), f_) < 0 || std::fflush(f_) != 0)
      throw IoError("cannot write '" + path_ + "': " + std::strerror(errno));
  }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
};

std::string row(std::initializer_list<double> values) {
  std::ostringstream os;
  os.precision(10);
  bool first = true;
  for (double v : values) {
    os << (first ? "" : ",") << v;
    first = false;
  }
  os << "\n";
  return os.str();
}

}  // namespace

double poiseuilleVelocity(double x, double lx, double g, double nu) { return g * x * (lx - x) / (2.0 * nu); }

Simulation::Simulation(const Config& config) : state_(makeInitialState(config)), integrator_(config) {}

void Simulation::advance(std::int64_t steps) {
  for (std::int64_t i = 0; i < steps; ++i) integrator_.step(state_);
}

RunSummary Simulation::run(const std::string& outputDir, bool progressOn) {
  const Config& c = state_.config;
  const fs::path dir(outputDir);
  writeFileAtomic((dir / "config.toml").string(), provenanceComment() + "\n" + c.toToml());

  CsvAppender series((dir / "timeseries.csv").string(),
                     provenanceComment() +
                         "# units: a0 (cell size), t0 = a0 sqrt(m/kT), m (solvent particle mass), kT\n"
                         "# step: collision steps; time: t0; mean_vx, mean_vy: a0/t0; flux: a0^2/t0 "
                         "(<v_y> Lx); temperature: kT; px, py: m a0/t0; kinetic_energy: kT\n"
                         "# deposited, free, largest_cluster: colloids; blocked: 1 if a deposit spans the gap\n"
                         "step,time,mean_vx,mean_vy,flux,temperature,px,py,kinetic_energy,"
                         "deposited,free,largest_cluster,blocked\n");
  // Deposit bookkeeping: a row per output interval, and the wall coverage per segment.
  std::unique_ptr<DepositAnalysis> deposits;
  std::unique_ptr<CsvAppender> coverage;
  if (c.colloids.enabled()) {
    deposits = std::make_unique<DepositAnalysis>(c);
    if (c.box.walls())
      coverage = std::make_unique<CsvAppender>(
          (dir / "coverage.csv").string(),
          provenanceComment() + "# fraction of each of " + std::to_string(c.colloids.coverageSegments) +
              " segments along y covered by discs on the wall (wall 0: x = 0, wall 1: x = Lx)\nstep,wall,coverage...\n");
  }
  const int bins = c.output.profileBins > 0 ? c.output.profileBins : c.box.lx;
  // Eight blocks of samples for the error bars of the fit.
  const std::int64_t sampled = (c.run.steps - std::min(c.run.steps, c.run.warmup)) / c.output.sampleInterval;
  VelocityProfile profile(c.box, bins, std::max<std::int64_t>(1, sampled / 8));

  auto writeRow = [&](const FlowMoments& f) {
    DepositSummary d;
    if (deposits) d = deposits->analyse(state_.colloids);
    std::string line = row({static_cast<double>(state_.step), state_.time(), f.meanVx, f.meanVy, f.flux,
                            f.temperature, f.px, f.py, f.kinetic, static_cast<double>(d.deposited),
                            static_cast<double>(d.free), static_cast<double>(d.largestCluster),
                            d.blocked ? 1.0 : 0.0});
    series.write(line);
    if (coverage)
      for (int w = 0; w < 2; ++w) {
        std::ostringstream os;
        os << state_.step << "," << w;
        for (double v : w == 0 ? d.coverageLow : d.coverageHigh) os << "," << v;
        coverage->write(os.str() + "\n");
      }
  };

  Progress progress(progressOn, c.run.steps, "step");
  double tempSum = 0.0;
  int tempRows = 0;
  writeRow(measureFlow(state_));
  for (std::int64_t i = 0; i < c.run.steps; ++i) {
    integrator_.step(state_);
    const auto step = static_cast<std::int64_t>(state_.step);
    if (step > c.run.warmup && step % c.output.sampleInterval == 0) profile.sample(state_);
    if (step % c.output.interval == 0 || i + 1 == c.run.steps) {
      const FlowMoments f = measureFlow(state_);
      writeRow(f);
      if (step > c.run.warmup) {
        tempSum += f.temperature;
        ++tempRows;
      }
    }
    progress.update(i + 1);
  }
  progress.finish();

  RunSummary sum;
  sum.steps = c.run.steps;
  sum.seconds = progress.elapsed();
  sum.particleStepsPerSecond =
      sum.seconds > 0 ? static_cast<double>(c.run.steps) * static_cast<double>(state_.solvent.size()) / sum.seconds : 0;
  sum.analyticViscosity = analyticNu(c.solvent);
  sum.meanTemperature = tempRows > 0 ? tempSum / tempRows : 0.0;
  const double g = c.solvent.bodyForce;

  if (profile.samples() > 0) {
    sum.fit = profile.fit(g);
    const std::vector<ParabolaFit> blocks = profile.blockFits(g);
    if (blocks.size() >= 2) {
      auto stderrOf = [&](auto get) {
        double m = 0, m2 = 0;
        for (const ParabolaFit& b : blocks) {
          m += get(b);
          m2 += get(b) * get(b);
        }
        const double nb = static_cast<double>(blocks.size());
        m /= nb;
        return std::sqrt(std::max(0.0, m2 / nb - m * m) / (nb - 1.0));
      };
      sum.viscosityError = stderrOf([](const ParabolaFit& f) { return f.viscosity; });
      sum.slipError = stderrOf([](const ParabolaFit& f) { return 0.5 * (f.slipLow + f.slipHigh); });
    }
    std::ostringstream os;
    os << provenanceComment()
       << "# velocity profile across the channel, averaged over " << profile.samples()
       << " samples after step " << c.run.warmup << "\n"
       << "# x: a0 (strip centre); vy, vx, *_fit, *_analytic: a0/t0; density: particles per a0^2\n"
       << "# vy_analytic: g x (Lx - x) / (2 nu) with the analytic SRD viscosity nu = " << sum.analyticViscosity
       << "\nx,vy,vx,density,vy_fit,vy_analytic\n";
    for (int b = 0; b < bins; ++b) {
      const double x = profile.binCentre(b);
      const double analytic = c.box.walls() ? poiseuilleVelocity(x, c.box.lx, g, sum.analyticViscosity) : 0.0;
      os << row({x, profile.vy(b), profile.vx(b), profile.density(b, c.box.ly), sum.fit.at(x), analytic});
    }
    writeFileAtomic((dir / "profile.csv").string(), os.str());
  }

  std::ostringstream os;
  os.precision(6);
  os << versionString() << "\n"
     << "steps: " << sum.steps << "  wall time: " << sum.seconds << " s  ("
     << sum.particleStepsPerSecond / 1e6 << " M particle-steps/s)\n"
     << "solvent particles: " << state_.solvent.size() << "\n"
     << "mean temperature after warm-up: " << sum.meanTemperature << " kT (target " << c.solvent.kT << ")\n"
     << "analytic kinematic viscosity: " << sum.analyticViscosity << " a0^2/t0\n";
  if (profile.samples() > 0 && c.box.walls() && g != 0.0) {
    const double tau = c.box.lx * c.box.lx / (units::pi * units::pi * sum.analyticViscosity);
    os << "fitted kinematic viscosity:   " << sum.fit.viscosity << " +- " << sum.viscosityError << " a0^2/t0 ("
       << 100.0 * (sum.fit.viscosity / sum.analyticViscosity - 1.0) << " % from analytic)\n"
       << "  (error: spread of 8 time blocks; the slowest flow mode lives tau = W^2/(pi^2 nu) = " << tau
       << " t0, and the average spans " << static_cast<double>(c.run.steps - c.run.warmup) * c.solvent.dt / tau
       << " tau)\n";
    sum.steady = static_cast<double>(c.run.warmup) * c.solvent.dt >= 3.0 * tau;
    if (!sum.steady)
      os << "  WARNING: run.warmup is under 3 tau: the flow was still developing and the fit does not\n"
            "  measure the viscosity; set run.warmup to at least "
         << static_cast<std::int64_t>(std::ceil(4.0 * tau / c.solvent.dt)) << " steps.\n";
    os
       << "centre-line velocity: " << sum.fit.centreVelocity << " a0/t0 (analytic "
       << poiseuilleVelocity(0.5 * c.box.lx, c.box.lx, g, sum.analyticViscosity) << ")\n"
       << "wall slip (fit at x=0, x=Lx over centre): " << sum.fit.slipLow << ", " << sum.fit.slipHigh << " +- "
       << sum.slipError << "\n";
  }
  writeFileAtomic((dir / "summary.txt").string(), os.str());
  return sum;
}

}  // namespace clogsim
