#pragma once
// Physical units of the study (docs/MODEL.md sections 2 and 3): the scales of the
// laboratory experiment (Boek et al. 2008, a slot capillary fed at constant
// flow rate) and the mapping of simulation time t0 onto seconds.
//
// Conventions: every quantity here is SI (m, s, kg, Pa s, K) unless its name
// says otherwise (`...Sim` = simulation units a0, t0; `...UlPerMin` etc.).
// The experiment's scales, for a slot of depth 2a and width 2b, length L:
//   gamma_av = 3 Q / (8 a^2 b)     mean wall shear rate, 1/s
//   t_res    = L (2a)(2b) / Q      residence time, s
//   v        = Q / A, A = (2a)(2b) linear (mean) velocity, m/s
//   D        = kT / (6 pi eta R)   Stokes-Einstein diffusion, m^2/s
//   Pe = v R / D, Re = v R rho / eta, tau_D = R^2 / D
// The time mapping (docs/MODEL.md section 3): the colloid diffusion time measured in
// the simulation, tau_D_sim = R_sim^2 / D_sim (t0), is set equal to the
// physical tau_D, so one t0 is tau_D / tau_D_sim seconds.
//
// units.toml, written into a run folder and read back by `clogsim compare`:
//   # comment lines (provenance)
//   seconds_per_time = 0.11      # s per t0 (required, > 0)
//   tau_D_sim = 1125.0           # R_sim^2 / D_sim, t0
//   D_sim = 0.002                # colloid self-diffusion, a0^2/t0
//   R_sim = 1.5                  # colloid radius, a0
//   tau_D_s = 123.7              # physical R^2 / D, s
//   source = "measured VACF"     # or "given" (D_sim typed in by hand)
// Only seconds_per_time is required; a missing number reads as NaN. When
// tau_D_sim and tau_D_s are both given they must agree with seconds_per_time
// to 1e-6 (relative). Unknown keys are ignored, so later versions may add some.
#include <string>

namespace clogsim::study {

/// Boltzmann's constant, J/K (exact since the 2019 SI).
inline constexpr double kBoltzmann = 1.380649e-23;

/// The inputs of the experiment, SI; defaults are docs/MODEL.md section 2 at 5 uL/min.
struct ExperimentInputs {
  double flowRate = 5e-9 / 60.0;  ///< Q, m^3/s (5 uL/min)
  double slotDepth = 50e-6;       ///< 2a, m
  double slotWidth = 500e-6;      ///< 2b, m
  double length = 0.1;            ///< capillary length L, m
  double colloidRadius = 3e-6;    ///< R, m
  double viscosity = 1e-3;        ///< eta, Pa s
  double temperature = 298.0;     ///< T, K
  double density = 1000.0;        ///< rho, kg/m^3

  /// Throws ConfigError naming the first value that is not a finite positive number.
  void validate() const;
};

/// The derived scales of docs/MODEL.md section 2 (SI).
struct ExperimentScales {
  double halfDepth;       ///< a, m
  double halfWidth;       ///< b, m
  double area;            ///< A = 2a 2b, m^2
  double volume;          ///< A L, m^3
  double meanShearRate;   ///< gamma_av = 3Q/(8 a^2 b), 1/s
  double residenceTime;   ///< volume / Q, s
  double linearVelocity;  ///< v = Q / A, m/s
  double diffusion;       ///< D = kT/(6 pi eta R), m^2/s
  double peclet;          ///< v R / D
  double reynolds;        ///< v R rho / eta
  double diffusionTime;   ///< tau_D = R^2 / D, s
};

ExperimentScales computeScales(const ExperimentInputs& in);

/// Simulation time t0 -> seconds, by matching the colloid diffusion time.
struct TimeMapping {
  double secondsPerTime = 0.0;  ///< s per t0
  double tauDSim = 0.0;         ///< R_sim^2 / D_sim, t0
  double dSim = 0.0;            ///< colloid self-diffusion coefficient, a0^2/t0
  double rSim = 0.0;            ///< colloid radius, a0
  double tauDSeconds = 0.0;     ///< physical tau_D, s
  std::string source;           ///< "measured VACF" or "given"

  /// The mapping for a colloid of radius rSim (a0) diffusing with dSim (a0^2/t0)
  /// against the physical diffusion time tauDSeconds (s). Throws
  /// ConfigError unless all three are finite and positive.
  static TimeMapping fromDiffusion(double dSim, double rSim, double tauDSeconds, std::string source);

  /// Seconds of one MD step of dtMd (t0).
  double secondsPerStep(double dtMd) const { return dtMd * secondsPerTime; }
  /// Hours of a run of `steps` MD steps of dtMd (t0).
  double runHours(double steps, double dtMd) const { return steps * secondsPerStep(dtMd) / 3600.0; }

  /// The units.toml text (format above), with `header` (comment lines, each
  /// starting with '#') at the top.
  std::string toToml(const std::string& header = "") const;
  /// Parses units.toml text; `source` names it in errors (IoError).
  static TimeMapping parseToml(const std::string& text, const std::string& sourceName);
  /// Reads a units.toml file (IoError naming the file when missing or bad).
  static TimeMapping readFile(const std::string& path);
  /// Writes a units.toml file atomically, with the program's provenance on top.
  void writeFile(const std::string& path) const;
};

}  // namespace clogsim::study
