#pragma once
// Physical parameters of the SRD solvent (docs/MODEL.md section 3). Units: a0 = m =
// kT = 1 by default, time in t0 = a0 sqrt(m/kT).
#include <string>

namespace clogsim {

enum class Thermostat {
  None,                  ///< energy is conserved by the collision; a body force heats the fluid
  MaxwellBoltzmannScaling,  ///< Huang et al. 2010: per cell, rescale the relative kinetic energy to a Gamma draw
};

/// Mean velocity of the virtual wall particles (see WallFiller.h).
enum class WallFill {
  Rest,    ///< the wall's velocity (Lamura et al. 2001)
  Mirror,  ///< the mirror image of the fluid in front of the wall
};

enum class InitialVelocities {
  Maxwell,     ///< Maxwell-Boltzmann at kT, zero total momentum
  EqualSpeed,  ///< every particle at speed sqrt(2 kT/m), random direction (a test of relaxation)
};

struct SolventParams {
  double density = 5.0;      ///< M: mean particles per cell, 1/a0^2
  double kT = 1.0;           ///< thermal energy, kT units
  double mass = 1.0;         ///< particle mass m
  double dt = 0.1;           ///< collision interval dt_c, t0
  double alphaDeg = 90.0;    ///< rotation angle, degrees, in (0, 180)
  bool gridShift = true;     ///< random grid shift each step
  bool virtualWallParticles = true;  ///< top up wall-cut cells to M
  WallFill wallFill = WallFill::Mirror;
  int wallMirrorRows = 4;  ///< rows on each side whose wall cells give the mirror's reference velocity
                           ///< (fewer in a box under 2 rows + 1 long)
  Thermostat thermostat = Thermostat::MaxwellBoltzmannScaling;
  /// Thermostat every this many collisions. Rescaling every cell at every
  /// collision randomises relative speeds so often that it shifts the
  /// viscosity (measured: +2 % at alpha = 90, -4 % at 130); every 10th keeps
  /// the temperature within 0.1 % under the study's driving.
  int thermostatInterval = 10;
  InitialVelocities initialVelocities = InitialVelocities::Maxwell;
  int sortInterval = 20;     ///< re-sort particles by cell every this many steps (0 = never)
  /// Cell sums in 64-bit fixed point (2^-32 units) instead of floating point:
  /// exact, so independent of the order of the particles (an MPI run's
  /// decomposition); the rotations differ from the floating sums' in the last
  /// bits only. Every MPI run uses them.
  bool exactSums = false;
};

}  // namespace clogsim
