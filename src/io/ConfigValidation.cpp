#include "io/ConfigValidation.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "colloids/DoubleYukawa.h"
#include "colloids/SolventRepulsion.h"
#include "core/Errors.h"
#include "core/SystemMemory.h"
#include "io/ConfigKeys.h"
#include "sim/MemoryEstimate.h"

namespace clogsim {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw ConfigError(what);
}

std::string num(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// The 3-D slot: its depth, and what of clogsim takes it so far.
void validateDepth(const Config& c) {
  const Box& b = c.box;
  require(b.lz == 0 || b.lz >= 3, "box.lz = " + std::to_string(b.lz) +
                                      ": a 3-D slot needs at least 3 cells through its depth (or box.lz = 0 for a "
                                      "2-D run)");
  require(b.threeD() || b.zBoundary == XBoundary::Walls,
          "box.z_boundary is a 3-D key and this is a 2-D run (box.lz = 0): set box.lz >= 3 or drop box.z_boundary");
  if (!b.threeD()) return;
  require(b.cells() <= 4.0e8, "box.lx * box.ly * box.lz is too large (at most 4e8 cells)");
  const ColloidParams& p = c.colloids;
  if (p.enabled())
    require(p.diameter < b.lz, "colloids.diameter = " + num(p.diameter) + " is larger than the depth box.lz = " +
                                   std::to_string(b.lz) + " of the slot");
  require(!c.run.stopWhenSettled, "run.stop_when_settled is not built for the 3-D slot yet: drop it");
}

// The spheres of a 3-D slot: counted, fitting, and leaving the solvent room.
void validateSpheres(const Config& c) {
  const ColloidParams& p = c.colloids;
  const Box& b = c.box;
  require(p.count > 0, "colloids.area_fraction is a 2-D key: give the number of spheres of the 3-D slot with "
                       "colloids.count");
  require(p.wall != WallMode::StickySliding,
          "colloids.wall = sticky_sliding is not built for the 3-D slot yet: use sticky, coated or repulsive");
  const double gap = 2.0 * p.insertGap;
  require(p.diameter + (b.walls() ? gap : 0.0) < b.lx && p.diameter + (b.zBoundary == XBoundary::Walls ? gap : 0.0) < b.lz,
          "colloids.diameter = " + num(p.diameter) + " with colloids.insert_gap to each wall does not fit in the "
          "slot's cross-section (box.lx = " + std::to_string(b.lx) + ", box.lz = " + std::to_string(b.lz) + ")");
  require(p.cutoff < 0.5 * b.ly, "colloids.cutoff = " + num(p.cutoff) + " must be below half the periodic length "
                                 "box.ly / 2 = " + num(0.5 * b.ly) + ": a sphere would feel its own periodic image");
  // Random sequential insertion of spheres jams near 0.38; with the gap, refuse early what cannot work.
  const double n = static_cast<double>(p.count), volume = b.cells();
  const double reff = 0.5 * p.diameter + 0.5 * p.insertGap;
  const double fill = n * 4.0 / 3.0 * std::numbers::pi * reff * reff * reff / volume;
  require(fill <= 0.3, "colloids.count = " + std::to_string(p.count) + " is too high to insert at random without "
                       "overlap: spheres with the insertion gap would fill " + num(std::round(fill * 1000) / 10) +
                       " % of the slot (at most 30 %)");
  const double reach = SolventRepulsion(p.epsCS, p.sigmaCS).reach();
  const double excluded = n * 4.0 / 3.0 * std::numbers::pi * reach * reach * reach / volume;
  require(excluded <= kMaxSolventExclusion,
          "colloids.count = " + std::to_string(p.count) + ": the spheres would keep the solvent out of " +
              num(std::round(excluded * 1000) / 10) + " % of the slot (at most " + num(100 * kMaxSolventExclusion) +
              " %); lower colloids.count or colloids.sigma_cs");
}

void validateBoxAndSolvent(const Config& c) {
  validateDepth(c);
  require(c.box.area() <= 4.0e8, "box.lx * box.ly is too large (at most 4e8 cells)");
  const double n = c.solvent.density * c.box.cells();
  require(n >= 1.0, "solvent.density * box area gives no particle at all");
  require(n < 4.0e9, "too many solvent particles (at most 4e9)");
  // Streaming assumes a particle never crosses the whole channel in one step.
  const double vmax = 10.0 * std::sqrt(c.solvent.kT / c.solvent.mass) + std::fabs(bodyForce(c)) * c.solvent.dt;
  require(vmax * c.solvent.dt < c.box.lx,
          "solvent.dt is too long for the box: a thermal particle would cross it in one step");
}

void validateRunAndOutput(const Config& c) {
  require(c.run.warmup == 0 || c.run.warmup < c.run.steps,
          "run.warmup = " + std::to_string(c.run.warmup) + " must be below run.steps = " +
              std::to_string(c.run.steps) + ": nothing would be averaged");
  require(c.run.settleWindow >= c.output.interval,
          "run.settle_window = " + std::to_string(c.run.settleWindow) + " must hold at least one time-series row " +
              "(output.interval = " + std::to_string(c.output.interval) + ")");
  require(!c.run.stopWhenSettled || c.colloids.enabled(),
          "run.stop_when_settled needs colloids (it waits for them to deposit): set colloids.area_fraction or "
          "colloids.count, or drop it");
  require(c.output.vtkInterval == 0 || c.output.vtkInterval % c.output.fieldSampleInterval == 0,
          "output.vtk_interval = " + std::to_string(c.output.vtkInterval) +
              " must be a multiple of output.field_sample_interval = " +
              std::to_string(c.output.fieldSampleInterval) + " (every field file averages the same number of samples)");
}

void validateDriving(const Config& c) {
  const DrivingReport drive = driving(c);  // throws on two drivings at once
  require(!(drive.stated == Driving::Peclet && c.flow.colloidDiffusion <= 0.0),
          "flow.peclet needs the colloid diffusion coefficient flow.colloid_diffusion (a0^2/t0; measure it with "
          "clogsim calibrate)");
  require(!(drive.stated != Driving::BodyForce && drive.stated != Driving::None && !c.box.walls()),
          "flow.mean_velocity and flow.peclet need walls (box.x_boundary = \"walls\"): the slit relations "
          "define them");
  require(std::isfinite(drive.bodyForce) && drive.mach < 1.0,
          "the driving gives a centre-line velocity of " + num(std::round(drive.maxVelocity * 1e3) / 1e3) +
              " a0/t0, Mach " + num(std::round(drive.mach * 1e3) / 1e3) +
              ": the flow would be supersonic for the SRD gas (lower the driving; below Mach 0.3 it is nearly "
              "incompressible)");
  require(c.flow.initialFlow == InitialFlow::Rest || c.box.walls() ||
              (c.box.threeD() && c.box.zBoundary == XBoundary::Walls),
          "flow.initial_profile = \"poiseuille\" needs walls (box.x_boundary = \"walls\")");
  require(c.flow.k0 != K0Source::Given || c.flow.k0Value > 0.0, "flow.k0 = \"given\" needs flow.k0_value > 0");
  require(c.flow.k0 != K0Source::Reference || (c.box.walls() && drive.bodyForce != 0.0),
          "flow.k0 = \"reference\" needs walls and a driving (k0 is the clean channel's flow)");
}

// The pair well's own consistency: checked whether or not colloids are on.
void validatePairShape(const ColloidParams& p) {
  require(p.mass == 0.0 || p.mass >= kMinDiscMass,
          "colloids.mass = " + num(p.mass) + " must be 0 (the displaced fluid) or at least " + num(kMinDiscMass) +
              " m");
  require(p.cutoff > p.diameter + p.wellGap,
          "colloids.cutoff = " + num(p.cutoff) + " must lie beyond the well at colloids.diameter + colloids.well_gap");
  try {
    (void)pairPotential(p);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("colloids.k_repulsive = " + num(p.kRepulsive) + ", colloids.k_attractive = " +
                      num(p.kAttractive) + ", colloids.well_gap = " + num(p.wellGap) + ": " + e.what());
  }
}

// What the discs need of the box: no pair reaching its own periodic image,
// and room for the solvent outside the colloid-solvent repulsion.
void validateColloidRoom(const Config& c) {
  const ColloidParams& p = c.colloids;
  const Box& box = c.box;
  const double half = 0.5 * (box.walls() ? box.ly : std::min(box.lx, box.ly));
  const std::string halfText = box.walls() ? "box.ly / 2 = " + num(half) : "min(box.lx, box.ly) / 2 = " + num(half);
  require(p.cutoff < half, "colloids.cutoff = " + num(p.cutoff) + " must be below half the periodic box (" +
                               halfText + " a0): a disc would feel its own periodic image");
  const double reach = SolventRepulsion(p.epsCS, p.sigmaCS).reach();
  require(reach < half, "colloids.sigma_cs = " + num(p.sigmaCS) + " gives a solvent exclusion radius of " +
                            num(std::round(reach * 1e3) / 1e3) + " a0, not below half the periodic box (" + halfText +
                            " a0); lower colloids.sigma_cs");
  const double excluded = static_cast<double>(colloidCount(c)) * std::numbers::pi * reach * reach / box.area();
  require(excluded <= kMaxSolventExclusion,
          "colloids.sigma_cs = " + num(p.sigmaCS) + ": the " + std::to_string(colloidCount(c)) +
              (colloidCount(c) == 1 ? " disc" : " discs") + " would keep the solvent out of up to " + num(std::round(excluded * 1000) / 10) +
              " % of the box (at most " + num(100 * kMaxSolventExclusion) +
              " %); lower colloids.sigma_cs or the number of discs");
}

void validateColloids(const Config& c) {
  const ColloidParams& p = c.colloids;
  const Box& box = c.box;
  if (!p.enabled()) {
    validatePairShape(p);
    return;
  }
  if (box.threeD()) {
    validatePairShape(p);
    validateSpheres(c);
    return;
  }
  const double span = box.walls() ? p.diameter + 2.0 * p.insertGap : p.diameter;
  require(span < box.lx && p.diameter < box.ly,
          "colloids.diameter = " + num(p.diameter) + " does not fit in the channel (box.lx = " +
              std::to_string(box.lx) + ", box.ly = " + std::to_string(box.ly) +
              (box.walls() ? ", with colloids.insert_gap to each wall" : "") + ")");
  require(box.ly >= 3, "colloids need box.ly >= 3");
  require(p.coverageSegments <= box.ly * 10, "colloids.coverage_segments must be in [1, 10 box.ly]");
  validatePairShape(p);
  // Random sequential insertion jams near 0.547 in 2-D; with the gap, refuse early what cannot work.
  const double reff = 0.5 * p.diameter + 0.5 * p.insertGap;
  const double fill = static_cast<double>(colloidCount(c)) * std::numbers::pi * reff * reff /
                      ((box.walls() ? box.lx - 2.0 * p.insertGap : box.lx) * static_cast<double>(box.ly));
  require(fill <= 0.45, (p.count > 0 ? "colloids.count = " + std::to_string(p.count)
                                      : "colloids.area_fraction = " + num(p.areaFraction) + " (" +
                                            std::to_string(colloidCount(c)) + " discs)") +
                            " is too high to insert at random without overlap: discs with the insertion gap would "
                            "cover " +
                            num(std::round(fill * 1000) / 10) + " % of the box (at most 45 %)");
  validateColloidRoom(c);
  require(std::fabs(bodyForce(c)) * c.solvent.dt * c.solvent.dt < 1.0,
          "solvent.body_force is too large for the colloid coupling (g dt_c^2 / 2 must stay below 0.5 a0)");
}

}  // namespace

void validateMemory(const Config& c, std::uint64_t availableBytes) {
  if (availableBytes == 0) return;  // unknown: nothing to compare with
  const MemoryEstimate m = estimateMemory(c);
  require(m.total() <= static_cast<double>(availableBytes),
          "this box needs " + formatBytes(m.total()) + ", " + formatBytes(static_cast<double>(availableBytes)) +
              " are available (" + std::to_string(solventParticleCount(c)) + " solvent particles of box.lx * box.ly * "
              "solvent.density: " + formatBytes(m.solvent) + "; cells " + formatBytes(m.cells) + ", fields " +
              formatBytes(m.fields) + ", colloids " + formatBytes(m.colloids) +
              "); make the box smaller or lower solvent.density");
}

void validate(const Config& c) {
  for (const config::Key& k : config::keys()) k.check(c);
  validateBoxAndSolvent(c);
  validateMemory(c, availableMemoryBytes());
  validateRunAndOutput(c);
  validateDriving(c);
  validateColloids(c);
}

}  // namespace clogsim
