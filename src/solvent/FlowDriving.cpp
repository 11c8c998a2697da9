#include "solvent/FlowDriving.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/Units.h"
#include "solvent/SrdTheory.h"

namespace clogsim {

std::string DrivingReport::statedName() const {
  switch (stated) {
    case Driving::BodyForce: return "body force (solvent.body_force)";
    case Driving::MeanVelocity: return "mean velocity (flow.mean_velocity)";
    case Driving::Peclet: return "Peclet number (flow.peclet)";
    case Driving::None: break;
  }
  return "none";
}

std::string DrivingReport::text() const {
  std::ostringstream os;
  os.precision(5);
  os << "driving stated: " << statedName() << "\n"
     << "  body force g          = " << bodyForce << " a0/t0^2 (dP/dy = rho g)\n"
     << "  mean velocity v       = " << meanVelocity << " a0/t0 (clean slit, g W^2 / (12 nu), nu = " << viscosity
     << ")\n"
     << "  centre-line velocity  = " << maxVelocity << " a0/t0\n";
  if (peclet > 0.0)
    os << "  Peclet Pe = v R / D   = " << peclet << "\n";
  else
    os << "  Peclet Pe             : unknown (flow.colloid_diffusion = 0)\n";
  os << "  Reynolds Re = v R / nu = " << reynolds << "\n"
     << "  Mach v_max / c_s      = " << mach << " (c_s = sqrt(2 kT/m))"
     << (mach > 0.3 ? "  WARNING: above 0.3 the SRD gas is noticeably compressed (density changes ~ Ma^2)" : "")
     << "\n"
     << "  the paper's round-pipe relation g = 16 nu v / W^2 would give g = " << paperBodyForce << " a0/t0^2\n";
  return os.str();
}

Driving statedDriving(const DrivingInputs& in) {
  std::string names;
  int n = 0;
  Driving d = Driving::None;
  auto note = [&](double v, Driving which, const char* key) {
    if (v == 0.0) return;
    names += (names.empty() ? "" : " and ") + std::string(key);
    ++n;
    d = which;
  };
  note(in.statedBodyForce, Driving::BodyForce, "solvent.body_force");
  note(in.meanVelocity, Driving::MeanVelocity, "flow.mean_velocity");
  note(in.peclet, Driving::Peclet, "flow.peclet");
  if (n > 1)
    throw std::invalid_argument("the run states " + std::to_string(n) + " drivings at once (" + names +
                                "); state exactly one, the others follow from the slit relations");
  return d;
}

DrivingReport resolveDriving(const SolventParams& s, const DrivingInputs& in, const Channel& channel) {
  DrivingReport r;
  r.stated = statedDriving(in);
  r.viscosity = srd_theory::kinematicViscosity(s.density, s.kT, s.mass, s.dt, units::degToRad(s.alphaDeg));
  const double w2 = channel.lx() * channel.lx();
  switch (r.stated) {
    case Driving::MeanVelocity: r.meanVelocity = in.meanVelocity; break;
    case Driving::Peclet:
      r.meanVelocity = in.colloidDiffusion > 0.0 ? in.peclet * in.colloidDiffusion / in.colloidRadius : 0.0;
      break;
    case Driving::BodyForce: r.meanVelocity = channel.cleanMeanVelocity(in.statedBodyForce, r.viscosity); break;
    case Driving::None: r.meanVelocity = 0.0; break;
  }
  r.bodyForce = channel.bodyForceFor(r.meanVelocity, r.viscosity);
  if (r.stated == Driving::BodyForce) r.bodyForce = in.statedBodyForce;  // exactly as stated
  if (r.stated == Driving::None) r.bodyForce = 0.0;
  r.maxVelocity = channel.peakToMean() * r.meanVelocity;
  r.peclet = in.colloidDiffusion > 0.0 ? r.meanVelocity * in.colloidRadius / in.colloidDiffusion : 0.0;
  r.reynolds = r.meanVelocity * in.colloidRadius / r.viscosity;
  r.mach = std::fabs(r.maxVelocity) / std::sqrt(2.0 * s.kT / s.mass);
  r.paperBodyForce = 16.0 * r.viscosity * r.meanVelocity / w2;
  return r;
}

}  // namespace clogsim
