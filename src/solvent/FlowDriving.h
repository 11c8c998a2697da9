#pragma once
// How a run is driven: a run states exactly one of
//   * the body force g (solvent.body_force, a0/t0^2; dP/dy = rho g),
//   * the mean solvent velocity v (flow.mean_velocity, a0/t0),
//   * the flow Peclet number Pe = v R / D (flow.peclet; R = sigma_cc / 2 and
//     D the colloid diffusion coefficient flow.colloid_diffusion, a0^2/t0),
// and the other two follow from the clean channel (geometry/Channel.h: for
// the slit of width W = box.lx) with the analytic SRD viscosity nu:
//   v = g W^2 / (12 nu),   v_max = 3 v / 2 = g W^2 / (8 nu).
// Reported with them: Re = v R / nu, Ma = v_max / c_s with the 2-D ideal-gas
// sound speed c_s = sqrt(2 kT / m), and the body force the paper's round-pipe
// formula g = 16 nu v / W^2 would have used for the same v (4/3 of ours).
#include <string>

#include "geometry/Channel.h"
#include "solvent/SolventParams.h"

namespace clogsim {

enum class Driving { None, BodyForce, MeanVelocity, Peclet };

struct DrivingInputs {
  double statedBodyForce = 0.0;   ///< solvent.body_force as stated, a0/t0^2 (0 = not stated)
  double meanVelocity = 0.0;      ///< flow.mean_velocity, a0/t0 (0 = not stated)
  double peclet = 0.0;            ///< flow.peclet (0 = not stated)
  double colloidDiffusion = 0.0;  ///< D of one colloid in the capillary, a0^2/t0
  double colloidRadius = 1.5;     ///< R = sigma_cc / 2, a0
};

struct DrivingReport {
  Driving stated = Driving::None;
  double bodyForce = 0.0;      ///< g, a0/t0^2
  double meanVelocity = 0.0;   ///< v, a0/t0 (clean slit)
  double maxVelocity = 0.0;    ///< centre line, a0/t0
  double peclet = 0.0;         ///< v R / D (0 if D is unknown)
  double reynolds = 0.0;       ///< v R / nu
  double mach = 0.0;           ///< v_max / sqrt(2 kT/m)
  double paperBodyForce = 0.0; ///< 16 nu v / W^2, the paper's round-pipe relation
  double viscosity = 0.0;      ///< analytic kinematic nu, a0^2/t0
  /// "body force" etc.; "none" when nothing drives the flow.
  std::string statedName() const;
  /// Several lines "name = value unit" for run reports.
  std::string text() const;
};

/// Which driving the inputs state; throws std::invalid_argument naming the
/// keys if more than one is non-zero.
Driving statedDriving(const DrivingInputs& in);

/// Every driving number of a solvent and a stated driving (all zero when none is).
DrivingReport resolveDriving(const SolventParams& solvent, const DrivingInputs& in, const Channel& channel);

}  // namespace clogsim
